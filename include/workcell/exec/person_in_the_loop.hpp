// Human workers played by people outside the simulation: at a terminal, through a program, at a browser.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>

#include "workcell/exec/executor.hpp"
#include "workcell/job/job.hpp"

namespace workcell::exec {

/// Wraps an executor and gives the tasks of some human workers to people outside the simulation: such a
/// task runs until its person reports it done or failed, and ends at the reported time. Every other task
/// is the wrapped executor's. How a person is told a task and how reports come in is the subclass's (the
/// text channel of `workcell run --human-in`, the browser of `workcell serve`).
class PersonInTheLoop : public Executor {
 public:
  PersonInTheLoop(const job::Job& job, std::unique_ptr<Executor> inner);
  std::string_view name() const override { return inner_->name(); }
  const bt::Clock& clock() const override { return clock_; }
  double estimate(const std::string& task, const std::string& worker) const override;
  std::string cannotDo(const std::string& task, const std::string& worker) const override;
  std::optional<std::string> start(const std::string& task, const std::string& worker) override;
  TaskProgress progress(const std::string& task) const override;
  /// A task that has not ended by now is halted; one whose end has come stands.
  void halt(const std::string& task) override;
  void takeEvents(EventLog& log) override { inner_->takeEvents(log); }
  ExecutorFigures figures() const override { return inner_->figures(); }
  std::string fault() const override { return inner_->fault(); }
  /// The wrapped executor.
  Executor& inner() { return *inner_; }
  const Executor& inner() const { return *inner_; }

 protected:
  /// A task a person plays.
  struct PersonTask {
    std::string worker;
    double start = 0;
    double nominal = 0;
    std::optional<double> end;  // known once reported
    bool failed = false;
    bool announced = false;  // its end has been offered once as an event time
    std::string reason;
  };
  /// Whether a person plays this worker.
  virtual bool playedByPerson(const std::string& worker) const = 0;
  /// Tells the person of a task that starts now; why not, when they cannot be told.
  virtual std::optional<std::string> tell(const std::string& task, const PersonTask& p, const job::Task& t) = 0;
  /// A task of the wrapped executor started (the browser shows it).
  virtual void innerStarted(const std::string& task, const std::string& worker) {
    (void)task;
    (void)worker;
  }
  /// A person's task was halted before its end.
  virtual void halted(const std::string& task) { (void)task; }
  /// Offers each reported end once as an event: true when one is due now (its end has come).
  bool announceEnd() const;
  /// Some person has a task they have not reported yet.
  bool personBusy() const;

  const job::Job& job_;
  bt::ManualClock clock_;
  mutable std::map<std::string, PersonTask> people_tasks_;

 private:
  std::unique_ptr<Executor> inner_;
};

}  // namespace workcell::exec
