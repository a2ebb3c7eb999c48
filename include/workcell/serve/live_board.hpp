// What a live episode shows and hears: the state the page polls and the reports a person sends.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "workcell/episode/run.hpp"
#include "workcell/job/job.hpp"
#include "workcell/report/gantt.hpp"

namespace workcell::serve {

/// A person's report on a task they were given.
struct HumanReport {
  bool failed = false;
  std::string reason;
};

/// Why a report was not taken; the HTTP status it is answered with.
struct ReportRefusal {
  int status = 400;
  std::string error;
};

/// The one place the episode thread and the HTTP threads meet. The episode writes what happened (its
/// event lines, its clock, the tasks waiting for a person); the server reads snapshots and hands in
/// reports. Every member locks, so any thread may call any of them.
class LiveBoard {
 public:
  /// people: the human workers a person at the browser plays.
  LiveBoard(const job::Job& job, std::set<std::string> people);

  // the episode's side
  void setTime(double t);
  /// The episode's whole event log so far; events not seen before are taken into the task table.
  void absorb(const exec::EventLog& log);
  /// A task started now (the event line confirms it at the next step).
  void noteStart(const std::string& task, const std::string& worker, double t, double estimated);
  /// A task given to a person at the browser; it waits for their report.
  void waitForPerson(const std::string& task, const std::string& worker, double since, double nominal);
  /// True when some report came that the episode has not taken yet.
  bool hasReport() const;
  /// Waits until a report comes (true) or the time passes (false).
  bool waitForReport(std::chrono::steady_clock::time_point until) const;
  /// The task no longer waits (the tree halted it); a report that came for it is dropped.
  void cancelWait(const std::string& task);
  /// The report for a waiting task, once one came; the task then no longer waits.
  std::optional<HumanReport> takeReport(const std::string& task);
  /// The episode ended: the page shows its result from now on (the Gantt chart as gantt.svg has it).
  void finish(const episode::RunResult& result);
  /// The last rendered frame (PNG bytes) of a physics episode.
  void setFrame(std::string png);

  // the server's side
  /// GET /api/state: {"t", "status", "job", "makespan", "reason", "tasks": [...], "waiting": [...],
  /// "workers": [...], "events": N}.
  std::string stateJson() const;
  /// Event lines from index from on (the page asks for what it has not seen).
  std::vector<std::string> eventsFrom(std::size_t from) const;
  /// The Gantt chart of the episode so far: running tasks end at the current time.
  report::GanttPanel gantt() const;
  /// The last frame, empty before the first.
  std::string frame() const;
  /// POST /api/human/TASK: a person reports on a task of theirs; a refusal says why.
  std::optional<ReportRefusal> report(const std::string& task, const HumanReport& r);
  bool finished() const;
  const std::set<std::string>& people() const { return people_; }

 private:
  struct Row {
    std::string worker;
    std::string state = "pending";  // pending, running, done, failed
    double start = -1;
    double end = -1;
    double estimated = 0;
    double measured = 0;
    std::string reason;
  };
  struct Waiting {
    std::string worker;
    double since = 0;
    double nominal = 0;
    std::optional<HumanReport> report;
  };
  void absorbEvent(const exec::Event& e);
  bool reportPending() const;  // with the lock held

  const job::Job& job_;
  const std::set<std::string> people_;
  mutable std::mutex mutex_;
  mutable std::condition_variable reported_;  // a report came
  double t_ = 0;
  std::string status_ = "running";
  double makespan_ = 0;
  std::string reason_;
  std::vector<exec::Event> events_;
  std::vector<std::string> lines_;  // the same events as events.jsonl writes them
  std::vector<std::string> task_order_;  // job order
  std::map<std::string, Row> rows_;
  std::map<std::string, Waiting> waiting_;
  std::vector<double> group_starts_;
  std::string frame_;
  std::optional<report::GanttPanel> final_gantt_;
};

}  // namespace workcell::serve
