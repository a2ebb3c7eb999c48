// A group is a set: the schedule never depends on the order in which it lists its tasks, even when tasks
// end at the same instant (docs/method.md section 4, availability at an instant).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "workcell/alloc/availability_policy.hpp"
#include "workcell/episode/run.hpp"

namespace workcell::episode {
namespace {

// task -> (worker, start, end)
using Schedule = std::map<std::string, std::tuple<std::string, double, double>>;

Schedule scheduleOf(const job::Job& job, const std::string& policy) {
  RunSpec spec;
  spec.job = &job;
  spec.tree = standardTree(job);
  spec.executor = "nominal";
  spec.policy = policy;
  const RunResult r = run(spec);
  EXPECT_TRUE(r.success) << r.failure();
  Schedule s;
  for (const auto& t : r.tasks) s[t.task] = {t.worker, t.start, t.end};
  return s;
}

// n workers and one group of tasks with durations that are multiples of 5 s, so that tasks often end
// together; a few pairs are left out (a worker who cannot do a task)
std::string randomJob(std::mt19937& rng, int workers, int tasks, const std::vector<int>& order) {
  std::ostringstream y;
  y << "job: order\nworkers:\n";
  for (int i = 0; i < workers; ++i) y << "  - {name: w" << i << ", kind: robot}\n";
  y << "tasks:\n";
  std::uniform_int_distribution<int> steps(1, 4);
  std::uniform_int_distribution<int> cannot(0, 5);
  for (int j = 0; j < tasks; ++j) {
    y << "  - {name: t" << j << ", duration: {";
    bool first = true;
    for (int i = 0; i < workers; ++i) {
      if (i > 0 && cannot(rng) == 0) continue;  // w0 can do everything, so every task has a worker
      y << (first ? "" : ", ") << "w" << i << ": " << 5 * steps(rng);
      first = false;
    }
    y << "}}\n";
  }
  y << "groups:\n  - [";
  for (std::size_t k = 0; k < order.size(); ++k) y << (k ? ", " : "") << "t" << order[k];
  y << "]\n";
  return y.str();
}

// Tests that every order of a group's list gives the same schedule, under every policy, for jobs whose
// tasks end at the same instants (the old solve-before-poll order changed it for some orders).
TEST(AllocationOrderTest, EveryListOrderGivesTheSameSchedule) {
  std::mt19937 rng(20261213);
  int checked = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const int workers = 2 + trial % 2, tasks = 4 + trial % 2;
    std::vector<int> order(static_cast<std::size_t>(tasks));
    for (int j = 0; j < tasks; ++j) order[static_cast<std::size_t>(j)] = j;
    // the same job (the same draws) written with its group in every order
    const std::mt19937 start = rng;
    std::map<std::string, Schedule> reference;
    do {
      std::mt19937 draw = start;
      const job::Job job = job::parseJob(randomJob(draw, workers, tasks, order), "order.yaml");
      for (const auto& policy : alloc::availabilityPolicyNames()) {
        const Schedule s = scheduleOf(job, policy);
        auto [it, fresh] = reference.emplace(policy, s);
        if (!fresh) {
          ASSERT_EQ(s, it->second) << "trial " << trial << ", policy " << policy;
        }
        ++checked;
      }
    } while (std::next_permutation(order.begin(), order.end()));
    std::mt19937 advance = start;
    (void)randomJob(advance, workers, tasks, order);
    rng = advance;
  }
  EXPECT_GT(checked, 1000);
}

// Tests an instant like the issue's example: t1 (on w1) and t3 (on w2) end together at 10 s while t2 waits;
// both workers are free when t2 is allocated at 10 s, so t2 starts at once on the worker that suits it
// (w2, 12 s), whichever order the group lists its tasks in.
TEST(AllocationOrderTest, TasksEndingTogetherFreeTheirWorkersBeforeTheSolve) {
  for (const char* group : {"[t1, t2, t3]", "[t2, t1, t3]", "[t3, t2, t1]", "[t2, t3, t1]"}) {
    const job::Job job = job::parseJob(std::string(R"(job: instant
workers: [{name: w1, kind: robot}, {name: w2, kind: robot}]
tasks:
  - {name: t1, duration: {w1: 10, w2: 40}}
  - {name: t2, duration: {w1: 30, w2: 12}}
  - {name: t3, duration: {w1: 40, w2: 10}}
groups:
  - )") + group + "\n",
                                       "instant.yaml");
    for (const char* policy : {"none", "binary", "remaining", "wait"}) {
      const Schedule s = scheduleOf(job, policy);
      EXPECT_EQ(std::get<0>(s.at("t1")), "w1") << group << " " << policy;
      EXPECT_EQ(std::get<0>(s.at("t2")), "w2") << group << " " << policy;
      EXPECT_DOUBLE_EQ(std::get<1>(s.at("t2")), 10.0) << group << " " << policy;
      EXPECT_DOUBLE_EQ(std::get<2>(s.at("t2")), 22.0) << group << " " << policy;
    }
  }
}

}  // namespace
}  // namespace workcell::episode
