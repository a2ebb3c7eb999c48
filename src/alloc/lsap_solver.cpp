#include <algorithm>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "canonical.hpp"
#include "workcell/alloc/solver.hpp"

namespace workcell::alloc {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Min-cost maximum matching of a dense n x m matrix (n <= m), +inf marking forbidden pairs.
///
/// Successive shortest paths in S -> row -> col -> T: each round one multi-source Dijkstra from
/// every free row at once (reduced costs with node potentials keep every arc >= 0), augmenting
/// along the globally shortest path to any free column. Every intermediate matching is then a
/// min-cost matching of its size, and the last one (no augmenting path left, or every row
/// matched) is min-cost among the maximum matchings.
///
/// Invariants: free rows keep potential 0 = pi(S), free columns keep potential pi(T), so a
/// Dijkstra can start every free row at distance 0 and stop at the first free column it settles.
class DenseLsap {
 public:
  DenseLsap(int rows, int cols, std::vector<double> cost)
      : n_(rows), m_(cols), a_(std::move(cost)) {
    const auto n = static_cast<std::size_t>(n_);
    const auto m = static_cast<std::size_t>(m_);
    rowCol_.assign(n, -1);
    colRow_.assign(m, -1);
    rowPi_.assign(n, 0.0);
    colPi_.assign(m, 0.0);
    dist_.assign(m, kInf);
    pred_.assign(m, -1);
    remaining_.assign(m, 0);
    settled_.reserve(m);
    freeMin_.assign(m, kInf);
    freeArg_.assign(m, -1);
    // the best free row per column: free rows have potential 0, so it seeds each Dijkstra
    for (int c = 0; c < m_; ++c) refreshFreeMin(c);
  }

  void solve() {
    for (int round = 0; round < n_; ++round) {
      if (!augment()) break;
    }
  }

  const std::vector<int>& rowCol() const { return rowCol_; }
  const std::vector<double>& rowPi() const { return rowPi_; }
  const std::vector<double>& colPi() const { return colPi_; }
  double sinkPi() const { return sinkPi_; }

 private:
  double at(int r, int c) const {
    return a_[static_cast<std::size_t>(r) * static_cast<std::size_t>(m_) + static_cast<std::size_t>(c)];
  }

  void refreshFreeMin(int c) {
    double best = kInf;
    int arg = -1;
    for (int r = 0; r < n_; ++r) {
      if (rowCol_[static_cast<std::size_t>(r)] >= 0) continue;
      const double v = at(r, c);
      if (v < best) {
        best = v;
        arg = r;
      }
    }
    freeMin_[static_cast<std::size_t>(c)] = best;
    freeArg_[static_cast<std::size_t>(c)] = arg;
  }

  // one Dijkstra + augmentation; false when no free column is reachable
  bool augment() {
    // unsettled columns live in remaining_[0, left), so each step scans only those
    int left = m_;
    settled_.clear();
    int sink = -1;
    // seed: every free row at distance 0, and free rows have potential 0
    double best = kInf;
    int bestAt = -1;
    for (int c = 0; c < m_; ++c) {
      const auto ck = static_cast<std::size_t>(c);
      remaining_[ck] = c;
      const double d = freeMin_[ck] - colPi_[ck];
      dist_[ck] = d;
      pred_[ck] = freeArg_[ck];
      if (d < best || (d == best && colRow_[ck] < 0)) {
        best = d;
        bestAt = c;
      }
    }
    for (;;) {
      if (bestAt < 0 || best == kInf) return false;
      const int next = remaining_[static_cast<std::size_t>(bestAt)];
      remaining_[static_cast<std::size_t>(bestAt)] = remaining_[static_cast<std::size_t>(--left)];
      settled_.push_back(next);
      const int row = colRow_[static_cast<std::size_t>(next)];
      if (row < 0) {
        sink = next;
        break;
      }
      // the matched arc back to the row is tight, so the row sits at the same distance; relax
      // the unsettled columns from it and pick the closest in the same pass
      const double base = best + rowPi_[static_cast<std::size_t>(row)];
      const double* costs = &a_[static_cast<std::size_t>(row) * static_cast<std::size_t>(m_)];
      best = kInf;
      bestAt = -1;
      for (int k = 0; k < left; ++k) {
        const int c = remaining_[static_cast<std::size_t>(k)];
        const auto ck = static_cast<std::size_t>(c);
        double d = dist_[ck];
        const double through = base + costs[c] - colPi_[ck];
        if (through < d) {
          d = through;
          dist_[ck] = d;
          pred_[ck] = row;
        }
        // a free column wins ties: it ends the search
        if (d < best || (d == best && colRow_[ck] < 0)) {
          best = d;
          bestAt = k;
        }
      }
    }

    // potentials += min(distance, distance to T); unsettled nodes all get the sink distance
    const double toSink = dist_[static_cast<std::size_t>(sink)];
    for (int r = 0; r < n_; ++r) {
      if (rowCol_[static_cast<std::size_t>(r)] >= 0) rowPi_[static_cast<std::size_t>(r)] += toSink;
    }
    for (int c = 0; c < m_; ++c) colPi_[static_cast<std::size_t>(c)] += toSink;
    for (const int c : settled_) {
      const double back = toSink - dist_[static_cast<std::size_t>(c)];
      colPi_[static_cast<std::size_t>(c)] -= back;
      const int r = colRow_[static_cast<std::size_t>(c)];
      if (r >= 0) rowPi_[static_cast<std::size_t>(r)] -= back;
    }
    sinkPi_ += toSink;

    // flip the path; its first row leaves the free set
    int c = sink;
    int origin = -1;
    for (;;) {
      const int r = pred_[static_cast<std::size_t>(c)];
      const int previous = rowCol_[static_cast<std::size_t>(r)];
      rowCol_[static_cast<std::size_t>(r)] = c;
      colRow_[static_cast<std::size_t>(c)] = r;
      if (previous < 0) {
        origin = r;
        break;
      }
      c = previous;
    }
    for (int col = 0; col < m_; ++col) {
      if (freeArg_[static_cast<std::size_t>(col)] == origin) refreshFreeMin(col);
    }
    return true;
  }

  int n_;
  int m_;
  std::vector<double> a_;  // row-major n x m, +inf = forbidden
  std::vector<int> rowCol_;
  std::vector<int> colRow_;
  std::vector<double> rowPi_;
  std::vector<double> colPi_;
  double sinkPi_ = 0;
  std::vector<double> dist_;
  std::vector<int> pred_;
  std::vector<int> remaining_;
  std::vector<int> settled_;
  std::vector<double> freeMin_;  // per column, min cost over free rows
  std::vector<int> freeArg_;     // and the row giving it
};

}  // namespace

Solution LsapSolver::solve(const Problem& problem) const {
  if (!problem.budgets().empty()) {
    throw std::invalid_argument("LsapSolver: the problem has " + std::to_string(problem.budgets().size()) +
                                " budget constraint(s); budgets need the MILP solver (glpk), lsap handles only "
                                "problems without budgets");
  }
  const int n = problem.workers();
  const int l = problem.tasks();

  // the smaller side becomes the rows
  const bool transpose = n > l;
  const int rows = transpose ? l : n;
  const int cols = transpose ? n : l;
  std::vector<double> matrix(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols), kInf);
  for (int i = 0; i < n; ++i) {
    const double g = problem.availabilityCost(i);
    for (int j = 0; j < l; ++j) {
      if (!problem.capable(i, j)) continue;
      const int r = transpose ? j : i;
      const int c = transpose ? i : j;
      matrix[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) + static_cast<std::size_t>(c)] =
          problem.cost(i, j) + g;
    }
  }
  DenseLsap lsap(rows, cols, std::move(matrix));
  lsap.solve();

  std::vector<int> workerOfTask(static_cast<std::size_t>(l), -1);
  detail::Potentials potentials;
  const auto& rowCol = lsap.rowCol();
  if (transpose) {
    for (int r = 0; r < rows; ++r) workerOfTask[static_cast<std::size_t>(r)] = rowCol[static_cast<std::size_t>(r)];
    // reversing every arc of the network negates the potentials and swaps S and T
    potentials.worker.resize(static_cast<std::size_t>(n));
    potentials.task.resize(static_cast<std::size_t>(l));
    for (int i = 0; i < n; ++i) potentials.worker[static_cast<std::size_t>(i)] = -lsap.colPi()[static_cast<std::size_t>(i)];
    for (int j = 0; j < l; ++j) potentials.task[static_cast<std::size_t>(j)] = -lsap.rowPi()[static_cast<std::size_t>(j)];
    potentials.source = -lsap.sinkPi();
    potentials.sink = 0;
  } else {
    for (int r = 0; r < rows; ++r) {
      const int c = rowCol[static_cast<std::size_t>(r)];
      if (c >= 0) workerOfTask[static_cast<std::size_t>(c)] = r;
    }
    potentials.worker = lsap.rowPi();
    potentials.task = lsap.colPi();
    potentials.source = 0;
    potentials.sink = lsap.sinkPi();
  }
  detail::canonicalise(problem, workerOfTask, &potentials);
  return detail::makeSolution(problem, std::move(workerOfTask));
}

}  // namespace workcell::alloc
