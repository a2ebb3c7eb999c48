#pragma once

#include <map>
#include <random>
#include <unordered_map>

#include "workcell/episode/executor.hpp"
#include "workcell/job/job.hpp"

namespace workcell::episode {

/// How much longer than nominal a person takes for a task: a lognormal factor of median 1 (the task's
/// spread, else the worker's), times 1 + fatigue x hours already worked, times n^-learning for the n-th
/// repetition (1-based). Draws from rng only when the spread is positive.
double humanPace(const job::Worker& worker, const job::Task& task, std::mt19937_64& rng, double worked_seconds,
                 int repetition);

/// Runs each task for its nominal duration from the job, jumping from event to event; the fast mode for
/// large studies. Robots take exactly the nominal time; a human takes it times a lognormal factor (median
/// 1, the worker's or task's spread) and the worker's fatigue and learning terms, drawn from the
/// episode's generator, so the same seed gives the same durations.
class NominalExecutor final : public Executor {
 public:
  /// rng is the episode's generator; without one every worker takes exactly the nominal time.
  explicit NominalExecutor(const job::Job& job, std::mt19937_64* rng = nullptr);
  /// With a generator of its own, seeded (when the episode's generator is not at hand).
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
  std::mt19937_64 own_rng_;
  std::mt19937_64* rng_;
  std::unordered_map<std::string, double> worked_;       // seconds each worker has worked so far
  std::map<std::pair<std::string, std::string>, int> repetitions_;  // (worker, task) -> times done
};

}  // namespace workcell::episode
