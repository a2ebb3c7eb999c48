#include "workcell/exec/person_in_the_loop.hpp"

#include <algorithm>

namespace workcell::exec {

PersonInTheLoop::PersonInTheLoop(const job::Job& job, std::unique_ptr<Executor> inner)
    : job_(job), inner_(std::move(inner)) {}

double PersonInTheLoop::estimate(const std::string& task, const std::string& worker) const {
  return inner_->estimate(task, worker);
}

std::string PersonInTheLoop::cannotDo(const std::string& task, const std::string& worker) const {
  return inner_->cannotDo(task, worker);
}

std::optional<std::string> PersonInTheLoop::start(const std::string& task, const std::string& worker) {
  if (!playedByPerson(worker)) {
    auto refused = inner_->start(task, worker);
    if (!refused) innerStarted(task, worker);
    return refused;
  }
  const job::Task* t = job_.findTask(task);
  if (t == nullptr || !t->capable(worker)) return "worker '" + worker + "' cannot do task '" + task + "'";
  PersonTask p;
  p.worker = worker;
  p.start = clock_.now();
  p.nominal = t->duration.at(worker);
  people_tasks_[task] = p;
  if (auto refused = tell(task, p, *t)) {
    people_tasks_.erase(task);
    return refused;
  }
  return std::nullopt;
}

TaskProgress PersonInTheLoop::progress(const std::string& task) const {
  auto it = people_tasks_.find(task);
  if (it == people_tasks_.end()) return inner_->progress(task);
  const PersonTask& p = it->second;
  TaskProgress out;
  out.expected = p.nominal;
  const bool ended = p.end && clock_.now() >= *p.end;
  out.elapsed = (ended ? *p.end : clock_.now()) - p.start;
  if (ended) {
    out.state = p.failed ? TaskState::kFailed : TaskState::kSucceeded;
    out.measured = *p.end - p.start;
    out.reason = p.reason;
  }
  return out;
}

void PersonInTheLoop::halt(const std::string& task) {
  auto it = people_tasks_.find(task);
  if (it == people_tasks_.end()) {
    inner_->halt(task);
    return;
  }
  PersonTask& p = it->second;
  if (p.end && *p.end <= clock_.now()) return;
  p.end = clock_.now();
  p.failed = true;
  p.reason = "halted";
  halted(task);
}

bool PersonInTheLoop::announceEnd() const {
  for (auto& [task, p] : people_tasks_) {
    if (!p.end || p.announced || *p.end > clock_.now() + 1e-12) continue;
    p.announced = true;
    return true;
  }
  return false;
}

bool PersonInTheLoop::personBusy() const {
  return std::any_of(people_tasks_.begin(), people_tasks_.end(), [](const auto& kv) { return !kv.second.end; });
}

}  // namespace workcell::exec
