#include "workcell/alloc/makespan.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace workcell::alloc {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

constexpr double kNo = std::numeric_limits<double>::quiet_NaN();
constexpr double kTolerance = 1e-9;

/// A duration matrix written one worker per row, as the tests read it.
struct Matrix {
  int workers = 0;
  int tasks = 0;
  std::vector<double> d;  // worker-major
  double at(int i, int j) const { return d[static_cast<std::size_t>(i * tasks + j)]; }
};

Matrix rows(const std::vector<std::vector<double>>& byWorker) {
  Matrix m;
  m.workers = static_cast<int>(byWorker.size());
  m.tasks = byWorker.empty() ? 0 : static_cast<int>(byWorker.front().size());
  for (const auto& r : byWorker) m.d.insert(m.d.end(), r.begin(), r.end());
  return m;
}

MakespanSolution solve(const Matrix& m, double timeLimit = 60) {
  MakespanOptions options;
  options.time_limit = timeLimit;
  return minimiseMakespan(m.workers, m.tasks, m.d, options);
}

double loadMakespan(const Matrix& m, const std::vector<int>& wot) {
  std::vector<double> load(static_cast<std::size_t>(m.workers), 0.0);
  for (int j = 0; j < m.tasks; ++j)
    load[static_cast<std::size_t>(wot[static_cast<std::size_t>(j)])] += m.at(wot[static_cast<std::size_t>(j)], j);
  return m.workers == 0 ? 0 : *std::max_element(load.begin(), load.end());
}

double work(const Matrix& m, const std::vector<int>& wot) {
  double sum = 0;
  for (int j = 0; j < m.tasks; ++j) sum += m.at(wot[static_cast<std::size_t>(j)], j);
  return sum;
}

/// The exhaustive answer: the least makespan over all N^L assignments of capable pairs, and the least
/// total work among the assignments reaching it.
struct Reference {
  bool feasible = false;
  double makespan = 0;
  double work = 0;
};

void forEachAssignment(const Matrix& m, const std::function<void(const std::vector<int>&)>& f) {
  std::vector<int> wot(static_cast<std::size_t>(m.tasks), -1);
  std::function<void(int)> rec = [&](int j) {
    if (j == m.tasks) {
      f(wot);
      return;
    }
    for (int i = 0; i < m.workers; ++i) {
      if (std::isnan(m.at(i, j))) continue;
      wot[static_cast<std::size_t>(j)] = i;
      rec(j + 1);
    }
  };
  rec(0);
}

Reference bruteForce(const Matrix& m) {
  Reference ref;
  forEachAssignment(m, [&](const std::vector<int>& wot) {
    const double c = loadMakespan(m, wot);
    if (!ref.feasible || c < ref.makespan) ref.makespan = c;
    ref.feasible = true;
  });
  bool first = true;
  forEachAssignment(m, [&](const std::vector<int>& wot) {
    if (loadMakespan(m, wot) > ref.makespan + kTolerance) return;
    const double w = work(m, wot);
    if (first || w < ref.work) ref.work = w;
    first = false;
  });
  return ref;
}

// a random instance in which every task has a capable worker; integer durations make many ties
Matrix randomMatrix(std::mt19937_64& rng, int workers, int tasks, bool integer) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> small(0, 9);
  Matrix m;
  m.workers = workers;
  m.tasks = tasks;
  const double forbidden = std::vector<double>{0.0, 0.2, 0.5}[std::uniform_int_distribution<int>(0, 2)(rng)];
  for (int k = 0; k < workers * tasks; ++k) {
    const double d = integer ? small(rng) : std::round(100000.0 * unit(rng)) / 1000.0;
    m.d.push_back(unit(rng) < forbidden ? kNo : d);
  }
  for (int j = 0; j < tasks; ++j) {
    bool covered = false;
    for (int i = 0; i < workers; ++i) covered = covered || !std::isnan(m.at(i, j));
    if (!covered)
      m.d[static_cast<std::size_t>(std::uniform_int_distribution<int>(0, workers - 1)(rng) * tasks + j)] =
          1 + small(rng);
  }
  return m;
}

// Tests that the optimum equals the exhaustive one on 480 seeded random instances of 1-4 workers and 0-7
// tasks, that the assignment uses capable pairs and reaches the reported makespan, and that it has the
// least total work among the optimal assignments.
TEST(MinimiseMakespanTest, MatchesBruteForceOnRandomInstances) {
  std::mt19937_64 rng(20240611);
  int checked = 0;
  for (int rep = 0; rep < 6; ++rep) {
    for (int n = 1; n <= 4; ++n) {
      for (int l = 0; l <= 7; ++l) {
        for (const bool integer : {true, false}) {
          const Matrix m = randomMatrix(rng, n, l, integer);
          const Reference ref = bruteForce(m);
          ASSERT_TRUE(ref.feasible);
          const MakespanSolution s = solve(m);
          SCOPED_TRACE("N=" + std::to_string(n) + " L=" + std::to_string(l) + " rep " + std::to_string(rep));
          ASSERT_EQ(s.status, MakespanStatus::kOptimal) << s.message;
          ASSERT_EQ(s.worker_of_task.size(), static_cast<std::size_t>(l));
          for (int j = 0; j < l; ++j) {
            const int i = s.worker_of_task[static_cast<std::size_t>(j)];
            ASSERT_GE(i, 0);
            ASSERT_LT(i, n);
            ASSERT_FALSE(std::isnan(m.at(i, j))) << "task " << j << " on incapable worker " << i;
          }
          EXPECT_NEAR(s.makespan, ref.makespan, kTolerance);
          EXPECT_NEAR(loadMakespan(m, s.worker_of_task), s.makespan, kTolerance);
          EXPECT_NEAR(work(m, s.worker_of_task), ref.work, kTolerance);
          EXPECT_LE(s.lower_bound, s.makespan + kTolerance);
          EXPECT_TRUE(s.message.empty());
          ++checked;
        }
      }
    }
  }
  EXPECT_EQ(checked, 384);
}

// Tests that the MILP beats the greedy (longest-first) answer where that one is not optimal: 3,3 | 2,2,2
// on two equal workers gives 6, where longest-first gives 7.
TEST(MinimiseMakespanTest, FindsTheBalancedSplitGreedyMisses) {
  const Matrix m = rows({{3, 3, 2, 2, 2}, {3, 3, 2, 2, 2}});
  const MakespanSolution s = solve(m);
  ASSERT_EQ(s.status, MakespanStatus::kOptimal);
  EXPECT_DOUBLE_EQ(s.makespan, 6);
  const auto& w = s.worker_of_task;
  EXPECT_EQ(w[0], w[1]);
  EXPECT_EQ(w[2], w[3]);
  EXPECT_EQ(w[3], w[4]);
  EXPECT_NE(w[0], w[2]);
}

// Tests that the lower bound is the larger of the longest fastest task and the fastest total work over N.
TEST(MinimiseMakespanTest, ReportsTheCheapLowerBound) {
  // fastest durations 4, 1, 1: longest 4, average 6 / 2 = 3
  EXPECT_DOUBLE_EQ(solve(rows({{4, 1, 5}, {9, 2, 1}})).lower_bound, 4);
  // fastest durations 3, 3, 3: longest 3, average 9 / 2 = 4.5
  EXPECT_DOUBLE_EQ(solve(rows({{3, 3, 3}, {3, 3, 3}})).lower_bound, 4.5);
}

// Tests that among the assignments of least makespan the one of least total work is returned: w0 must
// take task 0 (12), the makespan, and w2 task 1 (6); task 2 fits on w1 (5, the earliest finish) or w2 (4)
// alike, and w2 does it faster.
TEST(MinimiseMakespanTest, PrefersLeastTotalWorkAmongOptima) {
  const MakespanSolution s = solve(rows({{12, kNo, kNo}, {kNo, kNo, 5}, {kNo, 6, 4}}));
  ASSERT_EQ(s.status, MakespanStatus::kOptimal);
  EXPECT_DOUBLE_EQ(s.makespan, 12);
  EXPECT_THAT(s.worker_of_task, ElementsAre(0, 2, 2));
}

// Tests that an instance solved twice gives the same assignment (many equal optima here).
TEST(MinimiseMakespanTest, SameAssignmentOnEveryRun) {
  const Matrix m = rows({{2, 2, 2, 2, 2, 2}, {2, 2, 2, 2, 2, 2}, {2, 2, 2, 2, 2, 2}});
  const MakespanSolution a = solve(m);
  const MakespanSolution b = solve(m);
  EXPECT_DOUBLE_EQ(a.makespan, 4);
  EXPECT_EQ(a.worker_of_task, b.worker_of_task);
}

// Tests that no tasks give makespan 0, optimal.
TEST(MinimiseMakespanTest, NoTasksGiveZero) {
  const MakespanSolution s = minimiseMakespan(3, 0, {});
  EXPECT_EQ(s.status, MakespanStatus::kOptimal);
  EXPECT_EQ(s.makespan, 0);
  EXPECT_TRUE(s.worker_of_task.empty());
}

// Tests that a task no worker can do makes the instance infeasible, named in the message, with no value.
TEST(MinimiseMakespanTest, TaskWithoutCapableWorkerIsInfeasible) {
  const MakespanSolution s = solve(rows({{1, kNo, 2, kNo}, {1, kNo, kNo, kNo}}));
  EXPECT_EQ(s.status, MakespanStatus::kInfeasible);
  EXPECT_THAT(s.uncoverable_tasks, ElementsAre(1, 3));
  EXPECT_THAT(s.message, HasSubstr("no worker can do task(s) 1, 3"));
  EXPECT_TRUE(std::isnan(s.makespan));
  EXPECT_THAT(s.worker_of_task, ElementsAre(-1, -1, -1, -1));
  EXPECT_EQ(toString(s.status), "infeasible");
}

// Tests that a solve stopped by its time limit reports so and still returns a valid assignment no better
// than the lower bound. Five equal workers, 40 integer tasks whose sum is not a multiple of 5: the
// relaxation stays fractional below every integer makespan, so branch and bound cannot close the gap.
TEST(MinimiseMakespanTest, TimeLimitReturnsTheBestFound) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> dist(1000, 9999);
  std::vector<double> task(40);
  double sum = 0;
  for (double& t : task) sum += t = dist(rng);
  if (static_cast<long>(sum) % 5 == 0) task[0] += 1;
  Matrix m;
  m.workers = 5;
  m.tasks = 40;
  for (int i = 0; i < 5; ++i) m.d.insert(m.d.end(), task.begin(), task.end());
  const MakespanSolution s = solve(m, 0.2);
  ASSERT_EQ(s.status, MakespanStatus::kTimeLimit);
  EXPECT_THAT(s.message, HasSubstr("time limit of 0.2 s reached"));
  EXPECT_EQ(toString(s.status), "time limit");
  EXPECT_GT(s.makespan, s.lower_bound);
  EXPECT_DOUBLE_EQ(loadMakespan(m, s.worker_of_task), s.makespan);
}

// Tests that GLPK writes nothing to the terminal while it solves.
TEST(MinimiseMakespanTest, SolvesSilently) {
  ::testing::internal::CaptureStdout();
  const MakespanSolution s = solve(rows({{3, 3, 2, 2, 2}, {3, 3, 2, 2, 2}}));
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(s.status, MakespanStatus::kOptimal);
}

// Tests that malformed input throws std::invalid_argument saying what was expected.
TEST(MinimiseMakespanTest, RejectsMalformedInput) {
  auto message = [](const std::function<void()>& f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_THAT(message([] { minimiseMakespan(0, 0, {}); }), HasSubstr("at least one worker"));
  EXPECT_THAT(message([] { minimiseMakespan(2, 2, {1, 2, 3}); }), HasSubstr("expected 4 durations"));
  EXPECT_THAT(message([] { minimiseMakespan(1, 2, {1, -1}); }), HasSubstr("worker 0, task 1 is -1"));
  EXPECT_THAT(message([] { minimiseMakespan(1, 1, {std::numeric_limits<double>::infinity()}); }),
              HasSubstr("expected a finite number >= 0"));
  EXPECT_THAT(message([] { minimiseMakespan(1, 1, {1}, MakespanOptions{0}); }), HasSubstr("time limit is 0"));
}

}  // namespace
}  // namespace workcell::alloc
