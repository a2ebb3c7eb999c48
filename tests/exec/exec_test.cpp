#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "workcell/exec/event.hpp"
#include "workcell/exec/human_pace.hpp"
#include "workcell/exec/registry.hpp"

namespace workcell::exec {
namespace {

using ::testing::HasSubstr;

job::Worker person(double spread, double fatigue, double learning) {
  job::Worker w;
  w.name = "ana";
  w.kind = job::WorkerKind::kHuman;
  w.spread = spread;
  w.fatigue = fatigue;
  w.learning = learning;
  return w;
}

job::Task task(const std::string& name) {
  job::Task t;
  t.name = name;
  return t;
}

// Tests that a draw depends on its arguments only: the same arguments give the same value, another
// repetition or task another one.
TEST(HumanPaceTest, DrawsAreFunctionsOfTheirArguments) {
  EXPECT_EQ(humanNormal(7, "weld", "ana", 1), humanNormal(7, "weld", "ana", 1));
  EXPECT_NE(humanNormal(7, "weld", "ana", 1), humanNormal(7, "weld", "ana", 2));
  EXPECT_NE(humanNormal(7, "weld", "ana", 1), humanNormal(7, "pack", "ana", 1));
  EXPECT_NE(humanNormal(7, "weld", "ana", 1), humanNormal(8, "weld", "ana", 1));
}

// Tests that the draws are standard normal: mean near 0 and variance near 1 over many repetitions.
TEST(HumanPaceTest, DrawsAreStandardNormal) {
  double sum = 0, squares = 0;
  const int n = 20000;
  for (int k = 1; k <= n; ++k) {
    const double z = humanNormal(3, "weld", "ana", k);
    sum += z;
    squares += z * z;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.03);
  EXPECT_NEAR(squares / n, 1.0, 0.05);
}

// Tests the factors: none without spread, fatigue and learning; fatigue per hour worked; learning by
// repetition.
TEST(HumanPaceTest, FatigueAndLearningScaleThePace) {
  const job::Task weld = task("weld");
  EXPECT_EQ(humanPace(person(0, 0, 0), weld, 1, 7200, 3), 1.0);
  EXPECT_DOUBLE_EQ(humanPace(person(0, 0.1, 0), weld, 1, 7200, 1), 1.2);
  EXPECT_DOUBLE_EQ(humanPace(person(0, 0, 0.5), weld, 1, 0, 4), 0.5);
  const double spread = humanPace(person(0.2, 0, 0), weld, 1, 0, 1);
  EXPECT_DOUBLE_EQ(spread, std::exp(0.2 * humanNormal(1, "weld", "ana", 1)));
}

// Tests that the episode's model counts repetitions per (worker, task): the n-th start of a task gets
// the n-th draw, whatever other tasks came between.
TEST(HumanPaceTest, EpisodeModelCountsRepetitions) {
  const job::Worker w = person(0.3, 0, 0.2);
  const job::Task weld = task("weld"), pack = task("pack");
  HumanPace pace(11);
  EXPECT_EQ(pace.next(w, weld, 0), humanPace(w, weld, 11, 0, 1));
  EXPECT_EQ(pace.next(w, pack, 0), humanPace(w, pack, 11, 0, 1));
  EXPECT_EQ(pace.next(w, weld, 60), humanPace(w, weld, 11, 60, 2));
}

class FixedExecutor final : public Executor {
 public:
  std::string_view name() const override { return "fixed"; }
  const bt::Clock& clock() const override { return clock_; }
  double estimate(const std::string&, const std::string&) const override { return 1; }
  std::optional<std::string> start(const std::string&, const std::string&) override { return std::nullopt; }
  TaskProgress progress(const std::string&) const override { return {}; }
  void halt(const std::string&) override {}
  double nextEventTime() const override { return bt::kNever; }
  void advanceTo(double) override {}

 private:
  bt::ManualClock clock_;
};

// Tests the registry: names in registration order, "auto" picks the first that suits the job, else the
// first registered, and an unknown name is refused with the names there are.
TEST(ExecutorRegistryTest, ResolvesAndMakesByName) {
  ExecutorRegistry r;
  r.add("plain", [](const ExecutorRequest&) { return std::make_unique<FixedExecutor>(); });
  r.add("picky", [](const ExecutorRequest&) { return std::make_unique<FixedExecutor>(); },
        [](const job::Job& j) { return j.name == "special"; });
  EXPECT_THAT(r.names(), ::testing::ElementsAre("plain", "picky"));
  EXPECT_EQ(r.namesText(), "plain, picky");
  job::Job job;
  job.name = "ordinary";
  EXPECT_EQ(r.resolve("auto", job), "plain");
  job.name = "special";
  EXPECT_EQ(r.resolve("auto", job), "picky");
  EXPECT_EQ(r.resolve("plain", job), "plain");
  EXPECT_EQ(r.make("picky", {job, 0})->name(), "fixed");
  try {
    r.make("physics", {job, 0});
    FAIL() << "an unknown executor was made";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("'physics' is not available in this build; expected one of: plain, picky"));
  }
  EXPECT_THROW(r.makeRecorder(*r.make("plain", {job, 0}), RecorderSpec{}), std::invalid_argument);
}

// Tests the type names events are written with.
TEST(EventTest, TypeNames) {
  EXPECT_EQ(typeName(Event{0, TaskStarted{}}), "start");
  EXPECT_EQ(typeName(Event{0, SpeedChanged{SpeedChanged::Kind::kStop, {}, {}, 0, 0, {}, {}}}), "stop");
  EXPECT_EQ(typeName(Event{0, ZoneChanged{ZoneChanged::Kind::kLeave, {}, {}, {}, {}, 0}}), "leave_zone");
  EventLog log;
  log.add(1, Message{"ana", "inspect", "check"});
  ASSERT_EQ(log.size(), 1u);
  ASSERT_NE(as<Message>(log.events()[0]), nullptr);
  EXPECT_EQ(as<Message>(log.events()[0])->text, "check");
  EXPECT_EQ(as<TaskStarted>(log.events()[0]), nullptr);
}

}  // namespace
}  // namespace workcell::exec
