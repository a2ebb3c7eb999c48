#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "workcell/alloc/problem.hpp"
#include "workcell/alloc/solver.hpp"

namespace workcell::alloc {

/// What the allocator knows of a worker when it solves.
struct WorkerAvailability {
  bool available = true;  ///< Present in the workcell and not busy with a task.
  double elapsed = 0;     ///< t_ij, time spent so far on its current task (when busy).
  double nominal = 0;     ///< T_ij, nominal duration of its current task (when busy).
  /// The cost per second of its current task (its c over its nominal time; 1 when cost is time).
  double cost_per_second = 1;
};

/// How the availability cost g_i of docs/method.md section 5 is computed.
///
/// - "none": g_i = 0; only suitability counts.
/// - "binary": g_i = 0 if available, else b = 2 * maxCapableCost() (1 when that is 0), so
///   b > max c_ij and any available worker beats any busy one.
/// - "remaining": g_i = 0 if available, else a * (T - t) / T with a = maxCapableCost() of the
///   sub-problem; the ratio is clamped to [0, 1], and T <= 0 or a non-finite ratio counts as 0.
/// - "wait": g_i = 0 if available, else max(0, T - t) * cost_per_second: the expected wait, priced in
///   cost units.
/// - "greedy": no MILP and no availability cost: an earliest-finish-time list scheduler (see allocate).
class AvailabilityPolicy {
 public:
  virtual ~AvailabilityPolicy() = default;
  /// "none", "binary", "remaining", "wait" or "greedy".
  virtual std::string_view name() const = 0;
  /// Sets g_i on the problem for every worker (problem costs c_ij already set); throws
  /// std::invalid_argument unless there is one WorkerAvailability per worker.
  virtual void apply(Problem& problem, const std::vector<WorkerAvailability>& workers) const = 0;
  /// Allocates the problem's tasks. The availability costs: apply(), then the MILP with the chosen
  /// solver. A policy that schedules otherwise (greedy) overrides it.
  virtual Solution allocate(Problem& problem, const std::vector<WorkerAvailability>& workers,
                            SolverChoice solver) const;
  /// Whether allocate() solves the MILP of docs/method.md section 4 (false for greedy).
  virtual bool solvesMilp() const { return true; }
  /// Whether allocate() reads the problem's durations (Problem::duration): only greedy plans with
  /// them, so a caller may leave them out of the problem for the others.
  virtual bool readsDurations() const { return false; }
};

/// The policy with this name (see availabilityPolicyNames()); nullptr if unknown.
std::unique_ptr<AvailabilityPolicy> makeAvailabilityPolicy(std::string_view name);

/// The names makeAvailabilityPolicy accepts, in a stable order: none, binary, remaining, wait, greedy.
std::vector<std::string> availabilityPolicyNames();

/// An availability policy chosen for an episode, resolved when it is chosen: an unknown name is an
/// error where it is given (std::invalid_argument naming --policy and the names there are), and the
/// episode never parses it again. Copies share the one policy object, which is immutable.
class PolicyChoice {
 public:
  /// "remaining", the method's default.
  PolicyChoice();
  /// The policy of this name (see availabilityPolicyNames()).
  PolicyChoice(std::string_view name);  // NOLINT(google-explicit-constructor): a name is a choice
  PolicyChoice(const std::string& name) : PolicyChoice(std::string_view(name)) {}  // NOLINT
  PolicyChoice(const char* name) : PolicyChoice(std::string_view(name)) {}         // NOLINT
  /// A policy of the caller's own.
  explicit PolicyChoice(std::shared_ptr<const AvailabilityPolicy> policy);
  const AvailabilityPolicy& policy() const { return *policy_; }
  std::string name() const { return std::string(policy_->name()); }

 private:
  std::shared_ptr<const AvailabilityPolicy> policy_;
};

}  // namespace workcell::alloc
