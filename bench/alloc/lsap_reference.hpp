#pragma once

// the textbook rectangular assignment algorithm the benchmarks compare our fast path against;
// benchmark code only, not part of workcell::alloc

#include <vector>

namespace workcell::bench {

/// The answer of referenceAssignment.
struct ReferenceAssignment {
  bool feasible = false;        ///< False when the finite pairs admit no matching of min(rows, cols).
  std::vector<int> col_of_row;  ///< Size rows, -1 = unassigned (only when rows > cols, or infeasible).
  double cost = 0;              ///< Sum of the chosen costs, in row order; 0 when infeasible.
};

/// Min-cost assignment of min(rows, cols) pairs of a dense rows x cols row-major matrix, +inf
/// marking a forbidden pair; costs must otherwise be finite.
///
/// The shortest augmenting path Hungarian method with row and column potentials, one row at a
/// time (Jonker-Volgenant's augmentation without its initialisation heuristics: a free column at the
/// minimum distance ends a search), O(n^2 m) with n = min(rows, cols), m = max(rows, cols). A
/// taller-than-wide matrix is transposed first. No tie rule: among equal optima any one is returned.
ReferenceAssignment referenceAssignment(int rows, int cols, const std::vector<double>& cost);

}  // namespace workcell::bench
