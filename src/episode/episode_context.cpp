#include "workcell/episode/episode_context.hpp"

namespace workcell::episode {

EpisodeContext::EpisodeContext(const job::Job& job, Executor& executor, const alloc::AvailabilityPolicy& policy,
                               alloc::SolverChoice solver)
    : job_(job), executor_(executor), policy_(policy), solver_(solver) {
  for (std::size_t i = 0; i < job.workers.size(); ++i) {
    busy_keys_.push_back(busyKey(job.workers[i].name));
    worker_index_[job.workers[i].name] = static_cast<int>(i);
  }
  for (const auto& t : job.tasks) task_index_[t.name] = &t;
}

int EpisodeContext::workerIndex(const std::string& worker) const {
  auto it = worker_index_.find(worker);
  return it == worker_index_.end() ? -1 : it->second;
}

const job::Task* EpisodeContext::findTask(const std::string& task) const {
  auto it = task_index_.find(task);
  return it == task_index_.end() ? nullptr : it->second;
}

bool EpisodeContext::isBusy(std::size_t i) const {
  if (!root_) return !currentTask(job_.workers[i].name).empty();
  return root_->get<bool>(busy_keys_[i]).value_or(false);
}

void EpisodeContext::attach(bt::Blackboard::Ptr root) {
  root_ = std::move(root);
  for (const auto& key : busy_keys_) root_->set<bool>(key, false);
}

bool EpisodeContext::isBusy(const std::string& worker) const {
  const int i = workerIndex(worker);
  return i >= 0 && isBusy(static_cast<std::size_t>(i));
}

const std::string& EpisodeContext::currentTask(const std::string& worker) const {
  static const std::string kNone;
  auto it = current_task_.find(worker);
  return it == current_task_.end() ? kNone : it->second;
}

std::optional<std::string> EpisodeContext::startTask(const std::string& task, const std::string& worker,
                                                     const std::string& node) {
  if (isBusy(worker)) return "worker '" + worker + "' is busy with '" + currentTask(worker) + "'";
  if (auto error = executor_.start(task, worker)) return error;
  current_task_[worker] = task;
  if (root_) root_->set<bool>(busy_keys_[static_cast<std::size_t>(workerIndex(worker))], true);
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
  current_task_.erase(r.worker);
  if (root_) root_->set<bool>(busy_keys_[static_cast<std::size_t>(workerIndex(r.worker))], false);
  ++changes_;
  auto e = events_.add(now(), r.failed ? "fail" : "finish");
  e["task"] = task;
  e["worker"] = r.worker;
  e["measured"] = r.measured;
  if (r.failed) {
    e["reason"] = progress.reason;
    if (failure.empty()) failure = "task '" + task + "' on '" + r.worker + "' failed: " + progress.reason;
  }
}

double EpisodeContext::consumed(const std::string& budget) const {
  auto it = consumed_.find(budget);
  return it == consumed_.end() ? 0 : it->second;
}

}  // namespace workcell::episode
