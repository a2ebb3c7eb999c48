#pragma once

#include <algorithm>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace workcell::alloc {

/// One joint worker-task budget k: sum_(i,j) usage(i,j) x_ij <= limit.
struct Budget {
  std::string name;           ///< Shown in messages; "budget <k>" is used when empty.
  double limit = 0;           ///< T_k, the limit of the budget.
  std::vector<double> usage;  ///< t_ij, N*L row-major (worker-major: usage[i * L + j]); empty means all zero.
};

/// The allocation problem of one RoleAllocator tick (docs/method.md section 4).
///
/// N workers, L tasks, cost c_ij >= 0 per pair, a capability flag per pair, an availability
/// cost g_i >= 0 per worker and optional joint budgets. Indices out of range throw
/// std::out_of_range; negative or non-finite costs throw std::invalid_argument.
class Problem {
 public:
  /// A problem with every pair capable, every cost 0, every g_i 0 and no budgets.
  Problem(int workers, int tasks);

  /// N, the number of workers.
  int workers() const { return workers_; }
  /// L, the number of tasks.
  int tasks() const { return tasks_; }

  /// Sets c_ij; throws std::invalid_argument if c is negative or not finite.
  void setCost(int i, int j, double c);
  /// c_ij.
  double cost(int i, int j) const { return cost_[index(i, j)]; }

  /// Sets the time worker i needs for task j, when it is not c_ij (what a scheduling policy such as
  /// greedy plans with); throws std::invalid_argument if d is negative or not finite.
  void setDuration(int i, int j, double d);
  /// The time worker i needs for task j: the one set, else c_ij (the cost is the time).
  double duration(int i, int j) const {
    const std::size_t k = index(i, j);
    return duration_.empty() || duration_[k] != duration_[k] ? cost_[k] : duration_[k];
  }

  /// Sets task j for every worker at once: c_ij = cost[i], incapable where cost[i] is NaN; the duration
  /// where duration (may be null) holds one that is not NaN. Throws std::invalid_argument as setCost
  /// and setDuration do, or std::out_of_range for j.
  void setTask(int j, const double* cost, const double* duration);

  /// Marks whether worker i is able to do task j (x_ij = 0 when not).
  void setCapable(int i, int j, bool capable);
  /// Whether worker i is able to do task j.
  bool capable(int i, int j) const { return capable_[index(i, j)] != 0; }

  /// Sets g_i; throws std::invalid_argument if g is negative or not finite.
  void setAvailabilityCost(int i, double g) {
    const std::size_t k = worker(i);
    if (!(g >= 0 && g <= std::numeric_limits<double>::max())) throwBadAvailabilityCost(i, g);
    availability_[k] = g;
    availabilityBound_ = std::max(availabilityBound_, g);
  }
  /// g_i.
  double availabilityCost(int i) const { return availability_[worker(i)]; }

  /// Adds a budget row; throws std::invalid_argument if usage is neither empty nor N*L long or holds non-finite values.
  void addBudget(Budget b);
  /// The budgets in the order they were added.
  const std::vector<Budget>& budgets() const { return budgets_; }

  /// The max of c_ij over capable pairs, 0 if there are none (g_i not included).
  double maxCapableCost() const;

  /// The N*L costs c_ij, worker-major (c_ij at [i * L + j]), for solvers that read the matrix in bulk.
  const double* costData() const { return cost_.data(); }
  /// The N*L capability flags, worker-major, 0 = incapable.
  const unsigned char* capableData() const { return capable_.data(); }
  /// The N availability costs g_i.
  const double* availabilityData() const { return availability_.data(); }

  /// An upper bound of every c_ij + g_i: the largest cost and the largest g_i ever set (O(1); a value
  /// lowered later leaves the bound where it was).
  double pairCostBound() const { return costBound_ + availabilityBound_; }

  /// c_ij + g_i, what choosing pair (i, j) adds to the objective.
  double pairCost(int i, int j) const { return cost_[index(i, j)] + availability_[worker(i)]; }

 private:
  // always-on range checks, inline so the solvers' O(N L) reads stay cheap
  std::size_t index(int i, int j) const {
    if (i < 0 || i >= workers_ || j < 0 || j >= tasks_) throwPairOutOfRange(i, j);
    return static_cast<std::size_t>(i) * static_cast<std::size_t>(tasks_) + static_cast<std::size_t>(j);
  }
  std::size_t worker(int i) const {
    if (i < 0 || i >= workers_) throwWorkerOutOfRange(i);
    return static_cast<std::size_t>(i);
  }
  [[noreturn]] void throwPairOutOfRange(int i, int j) const;
  [[noreturn]] void throwWorkerOutOfRange(int i) const;
  [[noreturn]] static void throwBadAvailabilityCost(int i, double g);

  int workers_ = 0;
  int tasks_ = 0;
  std::vector<double> cost_;           // N*L, worker-major
  std::vector<double> duration_;        // N*L, worker-major, NaN where none was set; empty until one is
  std::vector<unsigned char> capable_;  // N*L, worker-major
  std::vector<double> availability_;    // N
  double costBound_ = 0;                // max of every c_ij set
  double availabilityBound_ = 0;        // max of every g_i set
  std::vector<Budget> budgets_;
};

}  // namespace workcell::alloc
