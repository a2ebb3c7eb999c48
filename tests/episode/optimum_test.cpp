#include "workcell/episode/optimum.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "workcell/job/job.hpp"

namespace workcell::episode {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Pair;
using ::testing::UnorderedElementsAre;

// the least makespan of a group over every assignment of its tasks to capable workers
double bruteForceGroup(const job::Job& job, const std::vector<std::string>& tasks) {
  std::vector<double> load(job.workers.size(), 0.0);
  double best = INFINITY;
  std::function<void(std::size_t)> rec = [&](std::size_t j) {
    if (j == tasks.size()) {
      best = std::min(best, *std::max_element(load.begin(), load.end()));
      return;
    }
    const job::Task* task = job.findTask(tasks[j]);
    for (std::size_t i = 0; i < job.workers.size(); ++i) {
      const auto it = task->duration.find(job.workers[i].name);
      if (it == task->duration.end()) continue;
      load[i] += it->second;
      rec(j + 1);
      load[i] -= it->second;
    }
  };
  rec(0);
  return best;
}

// the largest worker load of an assignment, from the job's durations
double loadOf(const job::Job& job, const GroupOptimum& g) {
  std::map<std::string, double> load;
  for (const auto& [task, worker] : g.assignment) load[worker] += job.findTask(task)->duration.at(worker);
  double most = 0;
  for (const auto& [worker, l] : load) most = std::max(most, l);
  return most;
}

class PaperJobOptimumTest : public ::testing::Test {
 protected:
  job::Job job_ = job::loadJob(WORKCELL_JOBS_DIR "/paper-table2");
};

// Tests that each group's optimum of the reference job equals the exhaustive one (4^3, 4^4, 4^5 and 4^2
// assignments), that its schedule reaches it, and that the total is their sum: 16 + 18 + 75 + 10 = 119.
TEST_F(PaperJobOptimumTest, GroupOptimaMatchBruteForce) {
  const JobOptimum o = jobOptimum(job_);
  ASSERT_EQ(o.groups.size(), 4u);
  double sum = 0;
  for (std::size_t g = 0; g < o.groups.size(); ++g) {
    const GroupOptimum& group = o.groups[g];
    EXPECT_EQ(group.name, "group" + std::to_string(g + 1));
    EXPECT_EQ(group.tasks, job_.groups[g]);
    ASSERT_EQ(group.status, alloc::MakespanStatus::kOptimal) << group.message;
    EXPECT_DOUBLE_EQ(group.optimum, bruteForceGroup(job_, job_.groups[g]));
    EXPECT_EQ(group.assignment.size(), group.tasks.size());
    EXPECT_DOUBLE_EQ(loadOf(job_, group), group.optimum);
    sum += group.optimum;
  }
  EXPECT_DOUBLE_EQ(o.total, sum);
  EXPECT_DOUBLE_EQ(o.groups[0].optimum, 16);
  EXPECT_DOUBLE_EQ(o.groups[1].optimum, 18);
  EXPECT_DOUBLE_EQ(o.groups[2].optimum, 75);
  EXPECT_DOUBLE_EQ(o.groups[3].optimum, 10);
  EXPECT_DOUBLE_EQ(o.total, 119);
  EXPECT_TRUE(o.proven());
}

// Tests that the third group's schedule is the one of least total work among its 14 optimal ones:
// w1 does a8 then a12 (30 + 45 = 75), the others one task each.
TEST_F(PaperJobOptimumTest, ThirdGroupScheduleIsTheLeastWorkOptimum) {
  const JobOptimum o = jobOptimum(job_);
  EXPECT_THAT(o.groups[2].assignment, UnorderedElementsAre(Pair("a8", "w1"), Pair("a9", "w2"), Pair("a10", "w3"),
                                                           Pair("a11", "w4"), Pair("a12", "w1")));
}

const char* kTinyJob = R"(job: tiny
workers:
  - {name: r1, kind: robot}
  - {name: h1, kind: human}
tasks:
  - {name: t1, duration: {r1: 10, h1: 12}, cost: {r1: 1}}
  - {name: t2, duration: {h1: 5}}
  - {name: t3, duration: {r1: 4, h1: 3}}
  - {name: t4, duration: {r1: 4, h1: 4}}
groups:
  - [t1, t2]
  - [t3, t4]
)";

// Tests a hand-solved job: group1 puts t1 on r1 (10) beside t2 on h1 (5), by durations, not by the lower
// cost; group2 splits t3 and t4 (max(3, 4) = 4, where either worker alone needs 7 or 8); total 14.
TEST(JobOptimumTest, TinyJobByHand) {
  const job::Job job = job::parseJob(kTinyJob, "tiny.yaml");
  const JobOptimum o = jobOptimum(job);
  ASSERT_EQ(o.groups.size(), 2u);
  EXPECT_EQ(o.groups[0].name, "group1");
  EXPECT_THAT(o.groups[0].tasks, ElementsAre("t1", "t2"));
  EXPECT_DOUBLE_EQ(o.groups[0].optimum, 10);
  EXPECT_THAT(o.groups[0].assignment, UnorderedElementsAre(Pair("t1", "r1"), Pair("t2", "h1")));
  EXPECT_EQ(o.groups[1].name, "group2");
  EXPECT_DOUBLE_EQ(o.groups[1].optimum, 4);
  EXPECT_THAT(o.groups[1].assignment, UnorderedElementsAre(Pair("t3", "h1"), Pair("t4", "r1")));
  EXPECT_DOUBLE_EQ(o.total, 14);
  EXPECT_TRUE(o.proven());
}

// Tests that a group with a task nobody can do has no optimum, names the task, and makes the total NaN,
// while the other groups are still solved.
TEST(JobOptimumTest, TaskNobodyCanDoMakesTheTotalNaN) {
  job::Job job = job::parseJob(kTinyJob, "tiny.yaml");
  job.tasks[1].duration.clear();  // t2: no worker left (the loader would refuse this job)
  const JobOptimum o = jobOptimum(job);
  EXPECT_EQ(o.groups[0].status, alloc::MakespanStatus::kInfeasible);
  EXPECT_TRUE(std::isnan(o.groups[0].optimum));
  EXPECT_TRUE(o.groups[0].assignment.empty());
  EXPECT_THAT(o.groups[0].message, HasSubstr("no worker can do t2"));
  EXPECT_DOUBLE_EQ(o.groups[1].optimum, 4);
  EXPECT_TRUE(std::isnan(o.total));
  EXPECT_FALSE(o.proven());
}

}  // namespace
}  // namespace workcell::episode
