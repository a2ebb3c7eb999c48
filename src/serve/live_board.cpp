#include "workcell/serve/live_board.hpp"

#include "workcell/report/event_json.hpp"
#include "workcell/report/run_report.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace workcell::serve {

using Json = nlohmann::json;

LiveBoard::LiveBoard(const job::Job& job, std::set<std::string> people) : job_(job), people_(std::move(people)) {
  for (const auto& t : job.tasks) {
    task_order_.push_back(t.name);
    rows_[t.name] = Row{};
  }
}

void LiveBoard::setTime(double t) {
  std::lock_guard lock(mutex_);
  t_ = t;
}

void LiveBoard::absorb(const exec::EventLog& log) {
  std::lock_guard lock(mutex_);
  for (std::size_t k = events_.size(); k < log.size(); ++k) {
    const exec::Event& e = log.events()[k];
    events_.push_back(e);
    lines_.push_back(report::eventJson(e));
    absorbEvent(e);
  }
}

// the task table follows the log: a start, then a finish or a fail
void LiveBoard::absorbEvent(const exec::Event& e) {
  if (exec::as<exec::GroupStarted>(e) != nullptr) {
    group_starts_.push_back(e.t);
    return;
  }
  if (const auto* start = exec::as<exec::TaskStarted>(e)) {
    auto it = rows_.find(start->task);
    if (it == rows_.end()) return;
    Row& r = it->second;
    r.worker = start->worker;
    r.state = "running";
    r.start = e.t;
    r.end = -1;
    r.estimated = start->estimated;
    return;
  }
  const auto* finish = exec::as<exec::TaskFinished>(e);
  const auto* fail = exec::as<exec::TaskFailed>(e);
  if (finish == nullptr && fail == nullptr) return;
  auto it = rows_.find(finish != nullptr ? finish->task : fail->task);
  if (it == rows_.end()) return;
  Row& r = it->second;
  // a task refused at its start has a fail event and no start event
  if (r.start < 0) r.start = e.t;
  if (r.worker.empty()) r.worker = finish != nullptr ? finish->worker : fail->worker;
  r.end = e.t;
  if (finish != nullptr) {
    r.measured = finish->measured;
    r.state = "done";
    r.reason.clear();
  } else {
    r.measured = fail->measured.value_or(e.t - r.start);
    r.state = "failed";
    r.reason = fail->reason;
  }
}

void LiveBoard::noteStart(const std::string& task, const std::string& worker, double t, double estimated) {
  std::lock_guard lock(mutex_);
  auto it = rows_.find(task);
  if (it == rows_.end()) return;
  it->second.worker = worker;
  it->second.state = "running";
  it->second.start = t;
  it->second.end = -1;
  it->second.estimated = estimated;
}

bool LiveBoard::reportPending() const {
  return std::any_of(waiting_.begin(), waiting_.end(), [](const auto& kv) { return kv.second.report.has_value(); });
}

bool LiveBoard::hasReport() const {
  std::lock_guard lock(mutex_);
  return reportPending();
}

bool LiveBoard::waitForReport(std::chrono::steady_clock::time_point until) const {
  std::unique_lock lock(mutex_);
  return reported_.wait_until(lock, until, [this] { return reportPending(); });
}

void LiveBoard::cancelWait(const std::string& task) {
  std::lock_guard lock(mutex_);
  waiting_.erase(task);
}

void LiveBoard::waitForPerson(const std::string& task, const std::string& worker, double since, double nominal) {
  std::lock_guard lock(mutex_);
  waiting_[task] = Waiting{worker, since, nominal, std::nullopt};
}

std::optional<HumanReport> LiveBoard::takeReport(const std::string& task) {
  std::lock_guard lock(mutex_);
  auto it = waiting_.find(task);
  if (it == waiting_.end() || !it->second.report) return std::nullopt;
  HumanReport r = *it->second.report;
  waiting_.erase(it);
  return r;
}

void LiveBoard::finish(const episode::RunResult& result) {
  report::GanttPanel final_gantt = report::ganttPanel(result, "job " + result.job + ", policy " + result.policy);
  std::lock_guard lock(mutex_);
  status_ = result.success ? "success" : "failure";
  makespan_ = result.makespan;
  reason_ = result.failure();
  t_ = std::max(t_, result.makespan);
  waiting_.clear();
  final_gantt_ = std::move(final_gantt);
}

void LiveBoard::setFrame(std::string png) {
  std::lock_guard lock(mutex_);
  frame_ = std::move(png);
}

bool LiveBoard::finished() const {
  std::lock_guard lock(mutex_);
  return status_ != "running";
}

std::string LiveBoard::stateJson() const {
  std::lock_guard lock(mutex_);
  Json s;
  s["job"] = job_.name;
  s["t"] = t_;
  s["status"] = status_;
  s["makespan"] = makespan_;
  if (!reason_.empty()) s["reason"] = reason_;
  s["events"] = events_.size();
  Json tasks = Json::array();
  for (const auto& name : task_order_) {
    const Row& r = rows_.at(name);
    Json o;
    o["task"] = name;
    o["worker"] = r.worker.empty() ? Json(nullptr) : Json(r.worker);
    o["state"] = r.state;
    o["start"] = r.start < 0 ? Json(nullptr) : Json(r.start);
    o["end"] = r.end < 0 ? Json(nullptr) : Json(r.end);
    o["estimated"] = r.state == "pending" ? Json(nullptr) : Json(r.estimated);
    if (!r.reason.empty()) o["reason"] = r.reason;
    tasks.push_back(std::move(o));
  }
  s["tasks"] = std::move(tasks);
  Json waiting = Json::array();
  for (const auto& [task, w] : waiting_) {
    if (w.report) continue;  // reported, about to be taken by the episode
    const job::Task* t = job_.findTask(task);
    Json o;
    o["task"] = task;
    o["worker"] = w.worker;
    o["what"] = t == nullptr || t->description.empty() ? "do task " + task : t->description;
    o["since"] = w.since;
    o["nominal"] = w.nominal;
    waiting.push_back(std::move(o));
  }
  s["waiting"] = std::move(waiting);
  Json workers = Json::array();
  for (const auto& w : job_.workers) {
    Json o;
    o["worker"] = w.name;
    o["kind"] = std::string(job::toString(w.kind));
    o["browser"] = people_.count(w.name) != 0;
    workers.push_back(std::move(o));
  }
  s["workers"] = std::move(workers);
  s["frame"] = !frame_.empty();
  return s.dump(-1, ' ', false, Json::error_handler_t::replace);
}

std::vector<std::string> LiveBoard::eventsFrom(std::size_t from) const {
  std::lock_guard lock(mutex_);
  if (from >= lines_.size()) return {};
  return {lines_.begin() + static_cast<std::ptrdiff_t>(from), lines_.end()};
}

report::GanttPanel LiveBoard::gantt() const {
  std::lock_guard lock(mutex_);
  if (final_gantt_) return *final_gantt_;
  // the episode so far as a result, so that the chart is drawn as gantt.svg will be: running tasks end now
  episode::RunResult r;
  r.job = job_.name;
  for (const auto& w : job_.workers) r.workers.push_back({w.name, w.kind, 0, 0});
  for (const auto& name : task_order_) {
    const Row& row = rows_.at(name);
    if (row.start < 0) continue;
    episode::TaskRecord t;
    t.task = name;
    t.worker = row.worker;
    t.start = row.start;
    t.end = row.end < 0 ? std::max(t_, row.start) : row.end;
    t.estimated = row.estimated;
    t.failed = row.state == "failed";
    if (t.failed) t.outcome = row.reason == "halted" ? episode::TaskOutcome::kHalted : episode::TaskOutcome::kFailed;
    t.reason = row.reason;
    r.tasks.push_back(std::move(t));
  }
  std::sort(r.tasks.begin(), r.tasks.end(), [](const auto& a, const auto& b) { return a.start < b.start; });
  for (double g : group_starts_) r.groups.push_back({"", g, -1});
  for (const auto& e : events_) r.events.add(e);
  return report::ganttPanel(r, "job " + job_.name + ", so far");
}

std::string LiveBoard::frame() const {
  std::lock_guard lock(mutex_);
  return frame_;
}

std::optional<ReportRefusal> LiveBoard::report(const std::string& task, const HumanReport& r) {
  std::lock_guard lock(mutex_);
  if (status_ != "running") return ReportRefusal{409, "the episode has ended"};
  if (rows_.count(task) == 0) return ReportRefusal{404, "the job has no task named '" + task + "'"};
  auto it = waiting_.find(task);
  if (it == waiting_.end()) {
    return ReportRefusal{409, "task '" + task + "' is not waiting for a report from a person at the browser"};
  }
  if (it->second.report) return ReportRefusal{409, "task '" + task + "' has been reported already"};
  it->second.report = r;
  reported_.notify_all();
  return std::nullopt;
}

}  // namespace workcell::serve
