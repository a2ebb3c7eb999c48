#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "workcell/alloc/problem.hpp"

namespace workcell::alloc {

/// What the allocator knows of a worker when it solves.
struct WorkerAvailability {
  bool available = true;  ///< Present in the workcell and not busy with a task.
  double elapsed = 0;     ///< t_ij, time spent so far on its current task (when busy).
  double nominal = 0;     ///< T_ij, nominal duration of its current task (when busy).
};

/// How the availability cost g_i of docs/method.md section 5 is computed.
///
/// - "none": g_i = 0; only suitability counts.
/// - "binary": g_i = 0 if available, else b = 2 * maxCapableCost() (1 when that is 0), so
///   b > max c_ij and any available worker beats any busy one.
/// - "remaining": g_i = 0 if available, else a * (T - t) / T with a = maxCapableCost() of the
///   sub-problem; the ratio is clamped to [0, 1], and T <= 0 or a non-finite ratio counts as 0.
class AvailabilityPolicy {
 public:
  virtual ~AvailabilityPolicy() = default;
  /// "none", "binary" or "remaining".
  virtual std::string_view name() const = 0;
  /// Sets g_i on the problem for every worker (problem costs c_ij already set); throws
  /// std::invalid_argument unless there is one WorkerAvailability per worker.
  virtual void apply(Problem& problem, const std::vector<WorkerAvailability>& workers) const = 0;
};

/// The policy with this name ("none", "binary", "remaining"); nullptr if unknown.
std::unique_ptr<AvailabilityPolicy> makeAvailabilityPolicy(std::string_view name);

/// The names makeAvailabilityPolicy accepts, in a stable order.
std::vector<std::string> availabilityPolicyNames();

}  // namespace workcell::alloc
