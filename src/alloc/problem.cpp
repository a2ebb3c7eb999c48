#include "workcell/alloc/problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace workcell::alloc {

Problem::Problem(int workers, int tasks) : workers_(workers), tasks_(tasks) {
  if (workers < 0 || tasks < 0) {
    throw std::invalid_argument("alloc::Problem: negative size (" + std::to_string(workers) + " workers, " +
                                std::to_string(tasks) + " tasks)");
  }
  const auto pairs = static_cast<std::size_t>(workers) * static_cast<std::size_t>(tasks);
  cost_.assign(pairs, 0.0);
  capable_.assign(pairs, 1);
  availability_.assign(static_cast<std::size_t>(workers), 0.0);
}

void Problem::throwPairOutOfRange(int i, int j) const {
  throw std::out_of_range("alloc::Problem: pair (" + std::to_string(i) + ", " + std::to_string(j) +
                          ") out of range for " + std::to_string(workers_) + " workers x " +
                          std::to_string(tasks_) + " tasks");
}

void Problem::throwWorkerOutOfRange(int i) const {
  throw std::out_of_range("alloc::Problem: worker " + std::to_string(i) + " out of range for " +
                          std::to_string(workers_) + " workers");
}

void Problem::setCost(int i, int j, double c) {
  const std::size_t k = index(i, j);
  if (!std::isfinite(c) || c < 0) {
    throw std::invalid_argument("alloc::Problem: cost of worker " + std::to_string(i) + " for task " +
                                std::to_string(j) + " must be finite and >= 0, got " + std::to_string(c));
  }
  cost_[k] = c;
  costBound_ = std::max(costBound_, c);
}

void Problem::setDuration(int i, int j, double d) {
  const std::size_t k = index(i, j);
  if (!std::isfinite(d) || d < 0) {
    throw std::invalid_argument("alloc::Problem: duration of worker " + std::to_string(i) + " for task " +
                                std::to_string(j) + " must be finite and >= 0, got " + std::to_string(d));
  }
  if (duration_.empty()) duration_.assign(cost_.size(), std::numeric_limits<double>::quiet_NaN());
  duration_[k] = d;
}

void Problem::setTask(int j, const double* cost, const double* duration) {
  if (j < 0 || j >= tasks_) throwPairOutOfRange(0, j);  // the range, once for the whole column
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const int n = workers_;
  // one read of the column to check it: a NaN cost is "incapable", a NaN duration "none"; anything
  // else must be finite and >= 0. min and max skip NaN (a comparison with it is false), so the
  // column is valid when its smallest value is >= 0 and its largest finite.
  double lo = kInf, hi = -kInf, durationLo = kInf, durationHi = -kInf;
  for (int i = 0; i < n; ++i) {
    lo = std::min(lo, cost[i]);
    hi = std::max(hi, cost[i]);
  }
  if (duration != nullptr) {
    for (int i = 0; i < n; ++i) {
      durationLo = std::min(durationLo, duration[i]);
      durationHi = std::max(durationHi, duration[i]);
    }
  }
  // a duration of an incapable pair is never read: a bad one sends the column down the checked path,
  // which then finds nothing to refuse
  const bool bad = lo < 0 || hi == kInf || durationLo < 0 || durationHi == kInf;
  const bool timed = durationLo <= durationHi;
  const double bound = std::max(costBound_, hi);
  if (bad) {
    // the first value refused, with the message its own setter gives
    for (int i = 0; i < n; ++i) {
      if (std::isnan(cost[i])) continue;
      setCost(i, j, cost[i]);
      if (duration != nullptr && !std::isnan(duration[i])) setDuration(i, j, duration[i]);
    }
  }
  if (timed && duration_.empty()) duration_.assign(cost_.size(), std::numeric_limits<double>::quiet_NaN());
  costBound_ = bound;
  // then the writes, down the worker-major column; local pointers, since a store through the flags'
  // unsigned char may alias anything and would make the compiler reload every member
  const auto l = static_cast<std::size_t>(tasks_);
  double* costs = cost_.data();
  unsigned char* capable = capable_.data();
  double* durations = timed ? duration_.data() : nullptr;
  std::size_t k = static_cast<std::size_t>(j);
  for (int i = 0; i < n; ++i, k += l) {
    const double c = cost[i];
    const bool able = c == c;
    capable[k] = able ? 1 : 0;
    if (!able) continue;
    costs[k] = c;
    if (durations != nullptr && duration[i] == duration[i]) durations[k] = duration[i];
  }
}

void Problem::setCapable(int i, int j, bool capable) { capable_[index(i, j)] = capable ? 1 : 0; }

void Problem::throwBadAvailabilityCost(int i, double g) {
  throw std::invalid_argument("alloc::Problem: availability cost of worker " + std::to_string(i) +
                              " must be finite and >= 0, got " + std::to_string(g));
}

void Problem::addBudget(Budget b) {
  const std::string label = b.name.empty() ? "budget " + std::to_string(budgets_.size()) : "budget '" + b.name + "'";
  if (!b.usage.empty() && b.usage.size() != cost_.size()) {
    throw std::invalid_argument("alloc::Problem: " + label + " has " + std::to_string(b.usage.size()) +
                                " usage entries, expected 0 or N*L = " + std::to_string(cost_.size()));
  }
  if (!std::isfinite(b.limit)) {
    throw std::invalid_argument("alloc::Problem: " + label + " has a non-finite limit");
  }
  if (!std::all_of(b.usage.begin(), b.usage.end(), [](double u) { return std::isfinite(u); })) {
    throw std::invalid_argument("alloc::Problem: " + label + " has a non-finite usage entry");
  }
  budgets_.push_back(std::move(b));
}

double Problem::maxCapableCost() const {
  double best = 0;
  for (std::size_t k = 0; k < cost_.size(); ++k) {
    if (capable_[k] != 0) best = std::max(best, cost_[k]);
  }
  return best;
}

}  // namespace workcell::alloc
