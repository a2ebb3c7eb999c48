#pragma once

#include <map>
#include <cstdint>
#include <optional>
#include <string_view>
#include <unordered_map>

#include "workcell/episode/executor.hpp"
#include "workcell/job/job.hpp"

namespace workcell::episode {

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

/// Runs each task for its nominal duration from the job, jumping from event to event; the fast mode for
/// large studies. Robots take exactly the nominal time; a human takes it times humanPace() of the
/// episode's seed, so the same seed gives the same durations, whatever the policy.
class NominalExecutor final : public Executor {
 public:
  /// Every worker takes exactly the nominal time.
  explicit NominalExecutor(const job::Job& job);
  /// People take humanPace() of this seed.
  NominalExecutor(const job::Job& job, std::uint64_t seed);
  std::string_view name() const override { return "nominal"; }
  const bt::Clock& clock() const override { return clock_; }
  double estimate(const std::string& task, const std::string& worker) const override;
  std::optional<std::string> start(const std::string& task, const std::string& worker) override;
  TaskProgress progress(const std::string& task) const override;
  void halt(const std::string& task) override;
  double nextEventTime() const override;
  void advanceTo(double t) override;

 private:
  struct Running {
    std::string worker;
    double start = 0;
    double duration = 0;
    bool halted = false;
  };
  const job::Job& job_;
  std::unordered_map<std::string, const job::Task*> task_index_;
  bt::ManualClock clock_;
  std::unordered_map<std::string, Running> tasks_;
  std::optional<std::uint64_t> seed_;  // none: people take the nominal time
  std::unordered_map<std::string, double> worked_;       // seconds each worker has worked so far
  std::map<std::pair<std::string, std::string>, int> repetitions_;  // (worker, task) -> times done
};

}  // namespace workcell::episode
