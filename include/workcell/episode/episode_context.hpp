#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "workcell/alloc/availability_policy.hpp"
#include "workcell/alloc/solver.hpp"
#include "workcell/bt/blackboard.hpp"
#include "workcell/exec/event.hpp"
#include "workcell/exec/executor.hpp"
#include "workcell/episode/worker_board.hpp"
#include "workcell/job/job.hpp"

namespace workcell::episode {

/// How a task ended: done, failed by itself, halted by the tree, or out of time (its own limit, or the
/// episode's time limit halting it).
enum class TaskOutcome { kSucceeded, kFailed, kHalted, kTimedOut };

/// "succeeded", "failed", "halted" or "timed_out".
std::string_view toString(TaskOutcome outcome);

/// One task as it was executed.
struct TaskRecord {
  std::string task;
  std::string worker;
  std::string group;
  double start = 0;
  double end = 0;
  double estimated = 0;
  double measured = 0;
  bool failed = false;  ///< whatever the outcome, true unless it succeeded
  TaskOutcome outcome = TaskOutcome::kSucceeded;
  std::string reason;
};

/// Something that went wrong in an episode, in the order it happened. kind is one of: task (a task
/// failed), start (a task could not start), allocation (no feasible assignment), tree (the tree raised
/// an error), stall (nothing can progress), time_limit, executor (the executor's own fault, such as a
/// physics instability).
/// What failed: a task ("task"), a task's start ("start"), an allocation ("allocation"), the tree
/// ("tree"), the episode stalled ("stall") or ran out of time ("time_limit"), or the executor itself
/// ("executor"); the names are how summary.json and the sweep files write them.
enum class FailureKind { kTask, kStart, kAllocation, kTree, kStall, kTimeLimit, kExecutor };
std::string_view toString(FailureKind kind);
/// The kind of this name; nullopt for any other.
std::optional<FailureKind> failureKindNamed(std::string_view name);

struct Failure {
  double t = 0;
  FailureKind kind = FailureKind::kTree;
  std::string message;  // a sentence
  std::string task;
  std::string worker;
};

/// One RoleAllocator's span.
struct GroupRecord {
  std::string name;
  double start = 0;
  double end = -1;
};

/// What the workcell nodes of one episode share: the job, the executor, the allocation settings, the
/// event log, each worker's availability (one blackboard entry per worker) and the records.
class EpisodeContext {
 public:
  EpisodeContext(const job::Job& job, exec::Executor& executor, const alloc::AvailabilityPolicy& policy,
                 alloc::SolverChoice solver);

  const job::Job& job() const { return job_; }
  exec::Executor& executor() { return executor_; }
  const alloc::AvailabilityPolicy& policy() const { return policy_; }
  alloc::SolverChoice solver() const { return solver_; }
  exec::EventLog& events() { return events_; }
  const exec::EventLog& events() const { return events_; }
  double now() const { return executor_.clock().now(); }

  /// Who is busy with what; it shows each worker's state as the root blackboard entry busy_<worker>.
  WorkerBoard& board() { return board_; }
  const WorkerBoard& board() const { return board_; }
  bool isBusy(const std::string& worker) const { return board_.isBusy(worker); }
  /// The busy flag of worker i (job order).
  bool isBusy(std::size_t i) const { return board_.isBusy(i); }
  /// The index of a worker in job order, or -1.
  int workerIndex(const std::string& worker) const { return board_.indexOf(worker); }
  /// The task of that name, or nullptr (constant time).
  const job::Task* findTask(const std::string& task) const;
  /// The index of a task in job order, or -1 (constant time).
  int taskIndex(const std::string& task) const;
  /// The job's c_ij of task t (job order) for each worker i (job order), NaN where it lists none.
  const double* costRow(std::size_t t) const { return cost_table_.data() + t * job_.workers.size(); }
  /// For each worker, the time a scheduling policy plans task t with where it is not c_ij (the job's
  /// T_ij), NaN where it is c_ij: where they are equal, where the worker has no cost, or where the cost is
  /// the executor's estimate.
  const double* planningDurationRow(std::size_t t) const {
    return planning_table_.data() + t * job_.workers.size();
  }
  /// What task t takes of budget b (job order) on each worker, 0 where the budget lists nothing.
  const double* usageRow(std::size_t b, std::size_t t) const {
    return usage_table_[b].data() + t * job_.workers.size();
  }
  /// Whether worker i's c_ij is the executor's estimate, not the job's (costs: estimate, a robot).
  bool costIsEstimate(std::size_t i) const { return estimated_[i] != 0; }
  /// Starts a task through the executor and marks the worker busy; an error message when it cannot.
  std::optional<std::string> startTask(const std::string& task, const std::string& worker, const std::string& node);
  /// Records the end of a task and frees its worker.
  void endTask(const std::string& task, const exec::TaskProgress& progress);
  /// The task a busy worker is doing ("" when free).
  const std::string& currentTask(const std::string& worker) const { return board_.currentTask(worker); }

  /// Counts starts and ends, so the episode loop knows a tick changed something.
  std::uint64_t changes() const { return changes_; }
  /// Budget already spent by started tasks, by budget name.
  double consumed(const std::string& budget) const;

  std::vector<TaskRecord>& records() { return records_; }
  const std::vector<TaskRecord>& records() const { return records_; }
  std::vector<GroupRecord>& groups() { return groups_; }
  const std::vector<GroupRecord>& groups() const { return groups_; }

  /// Allocation statistics: MILPs solved and their total wall time (reporting only, never in the log).
  int solves = 0;
  double solve_time_ms = 0;
  /// Records a failure at the current time.
  void addFailure(FailureKind kind, std::string message, std::string task = {}, std::string worker = {});
  /// Every failure so far, in order.
  const std::vector<Failure>& failures() const { return failures_; }
  /// The first failure's sentence ("" when none).
  std::string firstFailure() const { return failures_.empty() ? std::string() : failures_.front().message; }
  /// The group each task belongs to (the RoleAllocator that runs it).
  std::map<std::string, std::string> group_of_task;

 private:
  TaskOutcome outcomeOf(const exec::TaskProgress& progress) const;
  const job::Job& job_;
  exec::Executor& executor_;
  const alloc::AvailabilityPolicy& policy_;
  alloc::SolverChoice solver_;
  exec::EventLog events_;
  WorkerBoard board_;
  std::unordered_map<std::string, std::size_t> task_index_;
  // the job's per-pair maps read once into task-major tables, so that an allocation indexes
  // instead of looking names up
  std::vector<double> cost_table_;
  std::vector<double> planning_table_;
  std::vector<std::vector<double>> usage_table_;
  std::vector<char> estimated_;
  std::vector<Failure> failures_;
  std::unordered_map<std::string, std::size_t> record_of_task_;
  std::map<std::string, double> consumed_;
  std::vector<TaskRecord> records_;
  std::vector<GroupRecord> groups_;
  std::uint64_t changes_ = 0;
};

}  // namespace workcell::episode
