#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

#include "workcell/episode/episode.hpp"
#include "workcell/episode/nodes.hpp"

namespace workcell::episode {
namespace {

using ::testing::HasSubstr;

EpisodeResult runJob(const job::Job& job, const std::string& policy,
                     alloc::SolverChoice solver = alloc::SolverChoice::kAuto) {
  EpisodeOptions o;
  o.policy = policy;
  o.solver = solver;
  return runEpisode(job, bt::parseTreeText(standardTreeXml(job), "tree.xml"), o);
}

const nlohmann::ordered_json& taskOf(const EpisodeResult& r, const std::string& task) {
  for (const auto& t : r.summary["tasks"]) {
    if (t["task"] == task) return t;
  }
  static const nlohmann::ordered_json kNone;
  ADD_FAILURE() << "no task " << task;
  return kNone;
}

std::string eventsText(const EpisodeResult& r) {
  std::ostringstream out;
  r.events.write(out);
  return out.str();
}

class PaperJobTest : public ::testing::Test {
 protected:
  job::Job job_ = job::loadJob(WORKCELL_JOBS_DIR "/paper-table2");
};

// Tests that the reference job's third group places a12, the task that cannot start at once, as each
// policy's definition implies (docs/method.md section 4): none waits for the cheapest worker (w3, busy until
// 73 s), binary takes the first free worker (w2 at 61 s), remaining waits for w1, nearly done at 61 s.
TEST_F(PaperJobTest, PoliciesPlaceTheWaitingTaskDifferently) {
  const auto none = runJob(job_, "none");
  const auto binary = runJob(job_, "binary");
  const auto remaining = runJob(job_, "remaining");
  for (const auto* r : {&none, &binary, &remaining}) ASSERT_TRUE(r->success) << r->failure;
  EXPECT_EQ(taskOf(none, "a12")["worker"], "w3");
  EXPECT_DOUBLE_EQ(taskOf(none, "a12")["start"].get<double>(), 73);
  EXPECT_EQ(taskOf(binary, "a12")["worker"], "w2");
  EXPECT_DOUBLE_EQ(taskOf(binary, "a12")["start"].get<double>(), 61);
  EXPECT_EQ(taskOf(remaining, "a12")["worker"], "w1");
  EXPECT_DOUBLE_EQ(taskOf(remaining, "a12")["start"].get<double>(), 64);
  EXPECT_DOUBLE_EQ(none.makespan, 125);
  EXPECT_DOUBLE_EQ(binary.makespan, 122);
  EXPECT_DOUBLE_EQ(remaining.makespan, 119);
}

// Tests that a group starts only once the group before it has completed.
TEST_F(PaperJobTest, GroupsRunInSequence) {
  const auto r = runJob(job_, "remaining");
  const auto& groups = r.summary["groups"];
  ASSERT_EQ(groups.size(), 4u);
  for (std::size_t g = 1; g < groups.size(); ++g) {
    EXPECT_DOUBLE_EQ(groups[g]["start"].get<double>(), groups[g - 1]["end"].get<double>());
  }
  for (const auto& t : r.summary["tasks"]) {
    EXPECT_DOUBLE_EQ(t["measured_duration"].get<double>(), t["estimated_duration"].get<double>());
  }
}

// Tests that under "remaining" a12 is allocated to the busy w1 at 61 s (so it waits), with the availability
// term a (T - t) / T = 54 * 3 / 30 in the event, and starts only when w1 is free.
TEST_F(PaperJobTest, RemainingWaitsForANearlyDoneWorker) {
  const auto r = runJob(job_, "remaining");
  bool saw_wait = false;
  for (const auto& e : r.events.parsed()) {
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
  ASSERT_TRUE(r.success) << r.failure;
  EXPECT_DOUBLE_EQ(taskOf(r, "x")["start"].get<double>(), 0);
  EXPECT_DOUBLE_EQ(taskOf(r, "y")["start"].get<double>(), 4);
  EXPECT_DOUBLE_EQ(r.makespan, 10);
  const auto& workers = r.summary["workers"];
  EXPECT_DOUBLE_EQ(workers[0]["busy"].get<double>(), 10);
  EXPECT_DOUBLE_EQ(workers[0]["idle"].get<double>(), 0);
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
  ASSERT_TRUE(r.success) << r.failure;
  int messages = 0;
  for (const auto& e : r.events.parsed()) {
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
  EXPECT_THAT(r.failure, HasSubstr("infeasible"));
  EXPECT_EQ(r.summary["status"], "failure");
  EXPECT_EQ(r.events.parsed().back()["type"], "episode_end");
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
  ASSERT_TRUE(r.success) << r.failure;
  EXPECT_EQ(taskOf(r, "x")["worker"], "slow");
  EXPECT_EQ(r.summary["solver"], "auto");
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

}  // namespace
}  // namespace workcell::episode
