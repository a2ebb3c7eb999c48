#include "workcell/alloc/availability_policy.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace workcell::alloc {

namespace {

void checkSize(std::string_view policy, const Problem& problem, const std::vector<WorkerAvailability>& workers) {
  if (workers.size() != static_cast<std::size_t>(problem.workers())) {
    throw std::invalid_argument("availability policy '" + std::string(policy) + "': got " +
                                std::to_string(workers.size()) + " worker availabilities for a problem with " +
                                std::to_string(problem.workers()) + " workers");
  }
}

/// g_i = 0: only suitability counts.
class NonePolicy final : public AvailabilityPolicy {
 public:
  std::string_view name() const override { return "none"; }
  void apply(Problem& problem, const std::vector<WorkerAvailability>& workers) const override {
    checkSize(name(), problem, workers);
    for (int i = 0; i < problem.workers(); ++i) problem.setAvailabilityCost(i, 0.0);
  }
};

/// g_i = 0 if available, else b = 2 max c_ij (1 when that is 0).
class BinaryPolicy final : public AvailabilityPolicy {
 public:
  std::string_view name() const override { return "binary"; }
  void apply(Problem& problem, const std::vector<WorkerAvailability>& workers) const override {
    checkSize(name(), problem, workers);
    const double largest = problem.maxCapableCost();
    const double busy = largest > 0 ? 2.0 * largest : 1.0;
    for (int i = 0; i < problem.workers(); ++i) {
      problem.setAvailabilityCost(i, workers[static_cast<std::size_t>(i)].available ? 0.0 : busy);
    }
  }
};

/// g_i = 0 if available, else a (T - t) / T with a = max c_ij.
class RemainingPolicy final : public AvailabilityPolicy {
 public:
  std::string_view name() const override { return "remaining"; }
  void apply(Problem& problem, const std::vector<WorkerAvailability>& workers) const override {
    checkSize(name(), problem, workers);
    const double scale = problem.maxCapableCost();
    for (int i = 0; i < problem.workers(); ++i) {
      const WorkerAvailability& w = workers[static_cast<std::size_t>(i)];
      double ratio = 0.0;
      if (!w.available && w.nominal > 0) {
        ratio = (w.nominal - w.elapsed) / w.nominal;
        // overrun (t > T) and bad inputs both mean "about to be free"
        ratio = std::isnan(ratio) ? 0.0 : std::clamp(ratio, 0.0, 1.0);
      }
      problem.setAvailabilityCost(i, w.available ? 0.0 : scale * ratio);
    }
  }
};

}  // namespace

std::unique_ptr<AvailabilityPolicy> makeAvailabilityPolicy(std::string_view name) {
  if (name == "none") return std::make_unique<NonePolicy>();
  if (name == "binary") return std::make_unique<BinaryPolicy>();
  if (name == "remaining") return std::make_unique<RemainingPolicy>();
  return nullptr;
}

std::vector<std::string> availabilityPolicyNames() { return {"none", "binary", "remaining"}; }

}  // namespace workcell::alloc
