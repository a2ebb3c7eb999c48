#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "workcell/episode/nominal_executor.hpp"

namespace workcell::episode {
namespace {

// a job of n one-worker tasks for a human with the given variability
job::Job humanJob(int n, double spread, double fatigue = 0, double learning = 0) {
  job::Job job;
  job.name = "h";
  job::Worker h;
  h.name = "h";
  h.kind = job::WorkerKind::kHuman;
  h.spread = spread;
  h.fatigue = fatigue;
  h.learning = learning;
  job.workers.push_back(h);
  for (int k = 0; k < n; ++k) {
    job::Task t;
    t.name = "t";
    t.name += std::to_string(k);
    t.duration["h"] = 10;
    t.cost["h"] = 10;
    job.tasks.push_back(t);
  }
  return job;
}

// runs every task in turn and returns the durations the person took
std::vector<double> durations(const job::Job& job, std::uint64_t seed) {
  NominalExecutor ex(job, seed);
  std::vector<double> out;
  for (const auto& t : job.tasks) {
    EXPECT_FALSE(ex.start(t.name, "h").has_value());
    EXPECT_DOUBLE_EQ(ex.progress(t.name).expected, 10);  // the allocator keeps seeing the nominal time
    ex.advanceTo(ex.nextEventTime());
    const auto p = ex.progress(t.name);
    EXPECT_EQ(p.state, exec::TaskState::kSucceeded);
    out.push_back(p.measured);
  }
  return out;
}

// Tests that human durations are nominal times a lognormal factor with median 1 and the configured spread,
// reproducible for a seed and different for another.
TEST(VariabilityTest, LognormalWithMedianOneAndSpread) {
  const job::Job job = humanJob(4000, 0.3);
  const auto a = durations(job, 11);
  EXPECT_EQ(a, durations(job, 11));
  EXPECT_NE(a, durations(job, 12));
  std::vector<double> logs;
  for (double d : a) logs.push_back(std::log(d / 10));
  std::vector<double> sorted = logs;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  EXPECT_NEAR(sorted[sorted.size() / 2], 0.0, 0.03);  // median factor 1
  double mean = 0, var = 0;
  for (double l : logs) mean += l / logs.size();
  for (double l : logs) var += (l - mean) * (l - mean) / logs.size();
  EXPECT_NEAR(std::sqrt(var), 0.3, 0.02);
}

// Tests that spread 0 is exact, a task's own spread overrides the worker's, and robots are exact.
TEST(VariabilityTest, ZeroSpreadTaskOverrideAndRobotsAreExact) {
  for (double d : durations(humanJob(20, 0.0), 1)) EXPECT_DOUBLE_EQ(d, 10);
  job::Job job = humanJob(20, 0.5);
  for (auto& t : job.tasks) t.spread = 0.0;
  for (double d : durations(job, 1)) EXPECT_DOUBLE_EQ(d, 10);
  job::Job robot = humanJob(5, 0.5);
  robot.workers[0].kind = job::WorkerKind::kRobot;
  for (double d : durations(robot, 1)) EXPECT_DOUBLE_EQ(d, 10);
}

// Tests that fatigue slows a person with accumulated work and learning speeds up repetitions.
TEST(VariabilityTest, FatigueAndLearning) {
  const auto tired = durations(humanJob(10, 0.0, /*fatigue=*/0.36), 1);
  // after t seconds of work the next task takes 10 * (1 + 0.36 t / 3600)
  EXPECT_DOUBLE_EQ(tired[0], 10);
  EXPECT_GT(tired[9], tired[1]);
  EXPECT_NEAR(tired[1], 10 * (1 + 0.36 * 10 / 3600), 1e-9);
  // the same task repeated: learning makes the n-th take n^-0.5 of its time
  job::Job job = humanJob(1, 0.0, 0, 0.5);
  NominalExecutor ex(job, std::uint64_t{1});
  std::vector<double> reps;
  for (int k = 0; k < 4; ++k) {
    ASSERT_FALSE(ex.start("t0", "h").has_value());
    ex.advanceTo(ex.nextEventTime());
    reps.push_back(ex.progress("t0").measured);
  }
  EXPECT_DOUBLE_EQ(reps[0], 10);
  EXPECT_NEAR(reps[3], 10 * std::pow(4.0, -0.5), 1e-9);
}

}  // namespace
}  // namespace workcell::episode
