// How long a person takes: one model for every executor that runs people.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <utility>

#include "workcell/job/job.hpp"

namespace workcell::exec {

/// A standard normal draw that is a function of (seed, task, worker, repetition) alone, never of the order
/// in which draws are made: common random numbers, so that under one seed every policy sees the same
/// person take the same time for the same task. Computed from a SplitMix64 hash of its arguments and a
/// Box-Muller transform, so it is the same on every platform.
double humanNormal(std::uint64_t seed, std::string_view task, std::string_view worker, int repetition);

/// How much longer than nominal a person takes for a task: a lognormal factor of median 1 (the task's
/// spread, else the worker's; exp(spread x humanNormal(...))), times 1 + fatigue x hours already worked,
/// times n^-learning for the n-th repetition (1-based) of this task by this worker.
double humanPace(const job::Worker& worker, const job::Task& task, std::uint64_t seed, double worked_seconds,
                 int repetition);

/// The pace model of one episode: it counts each person's repetitions of each task, so an executor
/// only says how long the person has worked so far (each executor counts that its own way: the nominal
/// executor from the drawn durations, the physics executor from the times the tasks took).
class HumanPace {
 public:
  explicit HumanPace(std::uint64_t seed) : seed_(seed) {}
  /// humanPace() for the next repetition of task by worker.
  double next(const job::Worker& worker, const job::Task& task, double worked_seconds) {
    return humanPace(worker, task, seed_, worked_seconds, ++repetitions_[{worker.name, task.name}]);
  }

 private:
  std::uint64_t seed_;
  std::map<std::pair<std::string, std::string>, int> repetitions_;  // (worker, task) -> times started
};

}  // namespace workcell::exec
