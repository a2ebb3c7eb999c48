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
    double busy = -1;  // read from the costs at the first busy worker: a pass over every pair
    for (int i = 0; i < problem.workers(); ++i) {
      if (workers[static_cast<std::size_t>(i)].available) {
        problem.setAvailabilityCost(i, 0.0);
        continue;
      }
      if (busy < 0) {
        const double largest = problem.maxCapableCost();
        busy = largest > 0 ? 2.0 * largest : 1.0;
      }
      problem.setAvailabilityCost(i, busy);
    }
  }
};

/// g_i = 0 if available, else a (T - t) / T with a = max c_ij.
class RemainingPolicy final : public AvailabilityPolicy {
 public:
  std::string_view name() const override { return "remaining"; }
  void apply(Problem& problem, const std::vector<WorkerAvailability>& workers) const override {
    checkSize(name(), problem, workers);
    double scale = -1;  // read from the costs at the first busy worker: a pass over every pair
    for (int i = 0; i < problem.workers(); ++i) {
      const WorkerAvailability& w = workers[static_cast<std::size_t>(i)];
      if (w.available) {
        problem.setAvailabilityCost(i, 0.0);
        continue;
      }
      double ratio = 0.0;
      if (w.nominal > 0) {
        ratio = (w.nominal - w.elapsed) / w.nominal;
        // overrun (t > T) and bad inputs both mean "about to be free"
        ratio = std::isnan(ratio) ? 0.0 : std::clamp(ratio, 0.0, 1.0);
      }
      if (scale < 0) scale = problem.maxCapableCost();
      problem.setAvailabilityCost(i, scale * ratio);
    }
  }
};

/// g_i = 0 if available, else the expected wait max(0, T - t) times the cost per second of its task.
class WaitPolicy final : public AvailabilityPolicy {
 public:
  std::string_view name() const override { return "wait"; }
  void apply(Problem& problem, const std::vector<WorkerAvailability>& workers) const override {
    checkSize(name(), problem, workers);
    for (int i = 0; i < problem.workers(); ++i) {
      const WorkerAvailability& w = workers[static_cast<std::size_t>(i)];
      double g = 0.0;
      if (!w.available) {
        g = std::max(0.0, w.nominal - w.elapsed) * std::max(0.0, w.cost_per_second);
        if (!std::isfinite(g)) g = 0.0;  // bad inputs mean "no known wait"
      }
      problem.setAvailabilityCost(i, g);
    }
  }
};

/// Earliest finish time list scheduling: the tasks in decreasing order of their shortest time (longest
/// first, ties by index), each to the capable worker that would finish it first, given when each worker
/// is free (now, or once its current task's nominal time is over) and what this pass gave it already.
/// Budgets are respected pair by pair; a task no worker can take within them is left unassigned.
class GreedyPolicy final : public AvailabilityPolicy {
 public:
  std::string_view name() const override { return "greedy"; }
  bool solvesMilp() const override { return false; }
  bool readsDurations() const override { return true; }
  void apply(Problem& problem, const std::vector<WorkerAvailability>& workers) const override {
    checkSize(name(), problem, workers);
    for (int i = 0; i < problem.workers(); ++i) problem.setAvailabilityCost(i, 0.0);
  }
  Solution allocate(Problem& problem, const std::vector<WorkerAvailability>& workers, SolverChoice) const override {
    apply(problem, workers);
    const int n = problem.workers(), l = problem.tasks();
    Solution s;
    s.worker_of_task.assign(static_cast<std::size_t>(l), -1);
    std::vector<double> ready(static_cast<std::size_t>(n), 0.0);
    for (int i = 0; i < n; ++i) {
      const WorkerAvailability& w = workers[static_cast<std::size_t>(i)];
      if (!w.available) ready[static_cast<std::size_t>(i)] = std::isfinite(w.nominal - w.elapsed) ? std::max(0.0, w.nominal - w.elapsed) : 0.0;
    }
    std::vector<double> shortest(static_cast<std::size_t>(l), -1.0);
    for (int j = 0; j < l; ++j) {
      for (int i = 0; i < n; ++i) {
        if (!problem.capable(i, j)) continue;
        double& m = shortest[static_cast<std::size_t>(j)];
        m = m < 0 ? problem.duration(i, j) : std::min(m, problem.duration(i, j));
      }
      if (shortest[static_cast<std::size_t>(j)] < 0) s.uncoverable_tasks.push_back(j);
    }
    std::vector<int> order;
    for (int j = 0; j < l; ++j) {
      if (shortest[static_cast<std::size_t>(j)] >= 0) order.push_back(j);
    }
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return shortest[static_cast<std::size_t>(a)] > shortest[static_cast<std::size_t>(b)];
    });
    std::vector<double> used(problem.budgets().size(), 0.0);
    auto usage = [&](std::size_t k, int i, int j) {
      const Budget& b = problem.budgets()[k];
      return b.usage.empty() ? 0.0 : b.usage[static_cast<std::size_t>(i) * static_cast<std::size_t>(l) + static_cast<std::size_t>(j)];
    };
    int blocked = 0;
    for (int j : order) {
      int best = -1;
      double best_finish = 0, best_duration = 0;
      for (int i = 0; i < n; ++i) {
        if (!problem.capable(i, j)) continue;
        bool fits = true;
        for (std::size_t k = 0; k < used.size() && fits; ++k) fits = used[k] + usage(k, i, j) <= problem.budgets()[k].limit + 1e-9;
        if (!fits) continue;
        const double d = problem.duration(i, j), finish = ready[static_cast<std::size_t>(i)] + d;
        if (best < 0 || finish < best_finish || (finish == best_finish && d < best_duration)) {
          best = i;
          best_finish = finish;
          best_duration = d;
        }
      }
      if (best < 0) {
        ++blocked;
        continue;
      }
      s.worker_of_task[static_cast<std::size_t>(j)] = best;
      ready[static_cast<std::size_t>(best)] = best_finish;
      for (std::size_t k = 0; k < used.size(); ++k) used[k] += usage(k, best, j);
      s.objective += problem.pairCost(best, j);
      s.start_order.push_back(j);
    }
    if (!s.uncoverable_tasks.empty()) {
      s.status = SolveStatus::kPartial;
    } else if (blocked > 0) {
      s.status = SolveStatus::kInfeasible;
      s.message = "greedy: " + std::to_string(blocked) + " task(s) fit no worker within the budgets";
    }
    return s;
  }
};

}  // namespace

Solution AvailabilityPolicy::allocate(Problem& problem, const std::vector<WorkerAvailability>& workers,
                                      SolverChoice solver) const {
  apply(problem, workers);
  return solveWith(solver, problem);
}

std::unique_ptr<AvailabilityPolicy> makeAvailabilityPolicy(std::string_view name) {
  if (name == "none") return std::make_unique<NonePolicy>();
  if (name == "binary") return std::make_unique<BinaryPolicy>();
  if (name == "remaining") return std::make_unique<RemainingPolicy>();
  if (name == "wait") return std::make_unique<WaitPolicy>();
  if (name == "greedy") return std::make_unique<GreedyPolicy>();
  return nullptr;
}

std::vector<std::string> availabilityPolicyNames() { return {"none", "binary", "remaining", "wait", "greedy"}; }

PolicyChoice::PolicyChoice() : policy_(std::make_shared<RemainingPolicy>()) {}

PolicyChoice::PolicyChoice(std::string_view name) : policy_(makeAvailabilityPolicy(name)) {
  if (!policy_) throw std::invalid_argument("--policy: unknown availability policy '" + std::string(name) + "'");
}

PolicyChoice::PolicyChoice(std::shared_ptr<const AvailabilityPolicy> policy) : policy_(std::move(policy)) {
  if (!policy_) throw std::invalid_argument("PolicyChoice: no policy");
}

}  // namespace workcell::alloc
