#include "workcell/episode/nominal_executor.hpp"

#include <cassert>
#include <cmath>

namespace workcell::episode {

double humanPace(const job::Worker& worker, const job::Task& task, std::mt19937_64& rng, double worked_seconds,
                 int repetition) {
  double pace = 1;
  const double spread = task.spread.value_or(worker.spread);
  if (spread > 0) pace *= std::exp(std::normal_distribution<double>(0.0, spread)(rng));
  pace *= 1 + worker.fatigue * worked_seconds / 3600;
  if (worker.learning > 0) pace *= std::pow(static_cast<double>(repetition), -worker.learning);
  return pace;
}

NominalExecutor::NominalExecutor(const job::Job& job, std::uint64_t seed) : NominalExecutor(job, nullptr) {
  own_rng_.seed(seed);
  rng_ = &own_rng_;
}

NominalExecutor::NominalExecutor(const job::Job& job, std::mt19937_64* rng) : job_(job), rng_(rng) {
  for (const auto& t : job.tasks) task_index_[t.name] = &t;
}

double NominalExecutor::estimate(const std::string& task, const std::string& worker) const {
  auto found = task_index_.find(task);
  const job::Task* t = found == task_index_.end() ? nullptr : found->second;
  if (t == nullptr) return 0;
  auto it = t->duration.find(worker);
  return it == t->duration.end() ? 0 : it->second;
}

std::optional<std::string> NominalExecutor::start(const std::string& task, const std::string& worker) {
  auto found = task_index_.find(task);
  const job::Task* t = found == task_index_.end() ? nullptr : found->second;
  if (t == nullptr) return "unknown task '" + task + "'";
  if (!t->capable(worker)) return "worker '" + worker + "' cannot do task '" + task + "'";
  auto it = tasks_.find(task);
  // a task may run again once it has ended (a Repeat over its group, say), never twice at once
  if (it != tasks_.end() && !it->second.halted && clock_.now() < it->second.start + it->second.duration) {
    return "task '" + task + "' is already running";
  }
  double duration = t->duration.at(worker);
  const job::Worker* w = job_.findWorker(worker);
  if (w != nullptr && w->kind == job::WorkerKind::kHuman && rng_ != nullptr) {
    // a person takes what they take
    duration *= humanPace(*w, *t, *rng_, worked_[worker], ++repetitions_[{worker, task}]);
  }
  worked_[worker] += duration;
  tasks_[task] = Running{worker, clock_.now(), duration, false};
  return std::nullopt;
}

TaskProgress NominalExecutor::progress(const std::string& task) const {
  auto it = tasks_.find(task);
  assert(it != tasks_.end());
  const Running& r = it->second;
  TaskProgress p;
  // the allocator is told the nominal time; the person takes what they take
  p.expected = estimate(task, r.worker);
  p.elapsed = std::min(clock_.now() - r.start, r.duration);
  if (r.halted) {
    p.state = TaskState::kFailed;
    p.reason = "halted";
  } else if (clock_.now() >= r.start + r.duration) {
    p.state = TaskState::kSucceeded;
    p.measured = r.duration;
  }
  return p;
}

void NominalExecutor::halt(const std::string& task) {
  auto it = tasks_.find(task);
  if (it != tasks_.end()) it->second.halted = true;
}

double NominalExecutor::nextEventTime() const {
  double next = bt::kNever;
  for (const auto& [name, r] : tasks_) {
    const double end = r.start + r.duration;
    if (!r.halted && end > clock_.now() && end < next) next = end;
  }
  return next;
}

void NominalExecutor::advanceTo(double t) { clock_.set(t); }

}  // namespace workcell::episode
