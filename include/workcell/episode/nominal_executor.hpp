#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <queue>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "workcell/exec/executor.hpp"
#include "workcell/exec/human_pace.hpp"
#include "workcell/job/job.hpp"

namespace workcell::episode {

/// Runs each task for its nominal duration from the job, jumping from event to event; the fast mode for
/// large studies. Robots take exactly the nominal time; a human takes it times humanPace() of the
/// episode's seed, so the same seed gives the same durations, whatever the policy.
class NominalExecutor final : public exec::Executor {
 public:
  /// Every worker takes exactly the nominal time.
  explicit NominalExecutor(const job::Job& job);
  /// People take humanPace() of this seed.
  NominalExecutor(const job::Job& job, std::uint64_t seed);
  // its queue of ends points into its own task table
  NominalExecutor(const NominalExecutor&) = delete;
  NominalExecutor& operator=(const NominalExecutor&) = delete;
  std::string_view name() const override { return "nominal"; }
  const bt::Clock& clock() const override { return clock_; }
  double estimate(const std::string& task, const std::string& worker) const override;
  std::optional<std::string> start(const std::string& task, const std::string& worker) override;
  exec::TaskProgress progress(const std::string& task) const override;
  void halt(const std::string& task) override;
  double nextEventTime() const override;
  void advanceTo(double t) override;

 private:
  struct Running {
    std::string worker;
    double start = 0;
    double duration = 0;
    double nominal = 0;  // the job's time, what the allocator is told
    bool halted = false;
    std::uint64_t serial = 0;  // which start of the task this is
  };
  // the end of one start of a task; stale once the task was halted or started again
  struct End {
    double t = 0;
    std::uint64_t serial = 0;
    const Running* run = nullptr;
    bool operator>(const End& other) const { return t > other.t; }
  };
  const job::Job& job_;
  struct TaskEntry {
    const job::Task* task = nullptr;
    std::size_t row = 0;  // the task's row of durations_
  };
  // the worker's index in the job (the first of its name), or the worker count for one it does not list
  std::size_t workerIndex(const std::string& worker) const;
  // the job's duration of the task for worker i (as workerIndex gives it): from the dense table for a
  // worker the job lists, from the task's own map by name for one it does not; NaN when it has none
  double nominalDuration(const TaskEntry& task, const std::string& worker, std::size_t i) const;

  std::unordered_map<std::string, TaskEntry> task_index_;
  std::unordered_map<std::string, std::size_t> worker_index_;
  std::vector<double> durations_;  // task row * workers + worker (job order); NaN where it has none
  bt::ManualClock clock_;
  std::unordered_map<std::string, Running> tasks_;
  // the ends still to come, earliest on top, so that the next event costs no scan of every task; stale
  // and past entries are dropped when they reach the top
  mutable std::priority_queue<End, std::vector<End>, std::greater<End>> ends_;
  std::uint64_t starts_ = 0;
  std::optional<exec::HumanPace> pace_;  // none: people take the nominal time
  std::vector<double> worked_;  // seconds each worker (job order) has worked so far
};

}  // namespace workcell::episode
