#include "lsap_reference.hpp"

#include <algorithm>
#include <cassert>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace workcell::bench {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// n <= m rows of a dense n x m matrix; colOfRow gets the column of each row; false when some row
// cannot reach a free column through finite pairs
bool assignRows(int n, int m, const double* a, std::vector<int>& colOfRow) {
  const auto cols = static_cast<std::size_t>(m);
  // column m is a virtual one: it holds the row being inserted, the root of its search tree
  std::vector<double> u(static_cast<std::size_t>(n), 0.0);  // row potentials
  std::vector<double> v(cols + 1, 0.0);                     // column potentials
  std::vector<int> rowOfCol(cols + 1, -1);
  std::vector<double> minDist(cols + 1);  // reduced distance from the tree to each column
  std::vector<int> via(cols + 1, -1);     // the tree column whose row reaches the column best
  std::vector<char> inTree(cols + 1);

  for (int i = 0; i < n; ++i) {
    rowOfCol[cols] = i;
    std::fill(minDist.begin(), minDist.end(), kInf);
    std::fill(inTree.begin(), inTree.end(), 0);
    std::size_t col = cols;
    // grow the tree one tight column at a time until it reaches a free column
    do {
      inTree[col] = 1;
      const auto r = static_cast<std::size_t>(rowOfCol[col]);
      const double* rowCost = a + r * cols;
      double delta = kInf;
      std::size_t next = cols;
      for (std::size_t j = 0; j < cols; ++j) {
        if (inTree[j]) continue;
        const double reduced = rowCost[j] - u[r] - v[j];
        if (reduced < minDist[j]) {
          minDist[j] = reduced;
          via[j] = static_cast<int>(col);
        }
        // as in Jonker-Volgenant, a free column at the minimum distance ends the search at once
        if (minDist[j] < delta || (minDist[j] == delta && rowOfCol[j] < 0)) {
          delta = minDist[j];
          next = j;
        }
      }
      if (delta == kInf) return false;  // no free column reachable through finite pairs
      // dual step: tree rows up, tree columns down, so the arc into `next` becomes tight
      for (std::size_t j = 0; j <= cols; ++j) {
        if (inTree[j]) {
          u[static_cast<std::size_t>(rowOfCol[j])] += delta;
          v[j] -= delta;
        } else {
          minDist[j] -= delta;
        }
      }
      col = next;
    } while (rowOfCol[col] >= 0);

    // augment: shift each row one column along the path back to the root
    while (col != cols) {
      const auto previous = static_cast<std::size_t>(via[col]);
      rowOfCol[col] = rowOfCol[previous];
      col = previous;
    }
  }

  colOfRow.assign(static_cast<std::size_t>(n), -1);
  for (std::size_t j = 0; j < cols; ++j) {
    if (rowOfCol[j] >= 0) colOfRow[static_cast<std::size_t>(rowOfCol[j])] = static_cast<int>(j);
  }
  return true;
}

}  // namespace

ReferenceAssignment referenceAssignment(int rows, int cols, const std::vector<double>& cost) {
  assert(rows >= 0 && cols >= 0);
  assert(cost.size() == static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols));
  const auto nr = static_cast<std::size_t>(rows);
  const auto nc = static_cast<std::size_t>(cols);
  ReferenceAssignment result;
  result.col_of_row.assign(nr, -1);
  if (rows == 0 || cols == 0) {
    result.feasible = true;
    return result;
  }

  // the method inserts the shorter side one element at a time
  const bool transpose = rows > cols;
  std::vector<double> transposed;
  if (transpose) {
    transposed.resize(cost.size());
    for (std::size_t r = 0; r < nr; ++r) {
      for (std::size_t c = 0; c < nc; ++c) transposed[c * nr + r] = cost[r * nc + c];
    }
  }
  std::vector<int> assigned;
  const bool feasible =
      transpose ? assignRows(cols, rows, transposed.data(), assigned) : assignRows(rows, cols, cost.data(), assigned);
  if (!feasible) return result;

  result.feasible = true;
  if (transpose) {
    for (std::size_t c = 0; c < nc; ++c) result.col_of_row[static_cast<std::size_t>(assigned[c])] = static_cast<int>(c);
  } else {
    result.col_of_row = std::move(assigned);
  }
  for (std::size_t r = 0; r < nr; ++r) {
    const int c = result.col_of_row[r];
    if (c >= 0) result.cost += cost[r * nc + static_cast<std::size_t>(c)];
  }
  return result;
}

}  // namespace workcell::bench
