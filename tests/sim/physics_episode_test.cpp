// A whole physics episode of the default job: real MuJoCo, two arms, the allocator in the loop.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include "workcell/report/event_json.hpp"
#include "workcell/episode/run.hpp"
#include "../support/parsed_events.hpp"
#include "workcell/episode/timeline.hpp"
#include "workcell/sim/physics_executor.hpp"
#include "../support/physics_registry.hpp"
#include "workcell/sim/registration.hpp"

namespace workcell::sim {
namespace {

const exec::ExecutorRegistry& registry() { return workcell::testing::physicsRegistry(); }

episode::RunResult runJob(const job::Job& job, const std::string& policy, std::uint64_t seed) {
  episode::RunSpec spec;
  spec.job = &job;
  spec.executor = "auto";
  spec.policy = policy;
  spec.seed = seed;
  return episode::run(spec, registry());
}

episode::RunResult runKitting() {
  static const job::Job job = job::loadJob(WORKCELL_JOBS_DIR "/kitting");
  return runJob(job, "remaining", 0);
}

std::string eventsOf(const episode::RunResult& r) {
  std::ostringstream out;
  report::writeEventsJsonl(r.events, out);
  return out.str();
}

// Tests that the two-arm kitting episode places every part in its slot, with measured durations within
// 20 percent of the planned estimates, and that the same seed gives the same event log byte for byte.
TEST(PhysicsEpisodeTest, KittingPlacesAllPartsDeterministically) {
  const auto first = runKitting();
  ASSERT_TRUE(first.success) << first.failure();
  EXPECT_EQ(physicsFigures(first.figures).parts_expected, 4);
  EXPECT_EQ(physicsFigures(first.figures).parts_placed, 4);
  EXPECT_EQ(physicsFigures(first.figures).parts_lost, 0);
  EXPECT_EQ(first.executor, "physics");
  EXPECT_TRUE(first.figures.fault.empty()) << first.figures.fault;
  // the shared zones: one holder at a time, and the seconds each task waited for one
  std::map<std::string, double> waited;
  std::map<std::string, std::string> holder;
  int turns = 0;
  for (const auto& e : test::parsedEvents(first.events)) {
    const std::string type = e["type"];
    if (type == "enter_zone") {
      EXPECT_EQ(holder[e["zone"]], "") << "two workers in zone " << e["zone"] << " at t=" << e["t"];
      holder[e["zone"]] = e["worker"];
      waited[e["task"]] += e["waited"].get<double>();
      turns += e["waited"].get<double>() > 0 ? 1 : 0;
    } else if (type == "leave_zone") {
      EXPECT_EQ(holder[e["zone"]], e["worker"].get<std::string>());
      holder[e["zone"]] = "";
    }
  }
  // the kit tasks go two at a time to slots 9 and 27 cm apart, too close for two grippers: they took turns
  EXPECT_GE(turns, 1);
  std::set<std::string> workers;
  for (const auto& t : first.tasks) {
    workers.insert(t.worker);
    // a robot's estimate is its planned duration (and the wait it expects); a person's time varies by design
    if (t.worker == "ana") continue;
    EXPECT_NEAR(t.measured - waited[t.task], t.estimated, 0.2 * t.estimated) << t.task << " waited " << waited[t.task];
  }
  // full collisions: no robot went into another or into a fixture by 2 mm or more
  for (const auto& c : physicsFigures(first.figures).contacts) {
    if (c.pair_class == "robot_robot" || c.pair_class == "robot_fixture") {
      EXPECT_LT(c.max_penetration, 0.002) << c.pair_class;
    }
  }
  // both arms work, the allocation following who is closer, and the person does the human tasks
  EXPECT_EQ(workers, (std::set<std::string>{"left", "right", "ana"}));
  // the person walked round, picked the cap and set it down by the tray
  for (const auto& p : physicsFigures(first.figures).parts) {
    if (p.part != "cap") continue;
    EXPECT_NEAR(p.position[0], 0.0, 0.03);
    EXPECT_NEAR(p.position[1], 0.12, 0.03);
  }
  const auto second = runKitting();
  EXPECT_EQ(eventsOf(first), eventsOf(second));
}

// Tests that the kitting episode's timeline shows the arms slowed near the person and a wait for the tray,
// each inside the span of the task it is logged with.
TEST(PhysicsEpisodeTest, KittingTimelineHasSlowdownsAndAZoneWait) {
  const auto r = runKitting();
  ASSERT_TRUE(r.success) << r.failure();
  const auto intervals = episode::taskIntervals(r.events, r.tasks);
  std::map<episode::IntervalKind, int> count;
  for (const auto& i : intervals) {
    ++count[i.kind];
    const episode::TaskRecord* task = nullptr;
    for (const auto& t : r.tasks) {
      if (t.task == i.task) task = &t;
    }
    ASSERT_NE(task, nullptr) << i.task;
    EXPECT_EQ(i.worker, task->worker);
    EXPECT_LT(i.start, i.end);
    if (i.kind != episode::IntervalKind::kWorkerWait) {
      EXPECT_GE(i.start, task->start) << i.task;
      EXPECT_LE(i.end, task->end) << i.task;
    }
    if (i.kind == episode::IntervalKind::kSlowdown) {
      EXPECT_GT(i.speed, 0);
      EXPECT_LT(i.speed, 1);
    }
  }
  EXPECT_GE(count[episode::IntervalKind::kSlowdown], 1);
  // the arms take turns at the tray, so one of them waits for it
  ASSERT_GE(count[episode::IntervalKind::kZoneWait], 1);
  for (const auto& i : intervals) {
    if (i.kind == episode::IntervalKind::kZoneWait) {
      EXPECT_EQ(i.zone, "tray");
    }
  }
}

// Tests the two-person kitting job: every part placed, the arms and people taking turns at the tray,
// no penetration of 2 mm between robots or into fixtures, no contact between a person and an arm,
// the two people never overlapping, and each person stepping back after their task.
TEST(PhysicsEpisodeTest, TwoPeopleAndTwoArmsShareTheTray) {
  const job::Job job = job::loadJob(WORKCELL_JOBS_DIR "/kitting-2p");
  const auto r = runJob(job, "remaining", 0);
  ASSERT_TRUE(r.success) << r.failure();
  EXPECT_EQ(physicsFigures(r.figures).parts_placed, 4);
  EXPECT_EQ(physicsFigures(r.figures).parts_lost, 0);
  for (const auto& c : physicsFigures(r.figures).contacts) {
    if (c.pair_class == "robot_robot" || c.pair_class == "robot_fixture") {
      EXPECT_LT(c.max_penetration, 0.002) << c.pair_class;
    }
    if (c.pair_class == "robot_human" || c.pair_class == "human_human") {
      EXPECT_EQ(c.steps, 0) << c.pair_class;
    }
  }
  std::set<std::string> stepped_back, workers;
  int waits = 0;
  for (const auto& e : test::parsedEvents(r.events)) {
    if (e["type"] == "step_back") stepped_back.insert(e["worker"].get<std::string>());
    if (e["type"] == "wait_zone") ++waits;
  }
  for (const auto& t : r.tasks) workers.insert(t.worker);
  EXPECT_EQ(workers, (std::set<std::string>{"left", "right", "ana", "ben"}));
  EXPECT_EQ(stepped_back, (std::set<std::string>{"ana", "ben"}));
  EXPECT_GE(waits, 1);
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
  EXPECT_EQ(p.state, exec::TaskState::kFailed);
  EXPECT_THAT(p.reason, ::testing::HasSubstr("unstable"));
  EXPECT_THAT(executor.fault(), ::testing::HasSubstr("unstable"));
  EXPECT_EQ(executor.figures().fault, executor.fault());
  // MuJoCo's own warning reaches the episode's log (and no MUJOCO_LOG.TXT)
  exec::EventLog log;
  executor.takeEvents(log);
  std::ostringstream text;
  report::writeEventsJsonl(log, text);
  EXPECT_THAT(text.str(), ::testing::HasSubstr("\"type\":\"mujoco_warning\""));
  EXPECT_THAT(text.str(), ::testing::HasSubstr("QVEL"));
}

// Tests that an overflowing contact buffer fails the running task and the episode, naming the buffer,
// instead of letting parts fall through the floor unnoticed.
TEST(PhysicsEpisodeTest, ContactBufferOverflowIsAReportedFailure) {
  const job::Job job = job::loadJob(WORKCELL_JOBS_DIR "/kitting");
  PhysicsExecutor executor(job);
  ASSERT_FALSE(executor.start("stage_box", "left").has_value());
  executor.advanceTo(0.1);
  EXPECT_EQ(executor.fault(), "");
  // what MuJoCo 2.2 does when the buffer is full: it counts the warning and drops the contacts (a real
  // overflow of a scene is tested in scene_test.cpp; here, what the executor makes of it)
  executor.data()->warning[mjWARN_CONTACTFULL].number += 1;
  executor.data()->warning[mjWARN_CONTACTFULL].lastinfo = executor.model()->nconmax;
  executor.advanceTo(0.2);
  EXPECT_THAT(executor.fault(), ::testing::HasSubstr("contact buffer"));
  EXPECT_THAT(executor.fault(), ::testing::HasSubstr("nconmax = " + std::to_string(executor.model()->nconmax)));
  const auto p = executor.progress("stage_box");
  EXPECT_EQ(p.state, exec::TaskState::kFailed);
  EXPECT_THAT(p.reason, ::testing::HasSubstr("contact buffer"));
}

// Tests that a task a robot cannot reach is estimated as impossible for it (NaN), so the allocator never
// gives it that robot.
TEST(PhysicsEpisodeTest, UnreachableTaskIsNotEstimated) {
  job::Job job = job::loadJob(WORKCELL_JOBS_DIR "/kitting");
  job.tasks[0].primitives = {job::MovePrimitive{.position = job::Vec3{2.5, 2.5, 2.5}}};
  PhysicsExecutor executor(job);
  EXPECT_TRUE(std::isnan(executor.estimate(job.tasks[0].name, "left")));
  EXPECT_TRUE(std::isfinite(executor.estimate(job.tasks[1].name, "right")));
}

}  // namespace
}  // namespace workcell::sim

namespace workcell::sim {
namespace {

// runs one task to its end on a fresh executor; its measured duration
double runTask(PhysicsExecutor& ex, const std::string& task, const std::string& worker) {
  EXPECT_FALSE(ex.start(task, worker).has_value());
  while (ex.progress(task).state == exec::TaskState::kRunning) ex.advanceTo(ex.nextEventTime());
  EXPECT_EQ(ex.progress(task).state, exec::TaskState::kSucceeded) << ex.progress(task).reason;
  return ex.progress(task).measured;
}

// Tests that speed and separation monitoring slows and stops an arm while a person is close, lets it
// resume when they leave, logs it, and lengthens the measured duration.
TEST(SeparationTest, ArmSlowsStopsAndResumes) {
  const job::Job job = job::loadJob(WORKCELL_JOBS_DIR "/kitting");
  PhysicsExecutor alone(job);
  const double free_run = runTask(alone, "stage_box", "left");

  PhysicsExecutor shared(job);
  // a person leaning over the left bin for the first two seconds, then gone
  shared.setHumanPoints([](const mjData* d) {
    return std::vector<Eigen::Vector3d>{d->time < 2.0 ? Eigen::Vector3d(-0.6, 0.1, 1.1) : Eigen::Vector3d(5, 5, 1)};
  });
  const double slowed = runTask(shared, "stage_box", "left");
  EXPECT_GT(slowed, free_run + 0.5);
  exec::EventLog log;
  shared.takeEvents(log);
  std::vector<std::string> types;
  for (const auto& e : test::parsedEvents(log)) {
    // the speed changes; the shared zones the arm went through log events of their own
    if (e.contains("speed")) types.push_back(e["type"]);
  }
  ASSERT_FALSE(types.empty());
  EXPECT_NE(std::find(types.begin(), types.end(), "stop"), types.end());
  EXPECT_EQ(types.back(), "resume");
  EXPECT_TRUE(std::find(types.begin(), types.end(), "slowdown") != types.end() ||
              std::find(types.begin(), types.end(), "stop") != types.end());
}

// Tests the monitor's scale: full at or beyond the protective distance, zero within the minimum.
TEST(SeparationTest, ScaleIsLinearBetweenTheDistances) {
  SeparationMonitor m;
  EXPECT_DOUBLE_EQ(m.scale(1.5), 1.0);
  EXPECT_DOUBLE_EQ(m.scale(1.0), 1.0);
  EXPECT_DOUBLE_EQ(m.scale(0.65), 0.5);
  EXPECT_DOUBLE_EQ(m.scale(0.3), 0.0);
  EXPECT_DOUBLE_EQ(m.scale(0.1), 0.0);
  EXPECT_NEAR(separation({Eigen::Vector3d(0, 1, 0)}, {Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(1, 0, 0)}), 1.0, 1e-12);
}

}  // namespace
}  // namespace workcell::sim

namespace workcell::sim {
namespace {

// Tests that the default job, robots and person together, places every part under each availability
// policy, and that the person's durations change with the seed.
TEST(PhysicsEpisodeTest, EveryPolicyPlacesAllPartsAndSeedsVaryThePerson) {
  const job::Job job = job::loadJob(WORKCELL_JOBS_DIR "/kitting");
  std::set<double> cap_times;
  std::uint64_t seed = 1;
  for (const char* policy : {"none", "binary", "remaining"}) {
    const auto r = runJob(job, policy, seed++);
    ASSERT_TRUE(r.success) << policy << ": " << r.failure();
    EXPECT_EQ(physicsFigures(r.figures).parts_placed, 4) << policy;
    EXPECT_EQ(physicsFigures(r.figures).parts_lost, 0) << policy;
    for (const auto& t : r.tasks) {
      if (t.task == "place_cap") cap_times.insert(t.measured);
    }
  }
  EXPECT_EQ(cap_times.size(), 3u);
}

}  // namespace
}  // namespace workcell::sim

namespace workcell::sim {
namespace {

// Tests that the arm slows down and stops as the proxy walks up to it, and resumes when the person walks
// away: the whole loop of speed and separation monitoring with the human proxy's body.
TEST(SeparationTest, ProxyApproachingSlowsTheArm) {
  job::Job job = job::loadJob(WORKCELL_JOBS_DIR "/kitting");
  job::Task visit;
  visit.name = "visit";
  visit.duration["ana"] = 5;
  visit.skills = {job::GotoSkill{.position = job::Vec3{-1.15, -0.25, 0}}, job::WorkSkill{.duration = 1.5},
                  job::GotoSkill{.position = job::Vec3{0, 1.4, 0}}};
  job.tasks.push_back(visit);
  PhysicsExecutor alone(job);
  const double free_run = runTask(alone, "stage_box", "left");

  PhysicsExecutor shared(job);
  ASSERT_FALSE(shared.start("visit", "ana").has_value());
  const double slowed = runTask(shared, "stage_box", "left");
  exec::EventLog log;
  shared.takeEvents(log);
  std::set<std::string> types;
  for (const auto& e : test::parsedEvents(log)) types.insert(e["type"].get<std::string>());
  EXPECT_TRUE(types.count("slowdown") == 1 || types.count("stop") == 1);
  EXPECT_EQ(types.count("resume"), 1u);
  EXPECT_GT(slowed, free_run + 0.2);
}

}  // namespace
}  // namespace workcell::sim
