// An executor that runs an episode at a chosen pace and lets a person at a browser play human workers.
#pragma once

#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "workcell/episode/executor.hpp"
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
class LiveExecutor final : public episode::Executor {
 public:
  /// time_limit: the episode's (no step goes past it); cancel: stops a wait at once when it becomes true.
  LiveExecutor(const job::Job& job, std::unique_ptr<episode::Executor> inner, LiveBoard& board, double speed,
               double time_limit, const std::atomic<bool>* cancel = nullptr);
  std::string_view name() const override { return inner_->name(); }
  const bt::Clock& clock() const override { return clock_; }
  double estimate(const std::string& task, const std::string& worker) const override;
  std::string cannotDo(const std::string& task, const std::string& worker) const override;
  std::optional<std::string> start(const std::string& task, const std::string& worker) override;
  episode::TaskProgress progress(const std::string& task) const override;
  void halt(const std::string& task) override;
  double nextEventTime() const override;
  void advanceTo(double t) override;
  void takeEvents(episode::EventLog& log) override;
  episode::ExecutorFigures figures() const override { return inner_->figures(); }
  std::string fault() const override { return inner_->fault(); }
  /// The wrapped executor.
  episode::Executor& inner() { return *inner_; }

 private:
  struct PersonTask {
    std::string worker;
    double start = 0;
    double nominal = 0;
    std::optional<double> end;
    bool failed = false;
    bool announced = false;  // its end has been offered once as an event time
    std::string reason;
  };
  // takes the reports that came in since the last look; true when one did
  bool collectReports() const;
  // a person at the page has a task they have not reported yet
  bool personBusy() const;
  // the simulated time the wall clock stands for now
  double paceTime() const;

  const job::Job& job_;
  std::unique_ptr<episode::Executor> inner_;
  LiveBoard& board_;
  double speed_;
  double time_limit_;
  const std::atomic<bool>* cancel_;
  const episode::EventLog* log_ = nullptr;  // the episode's, known from the first takeEvents
  bt::ManualClock clock_;
  mutable std::map<std::string, PersonTask> people_tasks_;
  std::optional<std::chrono::steady_clock::time_point> wall_start_;
};

}  // namespace workcell::serve
