#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>
#include <memory>
#include <sstream>

#include "workcell/episode/episode.hpp"
#include "../support/parsed_events.hpp"
#include "workcell/report/event_json.hpp"
#include "workcell/episode/nodes.hpp"
#include "workcell/episode/run.hpp"

namespace workcell::episode {
namespace {

using ::testing::HasSubstr;

RunResult runJob(const job::Job& job, const std::string& policy,
                 alloc::SolverChoice solver = alloc::SolverChoice::kAuto) {
  RunSpec spec;
  spec.job = &job;
  spec.tree = standardTree(job);
  spec.executor = "nominal";
  spec.policy = policy;
  spec.solver = solver;
  return run(spec);
}

const TaskRecord& taskOf(const RunResult& r, const std::string& task) {
  for (const auto& t : r.tasks) {
    if (t.task == task) return t;
  }
  static const TaskRecord kNone;
  ADD_FAILURE() << "no task " << task;
  return kNone;
}

std::string eventsText(const RunResult& r) {
  std::ostringstream out;
  report::writeEventsJsonl(r.events, out);
  return out.str();
}

class PaperJobTest : public ::testing::Test {
 protected:
  job::Job job_ = job::loadJob(WORKCELL_JOBS_DIR "/paper-table2");
};

// Tests that the reference job's third group places a12, the task that cannot start at once, as each
// policy's definition implies (docs/method.md section 5): none waits for the cheapest worker (w3, busy until
// 73 s), binary takes the first free worker (w2 at 61 s), remaining waits for w1, nearly done at 61 s.
TEST_F(PaperJobTest, PoliciesPlaceTheWaitingTaskDifferently) {
  const auto none = runJob(job_, "none");
  const auto binary = runJob(job_, "binary");
  const auto remaining = runJob(job_, "remaining");
  for (const auto* r : {&none, &binary, &remaining}) ASSERT_TRUE(r->success) << r->failure();
  EXPECT_EQ(taskOf(none, "a12").worker, "w3");
  EXPECT_DOUBLE_EQ(taskOf(none, "a12").start, 73);
  EXPECT_EQ(taskOf(binary, "a12").worker, "w2");
  EXPECT_DOUBLE_EQ(taskOf(binary, "a12").start, 61);
  EXPECT_EQ(taskOf(remaining, "a12").worker, "w1");
  EXPECT_DOUBLE_EQ(taskOf(remaining, "a12").start, 64);
  EXPECT_DOUBLE_EQ(none.makespan, 125);
  EXPECT_DOUBLE_EQ(binary.makespan, 122);
  EXPECT_DOUBLE_EQ(remaining.makespan, 119);
}

// Tests that a group starts only once the group before it has completed.
TEST_F(PaperJobTest, GroupsRunInSequence) {
  const auto r = runJob(job_, "remaining");
  const auto& groups = r.groups;
  ASSERT_EQ(groups.size(), 4u);
  for (std::size_t g = 1; g < groups.size(); ++g) EXPECT_DOUBLE_EQ(groups[g].start, groups[g - 1].end);
  for (const auto& t : r.tasks) EXPECT_DOUBLE_EQ(t.measured, t.estimated);
}

// Tests that under "remaining" a12 is allocated to the busy w1 at 61 s (so it waits), with the availability
// term a (T - t) / T = 54 * 3 / 30 in the event, and starts only when w1 is free.
TEST_F(PaperJobTest, RemainingWaitsForANearlyDoneWorker) {
  const auto r = runJob(job_, "remaining");
  bool saw_wait = false;
  for (const auto& e : test::parsedEvents(r.events)) {
    if (e["type"] != "allocate" || e["t"].get<double>() != 61.0) continue;
    ASSERT_EQ(e["pairs"].size(), 1u);
    EXPECT_EQ(e["pairs"][0]["task"], "a12");
    EXPECT_EQ(e["pairs"][0]["worker"], "w1");
    EXPECT_TRUE(e["pairs"][0]["busy"].get<bool>());
    EXPECT_NEAR(e["availability"]["w1"].get<double>(), 54.0 * 3 / 30, 1e-9);
    EXPECT_EQ(e["waiting"][0], "a12");
    saw_wait = true;
  }
  EXPECT_TRUE(saw_wait);
}

// Tests that the same job and seed give the same event log byte for byte, and that both solvers give the
// same allocations.
TEST_F(PaperJobTest, DeterministicAndSolverIndependent) {
  const std::string a = eventsText(runJob(job_, "remaining", alloc::SolverChoice::kLsap));
  const std::string b = eventsText(runJob(job_, "remaining", alloc::SolverChoice::kLsap));
  EXPECT_EQ(a, b);
  std::string g = eventsText(runJob(job_, "remaining", alloc::SolverChoice::kGlpk));
  const auto pos = g.find("\"solver\":\"glpk\"");
  ASSERT_NE(pos, std::string::npos);
  g.replace(pos, 15, "\"solver\":\"lsap\"");
  EXPECT_EQ(a, g);
}

// Tests that a task allocated to a busy worker does not start: with one worker, the second task of a group
// starts when the first ends, and each start is preceded by an allocation of it to that worker.
TEST(EpisodeTest, TaskWaitsForBusyWorker) {
  const job::Job job = job::parseJob(R"(job: one
workers: [{name: r, kind: robot}]
tasks:
  - {name: x, duration: {r: 4}}
  - {name: y, duration: {r: 6}}
groups: [[x, y]]
)", "one.yaml");
  const auto r = runJob(job, "binary");
  ASSERT_TRUE(r.success) << r.failure();
  EXPECT_DOUBLE_EQ(taskOf(r, "x").start, 0);
  EXPECT_DOUBLE_EQ(taskOf(r, "y").start, 4);
  EXPECT_DOUBLE_EQ(r.makespan, 10);
  ASSERT_EQ(r.workers.size(), 1u);
  EXPECT_DOUBLE_EQ(r.workers[0].busy, 10);
  EXPECT_DOUBLE_EQ(r.workers[0].idle, 0);
}

// Tests that a human worker is reached through HumanCommunication (a message event) and a robot through
// RobotTask.
TEST(EpisodeTest, HumanAndRobotBranches) {
  const job::Job job = job::parseJob(R"(job: mixed
workers: [{name: r, kind: robot}, {name: h, kind: human}]
tasks:
  - {name: weld, duration: {r: 5}}
  - {name: inspect, description: check the seam, duration: {h: 3}}
groups: [[weld, inspect]]
)", "mixed.yaml");
  const auto r = runJob(job, "remaining");
  ASSERT_TRUE(r.success) << r.failure();
  int messages = 0;
  for (const auto& e : test::parsedEvents(r.events)) {
    if (e["type"] == "message") {
      ++messages;
      EXPECT_EQ(e["worker"], "h");
      EXPECT_EQ(e["text"], "check the seam");
    }
    if (e["type"] == "start") {
      EXPECT_EQ(e["node"], e["worker"] == "h" ? "tell_human" : "robot_task");
    }
  }
  EXPECT_EQ(messages, 1);
}

// Tests that a budget no allocation can meet ends the episode with a failure naming it, not a crash.
TEST(EpisodeTest, InfeasibleBudgetIsAReportedFailure) {
  const job::Job job = job::parseJob(R"(job: tight
workers: [{name: r, kind: robot}]
tasks:
  - {name: x, duration: {r: 4}}
groups: [[x]]
budgets:
  - {name: energy, limit: 1, usage: {r: {x: 5}}}
)", "tight.yaml");
  const auto r = runJob(job, "none");
  EXPECT_FALSE(r.success);
  EXPECT_THAT(r.failure(), HasSubstr("infeasible"));
  ASSERT_FALSE(r.failures.empty());
  EXPECT_EQ(r.failures.front().kind, FailureKind::kAllocation);
  EXPECT_EQ(test::parsedEvents(r.events).back()["type"], "episode_end");
}

// an executor that finds no way for robot "arm" to do any task, and says why
class NoPlanExecutor final : public exec::Executor {
 public:
  explicit NoPlanExecutor(std::unique_ptr<exec::Executor> inner) : inner_(std::move(inner)) {}
  std::string_view name() const override { return inner_->name(); }
  const bt::Clock& clock() const override { return inner_->clock(); }
  double estimate(const std::string& task, const std::string& worker) const override {
    return worker == "arm" ? std::numeric_limits<double>::quiet_NaN() : inner_->estimate(task, worker);
  }
  std::string cannotDo(const std::string& task, const std::string& worker) const override {
    return worker == "arm" ? "pick: out of reach by 0.12 m" : inner_->cannotDo(task, worker);
  }
  std::optional<std::string> start(const std::string& task, const std::string& worker) override {
    return inner_->start(task, worker);
  }
  exec::TaskProgress progress(const std::string& task) const override { return inner_->progress(task); }
  void halt(const std::string& task) override { inner_->halt(task); }
  double nextEventTime() const override { return inner_->nextEventTime(); }
  void advanceTo(double t) override { inner_->advanceTo(t); }

 private:
  std::unique_ptr<exec::Executor> inner_;
};

// Tests that an infeasible allocation names, per worker, why it cannot do the task: the executor's
// reason for a robot without an estimate, and "not capable" for the others.
TEST(EpisodeTest, InfeasibleAllocationSaysWhyPerWorker) {
  const job::Job job = job::parseJob(R"(job: far
costs: estimate
workers: [{name: arm, kind: robot}, {name: ana, kind: human}]
tasks:
  - {name: x, duration: {arm: 4}}
groups: [[x]]
)", "far.yaml");
  RunSpec spec;
  spec.job = &job;
  spec.tree = standardTree(job);
  spec.executor = "nominal";
  spec.policy = "none";
  spec.wrap = [](std::unique_ptr<exec::Executor> inner) { return std::make_unique<NoPlanExecutor>(std::move(inner)); };
  const RunResult r = run(spec);
  EXPECT_FALSE(r.success);
  EXPECT_THAT(r.failure(), HasSubstr("no worker present in the workcell can do task 'x' ('x': arm: pick: out of reach "
                                     "by 0.12 m, ana: not capable)"));
}

// Tests that budgets steer the allocation: the cheap worker would exceed the budget, so the other is used.
TEST(EpisodeTest, BudgetSteersAllocation) {
  const job::Job job = job::parseJob(R"(job: steer
workers: [{name: fast, kind: robot}, {name: slow, kind: robot}]
tasks:
  - {name: x, duration: {fast: 2, slow: 9}}
groups: [[x]]
budgets:
  - {name: energy, limit: 3, usage: {fast: {x: 5}, slow: {x: 1}}}
)", "steer.yaml");
  const auto r = runJob(job, "none");
  ASSERT_TRUE(r.success) << r.failure();
  EXPECT_EQ(taskOf(r, "x").worker, "slow");
  EXPECT_EQ(r.solver, "auto");
}

// Tests that a hand-written tree naming a task the job lacks is rejected at its line.
TEST(EpisodeTest, TreeWithUnknownTaskIsRejected) {
  const job::Job job = job::parseJob(R"(job: one
workers: [{name: r, kind: robot}]
tasks: [{name: x, duration: {r: 4}}]
groups: [[x]]
)", "one.yaml");
  const std::string tree = R"(<root BTCPP_format="4"><BehaviorTree ID="Job">
<RoleAllocator tasks="x;ghost">
<SubTree ID="PAH" task="x"/><SubTree ID="PAH" task="ghost"/></RoleAllocator></BehaviorTree></root>)";
  try {
    checkJobTree(job, bt::parseTreeText(tree, "tree.xml"));
    FAIL();
  } catch (const bt::ParseError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_THAT(e.message(), HasSubstr("unknown task 'ghost'"));
  }
}

const job::Job& twoTaskJob() {
  static const job::Job job = job::parseJob(R"(job: two
workers: [{name: r, kind: robot}]
tasks:
  - {name: x, duration: {r: 4}}
  - {name: y, duration: {r: 2}}
groups: [[x, y]]
)", "two.yaml");
  return job;
}

// the message of the ParseError checkTreeCoversJob raises for a tree
std::string coverage(const std::string& tree) {
  try {
    checkTreeCoversJob(twoTaskJob(), bt::parseTreeText(tree, "tree.xml"));
  } catch (const bt::ParseError& e) {
    return e.what();
  }
  return "(accepted)";
}

// Tests that a tree must run every task of the job exactly once, under RoleAllocators whose tasks match
// their children, or the load fails at the tree's line.
TEST(EpisodeTest, TreeMustCoverTheJob) {
  EXPECT_EQ(coverage(R"(<root BTCPP_format="4"><BehaviorTree ID="Job">
<RoleAllocator tasks="x;y"><SubTree ID="PAH" task="x"/><SubTree ID="PAH" task="y"/></RoleAllocator>
</BehaviorTree></root>)"),
            "(accepted)");
  EXPECT_THAT(coverage(R"(<root BTCPP_format="4"><BehaviorTree ID="Job">
<RoleAllocator tasks="x"><SubTree ID="PAH" task="x"/></RoleAllocator></BehaviorTree></root>)"),
              HasSubstr("tree.xml:1: the tree never runs task 'y'"));
  EXPECT_THAT(coverage(R"(<root BTCPP_format="4"><BehaviorTree ID="Job"><Sequence>
<RoleAllocator tasks="x;y"><SubTree ID="PAH" task="x"/><SubTree ID="PAH" task="y"/></RoleAllocator>
<RoleAllocator><SubTree ID="PAH" task="y"/></RoleAllocator></Sequence></BehaviorTree></root>)"),
              HasSubstr("tree.xml:3: task 'y' runs twice"));
  EXPECT_THAT(coverage(R"(<root BTCPP_format="4"><BehaviorTree ID="Job">
<RoleAllocator tasks="x;y"><SubTree ID="PAH" task="x"/></RoleAllocator></BehaviorTree></root>)"),
              HasSubstr("tree.xml:2: RoleAllocator lists 2 tasks in its tasks port for 1 children"));
}

// Tests that the standard tree built in memory runs the job and cites job.yaml's lines.
TEST(EpisodeTest, StandardTreeCitesTheJobFile) {
  const bt::TreeDocument doc = standardTree(twoTaskJob());
  ASSERT_EQ(doc.trees.size(), 1u);
  const auto& ra = doc.trees[0].root.children.at(0);
  EXPECT_EQ(ra.id, "RoleAllocator");
  EXPECT_EQ(ra.file, "two.yaml");
  EXPECT_EQ(ra.children.at(1).line, 5);  // task y is written on line 5
  EXPECT_NO_THROW(checkTreeCoversJob(twoTaskJob(), doc));
}

// Tests that an episode that would run forever ends at its time limit as a reported failure.
TEST(EpisodeTest, TimeLimitEndsTheEpisode) {
  RunSpec spec;
  spec.job = &twoTaskJob();
  spec.executor = "nominal";
  spec.time_limit = 5;
  const RunResult r = run(spec);
  EXPECT_FALSE(r.success);
  ASSERT_FALSE(r.failures.empty());
  EXPECT_EQ(r.failures.front().kind, FailureKind::kTimeLimit);
  EXPECT_THAT(r.failure(), HasSubstr("time limit of 5.0 s"));
  EXPECT_DOUBLE_EQ(r.makespan, 5);
}

// Tests that tasks the time limit halts are recorded as timed out, still failed.
TEST(TaskOutcomeTest, TimeLimitHaltIsTimedOut) {
  const job::Job job = job::loadJob(WORKCELL_JOBS_DIR "/paper-table2");
  RunSpec spec;
  spec.job = &job;
  spec.executor = "nominal";
  spec.time_limit = 12;
  const RunResult r = run(spec);
  ASSERT_FALSE(r.success);
  int timed_out = 0;
  for (const auto& t : r.tasks) {
    if (t.end < 12) {
      EXPECT_EQ(t.outcome, TaskOutcome::kSucceeded) << t.task;
      EXPECT_FALSE(t.failed);
    } else {
      EXPECT_EQ(t.outcome, TaskOutcome::kTimedOut) << t.task;
      EXPECT_TRUE(t.failed);
      EXPECT_EQ(t.reason, "halted");
      ++timed_out;
    }
  }
  EXPECT_GT(timed_out, 0);
  EXPECT_EQ(toString(TaskOutcome::kTimedOut), "timed_out");
}

// Tests that a task the tree halts (here a Timeout decorator over its group) is recorded as halted.
TEST(TaskOutcomeTest, TreeHaltIsHalted) {
  const job::Job job = job::parseJob(R"(job: one
workers: [{name: r, kind: robot}]
tasks: [{name: x, duration: {r: 4}}]
groups: [[x]]
)", "one.yaml");
  const std::string tree = R"(<root BTCPP_format="4" main_tree_to_execute="Job">
<BehaviorTree ID="Job"><Timeout msec="2000"><RoleAllocator name="g" tasks="x">
<Sequence><AgentHandler task="x"/><RobotTask task="x"/></Sequence>
</RoleAllocator></Timeout></BehaviorTree></root>)";
  RunSpec spec;
  spec.job = &job;
  spec.executor = "nominal";
  spec.tree = bt::parseTreeText(tree, "tree.xml");
  const RunResult r = run(spec);
  EXPECT_FALSE(r.success);
  ASSERT_EQ(r.tasks.size(), 1U);
  EXPECT_TRUE(r.tasks[0].failed);
  EXPECT_EQ(r.tasks[0].outcome, TaskOutcome::kHalted);
  EXPECT_DOUBLE_EQ(r.tasks[0].end, 2);
}

// Tests that a raised cancel flag stops the episode with Interrupted before it ends.
TEST(EpisodeTest, CancelStopsTheEpisode) {
  std::atomic<bool> cancel{true};
  RunSpec spec;
  spec.job = &twoTaskJob();
  spec.executor = "nominal";
  spec.cancel = &cancel;
  EXPECT_THROW((void)run(spec), Interrupted);
}

// Tests that an unknown executor or policy is an error before anything runs, naming what is available.
TEST(EpisodeTest, UnknownExecutorOrPolicyIsRejected) {
  RunSpec spec;
  spec.job = &twoTaskJob();
  spec.executor = "quantum";
  try {
    (void)run(spec);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("'quantum' is not available in this build; expected one of: nominal"));
  }
  // an unknown policy is refused where the spec is made, with the names there are
  try {
    spec.policy = "often";
    FAIL() << "an unknown policy was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("--policy: unknown availability policy 'often'"));
  }
}

// Tests that the worker board alone keeps busy state and mirrors it into busy_<worker>.
TEST(EpisodeTest, WorkerBoardMirrorsBusyState) {
  const job::Job& job = twoTaskJob();
  WorkerBoard board(job);
  auto bb = bt::Blackboard::create();
  board.attach(bb);
  EXPECT_EQ(bb->get<bool>("busy_r").value_or(true), false);
  board.occupy(0, "x");
  EXPECT_TRUE(board.isBusy("r"));
  EXPECT_EQ(board.currentTask("r"), "x");
  EXPECT_EQ(bb->get<bool>("busy_r").value_or(false), true);
  board.release(0);
  EXPECT_FALSE(board.isBusy(0));
  EXPECT_EQ(bb->get<bool>("busy_r").value_or(true), false);
}

}  // namespace
}  // namespace workcell::episode
