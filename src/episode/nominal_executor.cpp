#include "workcell/episode/nominal_executor.hpp"

#include <cassert>

namespace workcell::episode {

NominalExecutor::NominalExecutor(const job::Job& job) : job_(job) {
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
  if (it != tasks_.end() && !it->second.halted) return "task '" + task + "' was already started";
  tasks_[task] = Running{worker, clock_.now(), t->duration.at(worker), false};
  return std::nullopt;
}

TaskProgress NominalExecutor::progress(const std::string& task) const {
  auto it = tasks_.find(task);
  assert(it != tasks_.end());
  const Running& r = it->second;
  TaskProgress p;
  p.expected = r.duration;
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
