#pragma once

// internal helpers shared by the solvers; not installed, not part of the public API

#include <string>
#include <utility>
#include <vector>

#include "workcell/alloc/problem.hpp"
#include "workcell/alloc/solver.hpp"

namespace workcell::alloc::detail {

/// Node potentials of the network S -> worker -> task -> T; an arc x->y costs cost + pi(x) - pi(y) reduced.
struct Potentials {
  std::vector<double> worker;  ///< pi of each worker node.
  std::vector<double> task;    ///< pi of each task node.
  double source = 0;           ///< pi(S).
  double sink = 0;             ///< pi(T).
  /// Set by a solver whose potentials are feasible by construction (up to rounding, far inside the tie
  /// tolerance): the canonical step then uses them without the pass that checks them.
  bool exact = false;
  /// max(1, max c_ij + g_i over capable pairs) when the solver has it exactly (it sets the tie
  /// tolerance); 0 when the canonical step must compute it.
  double largest = 0;
  /// Per task, whether its node may lie on a cycle of tight residual arcs (nonzero), from a solver that
  /// has the tight graph; empty: every task may. Only such a task can change under the tie rule, since
  /// flipping a tight cycle leaves the graph's strongly connected components as they were.
  std::vector<unsigned char> on_cycle = {};
  /// (worker, task) pairs that hold every unmatched pair within the tie tolerance, when
  /// tight_pairs_complete: the canonical step then reads its tight arcs from them (each checked with
  /// its own tolerance) rather than from the cost matrix.
  std::vector<std::pair<int, int>> tight_pairs = {};
  bool tight_pairs_complete = false;
};

/// max(1, max c_ij + g_i over capable pairs): the scale of the tie tolerance. allCapable says that
/// every pair is capable (the caller has checked), so no flag need be read.
double largestPairCost(const Problem& problem, bool allCapable = false);

/// Tasks with no capable worker, ascending.
std::vector<int> uncoverableTasks(const Problem& problem);

/// Size of a maximum matching of the capable bipartite graph (ignores costs and budgets).
int maxMatchingSize(const Problem& problem);

/// Rewrites an optimal assignment (maximum cardinality, minimal cost, no budgets) into the
/// canonical one of the tie rule: lexicographically smallest worker_of_task, -1 ranking last.
///
/// hint, when given and feasible for the residual graph of the assignment, saves the
/// Bellman-Ford pass that otherwise computes the potentials. A slightly suboptimal input
/// (negative residual cycles beyond the tolerance) is first repaired by cancelling them. Throws
/// std::logic_error if the assignment is not a valid one (size, range, capability, a worker twice).
void canonicalise(const Problem& problem, std::vector<int>& worker_of_task, const Potentials* hint = nullptr);

/// A Solution for a feasible assignment: objective, kOptimal or kPartial, uncoverable tasks, message.
Solution makeSolution(const Problem& problem, std::vector<int> worker_of_task);

/// A kInfeasible Solution: every task unassigned, objective 0, with this message.
Solution makeInfeasibleSolution(const Problem& problem, std::string message);

}  // namespace workcell::alloc::detail
