// A whole physics episode of the default job: real MuJoCo, two arms, the allocator in the loop.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "workcell/episode/episode.hpp"
#include "workcell/sim/physics_executor.hpp"

namespace workcell::sim {
namespace {

episode::EpisodeResult runKitting() {
  static const job::Job job = job::loadJob(WORKCELL_JOBS_DIR "/kitting");
  episode::EpisodeOptions options;
  options.executor = "physics";
  return episode::runEpisode(job, episode::loadJobTree(job), options, std::make_unique<PhysicsExecutor>(job));
}

std::string eventsOf(const episode::EpisodeResult& r) {
  std::ostringstream out;
  r.events.write(out);
  return out.str();
}

// Tests that the two-arm kitting episode places every part in its slot, with measured durations within
// 20 percent of the planned estimates, and that the same seed gives the same event log byte for byte.
TEST(PhysicsEpisodeTest, KittingPlacesAllPartsDeterministically) {
  const auto first = runKitting();
  ASSERT_TRUE(first.success) << first.failure;
  EXPECT_EQ(first.summary["parts_expected"], 4);
  EXPECT_EQ(first.summary["parts_placed"], 4);
  EXPECT_EQ(first.summary["parts_lost"], 0);
  EXPECT_EQ(first.summary["executor"], "physics");
  for (const auto& t : first.summary["tasks"]) {
    const double est = t["estimated_duration"].get<double>(), got = t["measured_duration"].get<double>();
    EXPECT_NEAR(got, est, 0.2 * est) << t["task"];
  }
  // both arms work: the allocation follows who is closer
  std::set<std::string> workers;
  for (const auto& t : first.summary["tasks"]) workers.insert(t["worker"].get<std::string>());
  EXPECT_EQ(workers.size(), 2u);
  const auto second = runKitting();
  EXPECT_EQ(eventsOf(first), eventsOf(second));
}

// Tests that MuJoCo's silent reset on bad state is caught: the running task fails with a clear message.
TEST(PhysicsEpisodeTest, InstabilityFailsTheRunningTask) {
  const job::Job job = job::loadJob(WORKCELL_JOBS_DIR "/kitting");
  PhysicsExecutor executor(job);
  ASSERT_FALSE(executor.start("stage_box", "left").has_value());
  executor.advanceTo(0.1);
  // a non-finite velocity is what a blow-up looks like to MuJoCo's checks
  executor.data()->qvel[0] = std::nan("");
  executor.advanceTo(0.2);
  const auto p = executor.progress("stage_box");
  EXPECT_EQ(p.state, episode::TaskState::kFailed);
  EXPECT_THAT(p.reason, ::testing::HasSubstr("unstable"));
  nlohmann::ordered_json summary;
  executor.annotate(summary);
  EXPECT_TRUE(summary.contains("instability"));
}

// Tests that a task a robot cannot reach is estimated as impossible for it (NaN), so the allocator never
// gives it that robot.
TEST(PhysicsEpisodeTest, UnreachableTaskIsNotEstimated) {
  job::Job job = job::loadJob(WORKCELL_JOBS_DIR "/kitting");
  job.tasks[0].primitives = {{"move", {{"position", "2.5 2.5 2.5"}}}};
  PhysicsExecutor executor(job);
  EXPECT_TRUE(std::isnan(executor.estimate(job.tasks[0].name, "left")));
  EXPECT_TRUE(std::isfinite(executor.estimate(job.tasks[1].name, "right")));
}

}  // namespace
}  // namespace workcell::sim
