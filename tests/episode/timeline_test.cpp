#include "workcell/episode/timeline.hpp"

#include <gtest/gtest.h>

#include "workcell/episode/nodes.hpp"
#include "workcell/episode/run.hpp"

namespace workcell::episode {
namespace {

TaskRecord record(const std::string& task, const std::string& worker, double start, double end) {
  TaskRecord r;
  r.task = task;
  r.worker = worker;
  r.start = start;
  r.end = end;
  return r;
}

void speedEvent(exec::EventLog& log, double t, std::string_view type, const char* worker, const char* task, double speed) {
  using Kind = exec::SpeedChanged::Kind;
  const Kind kind = type == "stop" ? Kind::kStop : type == "resume" ? Kind::kResume : Kind::kSlowdown;
  log.add(t, exec::SpeedChanged{kind, worker, task, speed, 0.5, {}, {}});
}

std::vector<TaskInterval> ofKind(const std::vector<TaskInterval>& all, IntervalKind kind) {
  std::vector<TaskInterval> out;
  for (const auto& i : all) {
    if (i.kind == kind) out.push_back(i);
  }
  return out;
}

// Tests that a slowdown runs to the next resume, keeps its lowest speed, and is cut to the tasks it
// overlaps when the monitor's state outlasts a task.
TEST(TaskIntervals, SlowdownRunsToResumeCutToTasks) {
  exec::EventLog log;
  speedEvent(log, 1, "slowdown", "arm", "a", 0.8);
  speedEvent(log, 2, "slowdown", "arm", "a", 0.4);
  speedEvent(log, 12, "resume", "arm", "b", 1.0);
  const std::vector<TaskRecord> tasks = {record("a", "arm", 0, 5), record("b", "arm", 8, 20)};
  const auto slow = ofKind(taskIntervals(log, tasks), IntervalKind::kSlowdown);
  ASSERT_EQ(slow.size(), 2U);
  EXPECT_EQ(slow[0].task, "a");
  EXPECT_DOUBLE_EQ(slow[0].start, 1);
  EXPECT_DOUBLE_EQ(slow[0].end, 5);
  EXPECT_DOUBLE_EQ(slow[0].speed, 0.4);
  EXPECT_EQ(slow[1].task, "b");
  EXPECT_DOUBLE_EQ(slow[1].start, 8);
  EXPECT_DOUBLE_EQ(slow[1].end, 12);
}

// Tests that a stop ends a slowdown and runs to the resume, and that a stretch never resumed ends with its task.
TEST(TaskIntervals, StopFollowsSlowdownAndOpenStretchesEndWithTheTask) {
  exec::EventLog log;
  speedEvent(log, 1, "slowdown", "arm", "a", 0.5);
  speedEvent(log, 3, "stop", "arm", "a", 0.0);
  speedEvent(log, 4, "resume", "arm", "a", 1.0);
  speedEvent(log, 6, "slowdown", "arm", "a", 0.7);
  const auto all = taskIntervals(log, {record("a", "arm", 0, 9)});
  ASSERT_EQ(all.size(), 3U);
  EXPECT_EQ(all[0].kind, IntervalKind::kSlowdown);
  EXPECT_DOUBLE_EQ(all[0].end, 3);
  EXPECT_EQ(all[1].kind, IntervalKind::kStop);
  EXPECT_DOUBLE_EQ(all[1].start, 3);
  EXPECT_DOUBLE_EQ(all[1].end, 4);
  EXPECT_DOUBLE_EQ(all[1].speed, 0);
  EXPECT_EQ(all[2].kind, IntervalKind::kSlowdown);
  EXPECT_DOUBLE_EQ(all[2].start, 6);
  EXPECT_DOUBLE_EQ(all[2].end, 9);
}

// Tests that a zone wait runs from wait_zone to enter_zone and names its zone.
TEST(TaskIntervals, ZoneWaitRunsFromWaitToEnter) {
  exec::EventLog log;
  log.add(2, exec::ZoneChanged{exec::ZoneChanged::Kind::kWait, "left", "kit", "tray", "right", 0});
  log.add(5, exec::ZoneChanged{exec::ZoneChanged::Kind::kEnter, "left", "kit", "tray", {}, 3.0});
  const auto waits = ofKind(taskIntervals(log, {record("kit", "left", 0, 9)}), IntervalKind::kZoneWait);
  ASSERT_EQ(waits.size(), 1U);
  EXPECT_EQ(waits[0].worker, "left");
  EXPECT_EQ(waits[0].zone, "tray");
  EXPECT_DOUBLE_EQ(waits[0].start, 2);
  EXPECT_DOUBLE_EQ(waits[0].end, 5);
}

// Tests that under "wait" the reference job's a12, allocated to the busy w1 at 31.5 s, waits for it until it
// starts, and that no task that started at once is said to have waited.
TEST(TaskIntervals, WaitForABusyWorkerInARealEpisode) {
  const job::Job job = job::loadJob(WORKCELL_JOBS_DIR "/paper-table2");
  RunSpec spec;
  spec.job = &job;
  spec.executor = "nominal";
  spec.policy = "wait";
  const RunResult r = run(spec);
  ASSERT_TRUE(r.success) << r.failure();
  const auto waits = ofKind(taskIntervals(r.events, r.tasks), IntervalKind::kWorkerWait);
  ASSERT_FALSE(waits.empty());
  for (const auto& w : waits) {
    const TaskRecord* t = nullptr;
    for (const auto& rec : r.tasks) {
      if (rec.task == w.task) t = &rec;
    }
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(w.worker, t->worker);
    EXPECT_DOUBLE_EQ(w.end, t->start);
    EXPECT_LT(w.start, w.end);
    // it waited from an allocation inside its group
    bool in_group = false;
    for (const auto& g : r.groups) in_group = in_group || (g.start <= w.start && w.start <= g.end);
    EXPECT_TRUE(in_group) << w.task;
  }
  bool a12 = false;
  for (const auto& w : waits) a12 = a12 || w.task == "a12";
  EXPECT_TRUE(a12);
}

}  // namespace
}  // namespace workcell::episode
