// An executor that runs an episode at a chosen pace and lets a person at a browser play human workers.
#pragma once

#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "workcell/exec/person_in_the_loop.hpp"
#include "workcell/job/job.hpp"
#include "workcell/serve/live_board.hpp"

namespace workcell::serve {

/// Wraps the executor the registry made:
/// - simulated time runs at `speed` times real time: advanceTo(t) returns no earlier than t / speed
///   seconds after the first step (the wall clock sets the pace only; the episode's clock stays the
///   simulated one). It moves the episode from event to event as `run` does, so the tree is ticked at
///   the same times and allocates as it would there;
/// - the tasks of the workers in `people` are given to the person at the browser (LiveBoard): such a
///   task runs until they report it done or failed, and ends at the simulated time of the report (a
///   report cuts the wait for the next event short);
/// - the board gets the time as it passes and the episode's new event lines.
/// Every other task is left to the wrapped executor.
class LiveExecutor final : public exec::PersonInTheLoop {
 public:
  /// time_limit: the episode's (no step goes past it); cancel: stops a wait at once when it becomes true.
  LiveExecutor(const job::Job& job, std::unique_ptr<exec::Executor> inner, LiveBoard& board, double speed,
               double time_limit, const std::atomic<bool>* cancel = nullptr);
  double nextEventTime() const override;
  void advanceTo(double t) override;
  void takeEvents(exec::EventLog& log) override;

 private:
  bool playedByPerson(const std::string& worker) const override;
  void innerStarted(const std::string& task, const std::string& worker) override;
  std::optional<std::string> tell(const std::string& task, const PersonTask& p, const job::Task& t) override;
  void halted(const std::string& task) override;
  // takes the reports that came in since the last look; true when one did
  bool collectReports() const;
  // the simulated time the wall clock stands for now
  double paceTime() const;

  LiveBoard& board_;
  double speed_;
  double time_limit_;
  const std::atomic<bool>* cancel_;
  const exec::EventLog* log_ = nullptr;  // the episode's, known from the first takeEvents
  std::optional<std::chrono::steady_clock::time_point> wall_start_;
};

}  // namespace workcell::serve
