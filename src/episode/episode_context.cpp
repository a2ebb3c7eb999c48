#include "workcell/episode/episode_context.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "worker_rows.hpp"

namespace workcell::episode {

EpisodeContext::EpisodeContext(const job::Job& job, exec::Executor& executor, const alloc::AvailabilityPolicy& policy,
                               alloc::SolverChoice solver)
    : job_(job), executor_(executor), policy_(policy), solver_(solver), board_(job) {
  const std::size_t n = job.workers.size();
  constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  for (const auto& w : job.workers) {
    estimated_.push_back(job.costs == job::CostSource::kEstimate && w.kind == job::WorkerKind::kRobot ? 1 : 0);
  }
  const detail::WorkerRows rows(job.workers);
  cost_table_.assign(job.tasks.size() * n, kNone);
  planning_table_.assign(job.tasks.size() * n, kNone);
  std::vector<double> duration(n);
  for (std::size_t t = 0; t < job.tasks.size(); ++t) {
    task_index_[job.tasks[t].name] = t;
    double* cost = &cost_table_[t * n];
    double* planning = &planning_table_[t * n];
    rows.fill(job.tasks[t].cost, cost);
    std::fill(duration.begin(), duration.end(), kNone);
    rows.fill(job.tasks[t].duration, duration.data());
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isnan(cost[i]) && estimated_[i] == 0 && duration[i] != cost[i]) planning[i] = duration[i];
    }
  }
  for (const auto& b : job.budgets) {
    std::vector<double>& usage = usage_table_.emplace_back(job.tasks.size() * n, 0.0);
    for (const auto& [pair, amount] : b.usage) {
      const int i = workerIndex(pair.first), t = taskIndex(pair.second);
      if (i >= 0 && t >= 0) usage[static_cast<std::size_t>(t) * n + static_cast<std::size_t>(i)] = amount;
    }
  }
}

const job::Task* EpisodeContext::findTask(const std::string& task) const {
  auto it = task_index_.find(task);
  return it == task_index_.end() ? nullptr : &job_.tasks[it->second];
}

int EpisodeContext::taskIndex(const std::string& task) const {
  auto it = task_index_.find(task);
  return it == task_index_.end() ? -1 : static_cast<int>(it->second);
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
  if (const int t = taskIndex(task); t >= 0) {
    for (std::size_t b = 0; b < job_.budgets.size(); ++b) {
      const double amount = usageRow(b, static_cast<std::size_t>(t))[index];
      if (amount != 0) consumed_[job_.budgets[b].name] += amount;
    }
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
  events_.add(now(), exec::TaskStarted{task, worker, estimated, node});
  return std::nullopt;
}

namespace {
constexpr std::pair<FailureKind, std::string_view> kFailureNames[] = {
    {FailureKind::kTask, "task"},   {FailureKind::kStart, "start"},          {FailureKind::kAllocation, "allocation"},
    {FailureKind::kTree, "tree"},   {FailureKind::kStall, "stall"},          {FailureKind::kTimeLimit, "time_limit"},
    {FailureKind::kExecutor, "executor"}};
}  // namespace

std::string_view toString(FailureKind kind) {
  for (const auto& [k, name] : kFailureNames) {
    if (k == kind) return name;
  }
  return "tree";
}

std::optional<FailureKind> failureKindNamed(std::string_view name) {
  for (const auto& [k, text] : kFailureNames) {
    if (text == name) return k;
  }
  return std::nullopt;
}

std::string_view toString(TaskOutcome outcome) {
  switch (outcome) {
    case TaskOutcome::kSucceeded: return "succeeded";
    case TaskOutcome::kFailed: return "failed";
    case TaskOutcome::kHalted: return "halted";
    case TaskOutcome::kTimedOut: return "timed_out";
  }
  return "failed";
}

TaskOutcome EpisodeContext::outcomeOf(const exec::TaskProgress& progress) const {
  if (progress.state == exec::TaskState::kSucceeded) return TaskOutcome::kSucceeded;
  if (progress.timed_out) return TaskOutcome::kTimedOut;
  if (progress.reason != "halted") return TaskOutcome::kFailed;
  // the episode records its time limit before it halts the tree, so a halt after it is the limit's doing
  for (const auto& f : failures_) {
    if (f.kind == FailureKind::kTimeLimit) return TaskOutcome::kTimedOut;
  }
  return TaskOutcome::kHalted;
}

void EpisodeContext::endTask(const std::string& task, const exec::TaskProgress& progress) {
  auto it = record_of_task_.find(task);
  if (it == record_of_task_.end()) return;
  TaskRecord& r = records_[it->second];
  r.end = now();
  r.measured = progress.state == exec::TaskState::kSucceeded ? progress.measured : now() - r.start;
  r.failed = progress.state != exec::TaskState::kSucceeded;
  r.outcome = outcomeOf(progress);
  r.reason = progress.reason;
  board_.release(static_cast<std::size_t>(workerIndex(r.worker)));
  ++changes_;
  if (!r.failed) {
    events_.add(now(), exec::TaskFinished{task, r.worker, r.measured});
  } else {
    events_.add(now(), exec::TaskFailed{task, r.worker, r.measured, progress.reason});
    addFailure(FailureKind::kTask, "task '" + task + "' on '" + r.worker + "' failed: " + progress.reason, task, r.worker);
  }
}

void EpisodeContext::addFailure(FailureKind kind, std::string message, std::string task, std::string worker) {
  failures_.push_back({now(), kind, std::move(message), std::move(task), std::move(worker)});
}

double EpisodeContext::consumed(const std::string& budget) const {
  auto it = consumed_.find(budget);
  return it == consumed_.end() ? 0 : it->second;
}

}  // namespace workcell::episode
