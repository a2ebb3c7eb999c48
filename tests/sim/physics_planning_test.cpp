// Planning of a job's estimates with the shortcuts (the reach envelope, the IK cache) and without: the
// same estimates, less work. Times are measured by bench/sim/plan_bench.cpp, not here.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "workcell/job/job.hpp"
#include "workcell/sim/physics_executor.hpp"

namespace workcell::sim {
namespace {

// every robot estimate of the job, in task and worker order (NaN where the robot cannot do the task)
std::vector<double> allEstimates(const job::Job& job, const PhysicsExecutor& executor) {
  std::vector<double> out;
  for (const auto& t : job.tasks) {
    for (const auto& w : job.workers) {
      if (w.kind == job::WorkerKind::kRobot && t.capable(w.name)) out.push_back(executor.estimate(t.name, w.name));
    }
  }
  return out;
}

void expectSameBits(const std::vector<double>& a, const std::vector<double>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(std::memcmp(&a[k], &b[k], sizeof(double)), 0) << "estimate " << k << ": " << a[k] << " and " << b[k];
  }
}

PhysicsOptions withoutShortcuts() {
  PhysicsOptions o;
  o.reach_envelope = false;
  o.ik_cache = false;
  return o;
}

// Tests that the ten-arm job, every arm of which may do every task, gets bit for bit the same 100
// estimates with the shortcuts and without (few of them plans), and that the shortcuts solve less.
TEST(PhysicsPlanningTest, TenArmEstimatesAreTheSameWithShortcuts) {
  const job::Job job = job::loadJob(WORKCELL_FIXTURES_DIR "/ten-arms");
  PhysicsExecutor fast(job);
  PhysicsExecutor slow(job, withoutShortcuts());
  const auto before_fast = fast.ikCounts(), before_slow = slow.ikCounts();
  const std::vector<double> with = allEstimates(job, fast);
  const std::vector<double> without = allEstimates(job, slow);
  ASSERT_EQ(with.size(), 100u);
  expectSameBits(with, without);
  const long planned = std::count_if(with.begin(), with.end(), [](double e) { return std::isfinite(e); });
  // each task at least by the arm in front of it, and most (task, arm) pairs out of reach
  EXPECT_GE(planned, 10);
  EXPECT_LE(planned, 30);
  EXPECT_LT(fast.ikCounts().iterations - before_fast.iterations,
            (slow.ikCounts().iterations - before_slow.iterations) / 2);
}

// Tests that the kitting job's estimates are the same with the shortcuts, and that the tasks that pick
// the same part from the same pose share their solves through the cache.
TEST(PhysicsPlanningTest, KittingEstimatesAreTheSameWithShortcuts) {
  const job::Job job = job::loadJob(WORKCELL_JOBS_DIR "/kitting");
  PhysicsExecutor fast(job);
  PhysicsExecutor slow(job, withoutShortcuts());
  expectSameBits(allEstimates(job, fast), allEstimates(job, slow));
  EXPECT_GT(fast.ikCounts().hits, 0);
  EXPECT_EQ(slow.ikCounts().hits, 0);
}

// Tests that a task started before the first step plans again from the pose its estimate planned from,
// and is answered from the cache, its expected duration the estimate.
TEST(PhysicsPlanningTest, TaskStartedAtOnceReusesItsEstimatesSolves) {
  const job::Job job = job::loadJob(WORKCELL_JOBS_DIR "/kitting");
  PhysicsExecutor executor(job);
  const double estimate = executor.estimate("kit_box", "left");
  ASSERT_TRUE(std::isfinite(estimate));
  const auto before = executor.ikCounts();
  ASSERT_FALSE(executor.start("kit_box", "left").has_value());
  executor.advanceTo(executor.model()->opt.timestep);
  const auto after = executor.ikCounts();
  EXPECT_GT(after.requests, before.requests);
  EXPECT_EQ(after.hits - before.hits, after.requests - before.requests);
  EXPECT_EQ(executor.progress("kit_box").expected, estimate);
}

}  // namespace
}  // namespace workcell::sim
