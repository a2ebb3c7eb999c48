// The per-worker bookkeeping that keeps a tick's work to what changed: the board's busy list, the
// episode's per-pair tables, the executor's queue of ends, and the problem a RoleAllocator keeps between
// solves of the same tasks.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "workcell/alloc/availability_policy.hpp"
#include "../support/parsed_events.hpp"
#include "workcell/episode/episode_context.hpp"
#include "workcell/episode/nominal_executor.hpp"
#include "workcell/episode/run.hpp"
#include "workcell/episode/worker_board.hpp"

namespace workcell::episode {
namespace {

const job::Job& threeWorkerJob() {
  static const job::Job job = job::parseJob(R"(job: three
workers: [{name: r1, kind: robot}, {name: r2, kind: robot}, {name: h, kind: human}]
tasks:
  - {name: x, duration: {r1: 10, h: 12}, cost: {r1: 10, h: 30}}
  - {name: y, duration: {r2: 20}}
groups: [[x, y]]
budgets:
  - {name: strain, limit: 5, usage: {h: {x: 2}}}
)", "three.yaml");
  return job;
}

// Tests that the board lists exactly the busy workers through any order of occupy and release.
TEST(BookkeepingTest, BoardListsTheBusyWorkers) {
  WorkerBoard board(threeWorkerJob());
  board.occupy(2, "x");
  board.occupy(0, "y");
  board.occupy(0, "y");  // again: still listed once
  EXPECT_EQ(board.busyWorkers(), (std::vector<std::size_t>{2, 0}));
  board.release(2);
  board.release(1);  // a free worker: nothing to do
  EXPECT_EQ(board.busyWorkers(), (std::vector<std::size_t>{0}));
  board.occupy(1, "x");
  board.occupy(0, "");  // an empty task frees the worker
  EXPECT_EQ(board.busyWorkers(), (std::vector<std::size_t>{1}));
  EXPECT_FALSE(board.isBusy(std::size_t{0}));
}

// Tests that the executor reads a start's nominal time from its table for a worker the job lists, from
// the task's own entries for one it does not, and refuses a pair with no duration.
TEST(BookkeepingTest, ExecutorTimesEveryPairAsTheJobLists) {
  const job::Job& job = threeWorkerJob();
  NominalExecutor executor(job);
  EXPECT_EQ(executor.estimate("x", "r1"), 10);
  EXPECT_EQ(executor.estimate("x", "h"), 12);
  EXPECT_EQ(executor.estimate("x", "r2"), 0);  // r2 cannot do x
  EXPECT_EQ(executor.estimate("y", "r2"), 20);
  EXPECT_EQ(executor.estimate("ghost", "r1"), 0);
  ASSERT_FALSE(executor.start("y", "r2").has_value());
  EXPECT_EQ(executor.progress("y").expected, 20);
  EXPECT_EQ(executor.nextEventTime(), 20);
  const auto refused = executor.start("x", "r2");
  ASSERT_TRUE(refused.has_value());
  EXPECT_EQ(*refused, "worker 'r2' cannot do task 'x'");
  // a worker the job does not list has no duration of its own for x either
  EXPECT_EQ(*executor.start("x", "stranger"), "worker 'stranger' cannot do task 'x'");
  // a hand-made job: the task names a worker missing from the list, who works as a robot
  job::Job handMade = job;
  handMade.tasks[0].duration["visitor"] = 7;
  NominalExecutor other(handMade);
  EXPECT_EQ(other.estimate("x", "visitor"), 7);
  ASSERT_FALSE(other.start("x", "visitor").has_value());
  EXPECT_EQ(other.nextEventTime(), 7);
}

// Tests that the episode's tables hold the job's costs, the durations that differ from them and the
// budget usage, by worker index, with NaN or 0 where the job lists nothing.
TEST(BookkeepingTest, ContextTablesMirrorTheJob) {
  const job::Job& job = threeWorkerJob();
  NominalExecutor executor(job);
  const auto policy = alloc::makeAvailabilityPolicy("none");
  EpisodeContext ctx(job, executor, *policy, alloc::SolverChoice::kAuto);
  ASSERT_EQ(ctx.taskIndex("x"), 0);
  ASSERT_EQ(ctx.taskIndex("y"), 1);
  EXPECT_EQ(ctx.taskIndex("ghost"), -1);
  const double* cost = ctx.costRow(0);
  EXPECT_EQ(cost[0], 10);
  EXPECT_TRUE(std::isnan(cost[1]));
  EXPECT_EQ(cost[2], 30);
  // r1's duration is its cost, so only the person's is a planning duration of its own
  const double* planning = ctx.planningDurationRow(0);
  EXPECT_TRUE(std::isnan(planning[0]));
  EXPECT_TRUE(std::isnan(planning[1]));
  EXPECT_EQ(planning[2], 12);
  EXPECT_EQ(ctx.costRow(1)[1], 20);
  EXPECT_EQ(ctx.usageRow(0, 0)[2], 2);
  EXPECT_EQ(ctx.usageRow(0, 0)[0], 0);
  EXPECT_EQ(ctx.usageRow(0, 1)[2], 0);
  EXPECT_FALSE(ctx.costIsEstimate(0));
}

// Tests that the next event skips a halted task and the first end of a task started again.
TEST(BookkeepingTest, NextEventSkipsHaltedAndRestartedTasks) {
  const job::Job& job = threeWorkerJob();
  NominalExecutor ex(job);
  EXPECT_EQ(ex.nextEventTime(), bt::kNever);
  ASSERT_FALSE(ex.start("y", "r2").has_value());  // ends at 20
  ASSERT_FALSE(ex.start("x", "r1").has_value());  // ends at 10
  EXPECT_EQ(ex.nextEventTime(), 10);
  ex.halt("x");
  EXPECT_EQ(ex.nextEventTime(), 20);
  ASSERT_FALSE(ex.start("x", "r1").has_value());  // halted, so it may start again: ends at 10
  EXPECT_EQ(ex.nextEventTime(), 10);
  ex.advanceTo(10);
  EXPECT_EQ(ex.nextEventTime(), 20);
  ASSERT_FALSE(ex.start("x", "r1").has_value());  // ended, and started again: ends at 20 too
  ex.advanceTo(20);
  EXPECT_EQ(ex.nextEventTime(), bt::kNever);
}

// Tests that a solve of the same tasks as the last one, its problem kept, sees the workers as they are
// now: at 10 s r1 is free again (no availability term) and r2 is half done (remaining: 30 x 0.5).
TEST(BookkeepingTest, KeptProblemSeesTheNewAvailability) {
  const job::Job job = job::parseJob(R"(job: wait
workers: [{name: r1, kind: robot}, {name: r2, kind: robot}]
tasks:
  - {name: x, duration: {r1: 10}}
  - {name: y, duration: {r2: 20}}
  - {name: z, duration: {r1: 30, r2: 30}}
groups: [[x, y, z]]
)", "wait.yaml");
  RunSpec spec;
  spec.job = &job;
  spec.tree = standardTree(job);
  spec.executor = "nominal";
  spec.policy = "remaining";
  const RunResult r = run(spec);
  ASSERT_TRUE(r.success) << r.failure();
  std::vector<std::string> solves;
  for (const auto& e : test::parsedEvents(r.events)) {
    if (e["type"] == "allocate") solves.push_back(e["pairs"].dump() + " " + e["availability"].dump());
  }
  ASSERT_EQ(solves.size(), 3u);
  // x and y start at once; z waits for a worker, both busy and neither done
  EXPECT_EQ(solves[1], R"([{"task":"z","worker":"r1","c":30.0,"g":30.0,"busy":true}] {"r1":30.0,"r2":30.0})");
  EXPECT_EQ(solves[2], R"([{"task":"z","worker":"r1","c":30.0,"g":0.0,"busy":false}] {"r2":15.0})");
}

}  // namespace
}  // namespace workcell::episode
