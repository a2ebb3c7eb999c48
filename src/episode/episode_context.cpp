#include "workcell/episode/episode_context.hpp"

namespace workcell::episode {

EpisodeContext::EpisodeContext(const job::Job& job, Executor& executor, const alloc::AvailabilityPolicy& policy,
                               alloc::SolverChoice solver)
    : job_(job), executor_(executor), policy_(policy), solver_(solver), board_(job) {
  for (const auto& t : job.tasks) task_index_[t.name] = &t;
}

const job::Task* EpisodeContext::findTask(const std::string& task) const {
  auto it = task_index_.find(task);
  return it == task_index_.end() ? nullptr : it->second;
}

std::optional<std::string> EpisodeContext::startTask(const std::string& task, const std::string& worker,
                                                     const std::string& node) {
  if (isBusy(worker)) return "worker '" + worker + "' is busy with '" + currentTask(worker) + "'";
  const int index = workerIndex(worker);
  if (index < 0) return "unknown worker '" + worker + "'";
  if (auto error = executor_.start(task, worker)) return error;
  board_.occupy(static_cast<std::size_t>(index), task);
  ++changes_;
  const double estimated = executor_.estimate(task, worker);
  for (const auto& b : job_.budgets) {
    auto it = b.usage.find({worker, task});
    if (it != b.usage.end()) consumed_[b.name] += it->second;
  }
  TaskRecord r;
  r.task = task;
  r.worker = worker;
  r.start = now();
  r.estimated = estimated;
  auto g = group_of_task.find(task);
  if (g != group_of_task.end()) r.group = g->second;
  record_of_task_[task] = records_.size();
  records_.push_back(r);
  auto e = events_.add(now(), "start");
  e["task"] = task;
  e["worker"] = worker;
  e["estimated"] = estimated;
  e["node"] = node;
  return std::nullopt;
}

void EpisodeContext::endTask(const std::string& task, const TaskProgress& progress) {
  auto it = record_of_task_.find(task);
  if (it == record_of_task_.end()) return;
  TaskRecord& r = records_[it->second];
  r.end = now();
  r.measured = progress.state == TaskState::kSucceeded ? progress.measured : now() - r.start;
  r.failed = progress.state != TaskState::kSucceeded;
  r.reason = progress.reason;
  board_.release(static_cast<std::size_t>(workerIndex(r.worker)));
  ++changes_;
  auto e = events_.add(now(), r.failed ? "fail" : "finish");
  e["task"] = task;
  e["worker"] = r.worker;
  e["measured"] = r.measured;
  if (r.failed) {
    e["reason"] = progress.reason;
    addFailure("task", "task '" + task + "' on '" + r.worker + "' failed: " + progress.reason, task, r.worker);
  }
}

void EpisodeContext::addFailure(std::string kind, std::string message, std::string task, std::string worker) {
  failures_.push_back({now(), std::move(kind), std::move(message), std::move(task), std::move(worker)});
}

double EpisodeContext::consumed(const std::string& budget) const {
  auto it = consumed_.find(budget);
  return it == consumed_.end() ? 0 : it->second;
}

}  // namespace workcell::episode
