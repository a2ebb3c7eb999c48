#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "workcell/alloc/problem.hpp"

namespace workcell::alloc {

/// How a solve ended.
///
/// kOptimal: min(L, N) assignments made. kPartial: fewer, because capability limits the
/// cardinality; the answer is still optimal among the maximum-cardinality assignments.
/// kInfeasible: the budgets admit no assignment of the required cardinality.
enum class SolveStatus { kOptimal, kPartial, kInfeasible };

/// "optimal", "partial" or "infeasible".
std::string_view toString(SolveStatus status);

/// The answer of one allocation solve.
///
/// Semantics shared by every solver: minimise sum (c_ij + g_i) x_ij over assignments that use
/// only capable pairs, give each task at most one worker and each worker at most one task, and
/// make K assignments, where K = min(L, N) when capability allows it and otherwise the size of a
/// maximum matching of the capable pairs.
///
/// Tie rule (problems without budgets): among all optimal assignments (cardinality K, minimal
/// objective) the one returned is the lexicographically smallest worker_of_task read in task
/// order, where an unassigned task (-1) ranks after every worker. Both solvers apply the same
/// canonicalisation step, so the allocation never depends on the solver. Objectives are treated
/// as equal within 1e-9 * max(1, max |c_ij + g_i|). With budgets, GLPK's answer is returned as
/// GLPK gives it (deterministic for a given problem, but not canonicalised).
struct Solution {
  SolveStatus status = SolveStatus::kOptimal;  ///< How the solve ended.
  std::vector<int> worker_of_task;             ///< Size L, -1 = unassigned.
  double objective = 0;                        ///< Sum of (c_ij + g_i) over chosen pairs, summed in task order.
  std::vector<int> uncoverable_tasks;          ///< Tasks with no capable worker at all (whatever the status), ascending.
  std::string message;                         ///< Human-readable reason when not optimal, empty otherwise.
  /// The order in which tasks should start when several are given to one worker (a scheduling policy
  /// such as greedy queues them); empty when each worker has at most one task, as with every MILP.
  std::vector<int> start_order;
};

/// A method that solves the allocation problem.
class Solver {
 public:
  virtual ~Solver() = default;
  /// Solves the problem; see Solution for the semantics.
  virtual Solution solve(const Problem& problem) const = 0;
  /// A short name: "lsap" or "glpk".
  virtual std::string_view name() const = 0;
};

/// Exact rectangular linear assignment without budgets: successive shortest augmenting paths
/// (multi-source Dijkstra with node potentials), O(min(N,L)^2 max(N,L)), no GLPK.
class LsapSolver final : public Solver {
 public:
  /// Solves the problem; throws std::invalid_argument if it has budgets.
  Solution solve(const Problem& problem) const override;
  /// "lsap".
  std::string_view name() const override { return "lsap"; }
};

/// The docs/method.md section 4 MILP built with the GLPK C API and solved by glp_intopt (presolver on, silent).
///
/// Safe on several threads at once: GLPK 5.0 as Debian builds it keeps its environment per thread.
class GlpkSolver final : public Solver {
 public:
  /// Solves the problem, with or without budgets.
  Solution solve(const Problem& problem) const override;
  /// "glpk".
  std::string_view name() const override { return "glpk"; }
};

/// Which solver solveWith uses.
enum class SolverChoice { kAuto, kGlpk, kLsap };

/// Parses "auto", "glpk" or "lsap"; std::nullopt for anything else.
std::optional<SolverChoice> parseSolverChoice(std::string_view text);

/// "auto", "glpk" or "lsap".
std::string_view toString(SolverChoice choice);

/// The solver kAuto picks for this problem: lsap when it has no budgets, glpk otherwise.
SolverChoice resolveSolverChoice(SolverChoice choice, const Problem& problem);

/// Solves with the chosen solver; kAuto uses lsap without budgets and glpk with them.
/// kLsap on a problem with budgets throws std::invalid_argument (glpk is never silently used).
Solution solveWith(SolverChoice choice, const Problem& problem);

}  // namespace workcell::alloc
