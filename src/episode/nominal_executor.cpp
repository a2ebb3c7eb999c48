#include "workcell/episode/nominal_executor.hpp"

#include <cassert>
#include <cmath>
#include <limits>

#include "worker_rows.hpp"

namespace workcell::episode {

NominalExecutor::NominalExecutor(const job::Job& job, std::uint64_t seed) : NominalExecutor(job) { pace_.emplace(seed); }

NominalExecutor::NominalExecutor(const job::Job& job) : job_(job) {
  const std::size_t n = job.workers.size();
  // a task's durations as a row over the workers: a start then reads one entry, not the task's map
  const detail::WorkerRows rows(job.workers);
  durations_.assign(job.tasks.size() * n, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t t = 0; t < job.tasks.size(); ++t) {
    task_index_[job.tasks[t].name] = TaskEntry{&job.tasks[t], t};
    rows.fill(job.tasks[t].duration, durations_.data() + t * n);
  }
  // the first of a name, as job::Job::findWorker finds it
  for (std::size_t i = 0; i < n; ++i) worker_index_.emplace(job.workers[i].name, i);
  worked_.assign(n, 0.0);
}

std::size_t NominalExecutor::workerIndex(const std::string& worker) const {
  auto known = worker_index_.find(worker);
  return known == worker_index_.end() ? job_.workers.size() : known->second;
}

double NominalExecutor::nominalDuration(const TaskEntry& task, const std::string& worker, std::size_t i) const {
  if (i < job_.workers.size()) return durations_[task.row * job_.workers.size() + i];
  auto it = task.task->duration.find(worker);
  return it == task.task->duration.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
}

double NominalExecutor::estimate(const std::string& task, const std::string& worker) const {
  auto found = task_index_.find(task);
  if (found == task_index_.end()) return 0;
  const double d = nominalDuration(found->second, worker, workerIndex(worker));
  return std::isnan(d) ? 0 : d;
}

std::optional<std::string> NominalExecutor::start(const std::string& task, const std::string& worker) {
  auto found = task_index_.find(task);
  if (found == task_index_.end()) return "unknown task '" + task + "'";
  const job::Task* t = found->second.task;
  // a worker the job does not list (a hand-made job) works as a robot
  const std::size_t i = workerIndex(worker);
  const double nominal = nominalDuration(found->second, worker, i);
  if (std::isnan(nominal)) return "worker '" + worker + "' cannot do task '" + task + "'";
  auto it = tasks_.find(task);
  // a task may run again once it has ended (a Repeat over its group, say), never twice at once
  if (it != tasks_.end() && !it->second.halted && clock_.now() < it->second.start + it->second.duration) {
    return "task '" + task + "' is already running";
  }
  double duration = nominal;
  if (i < job_.workers.size() && job_.workers[i].kind == job::WorkerKind::kHuman && pace_) {
    // a person takes what they take
    duration *= pace_->next(job_.workers[i], *t, worked_[i]);
  }
  if (i < job_.workers.size()) worked_[i] += duration;
  Running& run = tasks_[task];
  run = Running{worker, clock_.now(), duration, nominal, false, ++starts_};
  // an end that is not after now, or not finite, is no event to come
  const double end = run.start + run.duration;
  if (end > clock_.now() && end < bt::kNever) ends_.push(End{end, run.serial, &run});
  return std::nullopt;
}

exec::TaskProgress NominalExecutor::progress(const std::string& task) const {
  auto it = tasks_.find(task);
  assert(it != tasks_.end());
  const Running& r = it->second;
  exec::TaskProgress p;
  // the allocator is told the nominal time; the person takes what they take
  p.expected = r.nominal;
  p.elapsed = std::min(clock_.now() - r.start, r.duration);
  if (r.halted) {
    p.state = exec::TaskState::kFailed;
    p.reason = "halted";
  } else if (clock_.now() >= r.start + r.duration) {
    p.state = exec::TaskState::kSucceeded;
    p.measured = r.duration;
  }
  return p;
}

void NominalExecutor::halt(const std::string& task) {
  auto it = tasks_.find(task);
  if (it != tasks_.end()) it->second.halted = true;
}

double NominalExecutor::nextEventTime() const {
  // the earliest end of a start still running; the clock never goes back, so what is past stays past
  while (!ends_.empty()) {
    const End& e = ends_.top();
    if (e.run->serial == e.serial && !e.run->halted && e.t > clock_.now()) return e.t;
    ends_.pop();
  }
  return bt::kNever;
}

void NominalExecutor::advanceTo(double t) { clock_.set(t); }

}  // namespace workcell::episode
