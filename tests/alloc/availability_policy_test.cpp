#include "workcell/alloc/availability_policy.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

#include "workcell/alloc/solver.hpp"

namespace workcell::alloc {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

std::unique_ptr<AvailabilityPolicy> policy(std::string_view name) {
  auto p = makeAvailabilityPolicy(name);
  EXPECT_NE(p, nullptr) << name;
  return p;
}

WorkerAvailability busy(double elapsed, double nominal) { return {false, elapsed, nominal}; }

// one task; worker 0 busy and cheap (10), worker 1 free and slow (30)
Problem busyCheapVersusFreeSlow() {
  Problem p(2, 1);
  p.setCost(0, 0, 10.0);
  p.setCost(1, 0, 30.0);
  return p;
}

// Tests that the factory knows exactly the five documented names.
TEST(AvailabilityPolicyTest, FactoryNames) {
  EXPECT_THAT(availabilityPolicyNames(), ElementsAre("none", "binary", "remaining", "wait", "greedy"));
  for (const auto& name : availabilityPolicyNames()) EXPECT_EQ(policy(name)->name(), name);
  EXPECT_EQ(makeAvailabilityPolicy("remaining_time"), nullptr);
  EXPECT_EQ(makeAvailabilityPolicy(""), nullptr);
}

// Tests that only greedy reads the problem's durations (a caller leaves them out for the others) and
// only greedy does without the MILP.
TEST(AvailabilityPolicyTest, OnlyGreedyReadsDurations) {
  for (const auto& name : availabilityPolicyNames()) {
    EXPECT_EQ(policy(name)->readsDurations(), name == "greedy") << name;
    EXPECT_EQ(policy(name)->solvesMilp(), name != "greedy") << name;
  }
}

// Tests that none sets every g to 0, overwriting earlier values, busy or not.
TEST(AvailabilityPolicyTest, NoneIsZero) {
  Problem p = busyCheapVersusFreeSlow();
  p.setAvailabilityCost(0, 7.0);
  policy("none")->apply(p, {busy(1.0, 10.0), {}});
  EXPECT_EQ(p.availabilityCost(0), 0.0);
  EXPECT_EQ(p.availabilityCost(1), 0.0);
}

// Tests that none picks the cheapest worker regardless of availability.
TEST(AvailabilityPolicyTest, NonePicksCheapestEvenIfBusy) {
  Problem p = busyCheapVersusFreeSlow();
  policy("none")->apply(p, {busy(0.0, 10.0), {}});
  EXPECT_THAT(solveWith(SolverChoice::kAuto, p).worker_of_task, ElementsAre(0));
}

// Tests the binary costs: 0 when available, 2 * max capable cost when busy (incapable pairs ignored).
TEST(AvailabilityPolicyTest, BinaryValues) {
  Problem p(3, 2);
  p.setCost(0, 0, 10.0);
  p.setCost(1, 1, 30.0);
  p.setCost(2, 0, 500.0);
  p.setCapable(2, 0, false);
  policy("binary")->apply(p, {busy(5.0, 10.0), {}, busy(0.0, 0.0)});
  EXPECT_EQ(p.availabilityCost(0), 60.0);
  EXPECT_EQ(p.availabilityCost(1), 0.0);
  EXPECT_EQ(p.availabilityCost(2), 60.0);
  // all costs 0: b = 1 so busy still loses
  Problem q(2, 1);
  policy("binary")->apply(q, {busy(0.0, 1.0), {}});
  EXPECT_EQ(q.availabilityCost(0), 1.0);
  EXPECT_THAT(solveWith(SolverChoice::kAuto, q).worker_of_task, ElementsAre(1));
}

// Tests that binary gives the task to the available worker even when the busy one is much cheaper.
TEST(AvailabilityPolicyTest, BinaryPrefersAvailable) {
  Problem p = busyCheapVersusFreeSlow();
  p.setCost(0, 0, 1.0);
  policy("binary")->apply(p, {busy(9.9, 10.0), {}});
  for (const auto choice : {SolverChoice::kLsap, SolverChoice::kGlpk}) {
    const Solution s = solveWith(choice, p);
    EXPECT_THAT(s.worker_of_task, ElementsAre(1));
    EXPECT_DOUBLE_EQ(s.objective, 30.0);
  }
}

// Tests the exact remaining-time costs a (T - t) / T, a = max capable cost, with clamping.
TEST(AvailabilityPolicyTest, RemainingValues) {
  Problem p(6, 1);
  for (int i = 0; i < 6; ++i) p.setCost(i, 0, 10.0 * (i + 1));  // a = 60
  policy("remaining")
      ->apply(p, {busy(9.0, 10.0), busy(1.0, 10.0), {}, busy(12.0, 10.0), busy(-5.0, 10.0), busy(3.0, 0.0)});
  EXPECT_DOUBLE_EQ(p.availabilityCost(0), 60.0 * 0.1);
  EXPECT_DOUBLE_EQ(p.availabilityCost(1), 60.0 * 0.9);
  EXPECT_EQ(p.availabilityCost(2), 0.0);
  EXPECT_EQ(p.availabilityCost(3), 0.0);   // overrun clamps to 0
  EXPECT_EQ(p.availabilityCost(4), 60.0);  // ratio above 1 clamps to 1
  EXPECT_EQ(p.availabilityCost(5), 0.0);   // T <= 0 counts as ratio 0
  Problem q(1, 1);
  q.setCost(0, 0, 5.0);
  policy("remaining")->apply(q, {busy(std::numeric_limits<double>::quiet_NaN(), 10.0)});
  EXPECT_EQ(q.availabilityCost(0), 0.0);
}

// Tests that remaining waits for a cheap busy worker who is nearly done (10 + 30 * 0.1 < 30).
TEST(AvailabilityPolicyTest, RemainingWaitsWhenNearlyDone) {
  Problem p = busyCheapVersusFreeSlow();
  policy("remaining")->apply(p, {busy(9.0, 10.0), {}});
  EXPECT_DOUBLE_EQ(p.availabilityCost(0), 3.0);
  for (const auto choice : {SolverChoice::kLsap, SolverChoice::kGlpk}) {
    const Solution s = solveWith(choice, p);
    EXPECT_THAT(s.worker_of_task, ElementsAre(0));
    EXPECT_DOUBLE_EQ(s.objective, 13.0);
  }
}

// Tests that remaining picks the free worker when the busy one has just started (10 + 30 * 0.9 > 30).
TEST(AvailabilityPolicyTest, RemainingPicksFreeWhenJustStarted) {
  Problem p = busyCheapVersusFreeSlow();
  policy("remaining")->apply(p, {busy(1.0, 10.0), {}});
  EXPECT_DOUBLE_EQ(p.availabilityCost(0), 27.0);
  for (const auto choice : {SolverChoice::kLsap, SolverChoice::kGlpk}) {
    const Solution s = solveWith(choice, p);
    EXPECT_THAT(s.worker_of_task, ElementsAre(1));
    EXPECT_DOUBLE_EQ(s.objective, 30.0);
  }
}

// Tests the wait costs: the nominal time left, times the cost per second of the task at hand; free and
// overrun workers cost nothing, and bad inputs count as no known wait.
TEST(AvailabilityPolicyTest, WaitValues) {
  Problem p(5, 1);
  for (int i = 0; i < 5; ++i) p.setCost(i, 0, 10.0 * (i + 1));
  WorkerAvailability priced = busy(4.0, 10.0);
  priced.cost_per_second = 2.5;  // cost is not time: 2.5 cost units per second of the current task
  policy("wait")->apply(p, {busy(4.0, 10.0), priced, {}, busy(12.0, 10.0),
                            busy(std::numeric_limits<double>::quiet_NaN(), 10.0)});
  EXPECT_DOUBLE_EQ(p.availabilityCost(0), 6.0);
  EXPECT_DOUBLE_EQ(p.availabilityCost(1), 15.0);
  EXPECT_EQ(p.availabilityCost(2), 0.0);
  EXPECT_EQ(p.availabilityCost(3), 0.0);
  EXPECT_EQ(p.availabilityCost(4), 0.0);
}

// Tests the case the issue names: a 6 s wait for a worker who needs 10 s beats a free worker who needs 30 s
// under wait (16 < 30), where remaining prices the same wait as 60 * 0.6 = 36 and hands the task away.
TEST(AvailabilityPolicyTest, WaitPricesTheWaitAtWhatItCosts) {
  Problem p(3, 2);
  p.setCost(0, 0, 10.0);
  p.setCost(1, 0, 30.0);
  p.setCost(2, 0, 60.0);
  p.setCapable(0, 1, false);
  p.setCapable(1, 1, false);
  p.setCost(2, 1, 60.0);  // a = 60, and worker 2 is kept busy by task 1
  for (const char* name : {"wait", "remaining"}) {
    Problem q = p;
    const Solution s = policy(name)->allocate(q, {busy(4.0, 10.0), {}, {}}, SolverChoice::kAuto);
    EXPECT_EQ(s.worker_of_task[0], std::string(name) == "wait" ? 0 : 1) << name;
  }
}

// Tests greedy: longest task first, each to the worker that finishes it first given who is busy until
// when, queueing several tasks on one worker in start order; it sets no availability cost, solves no MILP.
TEST(AvailabilityPolicyTest, GreedyEarliestFinishTime) {
  // worker 0 is fast but busy for 5 more seconds, worker 1 is free and slow
  Problem p(2, 3);
  const double d0[] = {4, 8, 2}, d1[] = {9, 20, 3};
  for (int j = 0; j < 3; ++j) {
    p.setCost(0, j, d0[j]);
    p.setCost(1, j, d1[j]);
  }
  auto greedy = policy("greedy");
  EXPECT_FALSE(greedy->solvesMilp());
  const Solution s = greedy->allocate(p, {busy(5.0, 10.0), {}}, SolverChoice::kAuto);
  // task 1 (shortest 8): w0 ends 5+8=13, w1 ends 20 -> w0 (ready 13)
  // task 0 (shortest 4): w0 ends 17, w1 ends 9 -> w1 (ready 9)
  // task 2 (shortest 2): w0 ends 15, w1 ends 12 -> w1
  EXPECT_THAT(s.worker_of_task, ElementsAre(1, 0, 1));
  EXPECT_THAT(s.start_order, ElementsAre(1, 0, 2));
  EXPECT_EQ(s.status, SolveStatus::kOptimal);
  EXPECT_EQ(p.availabilityCost(0), 0.0);
  // durations, when set apart from the costs, are what greedy plans with
  Problem q(2, 1);
  q.setCost(0, 0, 1.0);
  q.setCost(1, 0, 100.0);
  q.setDuration(0, 0, 50.0);
  q.setDuration(1, 0, 10.0);
  EXPECT_THAT(greedy->allocate(q, {{}, {}}, SolverChoice::kAuto).worker_of_task, ElementsAre(1));
  // a task nobody can do is reported, the others still placed
  Problem r(1, 2);
  r.setCapable(0, 1, false);
  const Solution u = greedy->allocate(r, {{}}, SolverChoice::kAuto);
  EXPECT_THAT(u.uncoverable_tasks, ElementsAre(1));
  EXPECT_THAT(u.worker_of_task, ElementsAre(0, -1));
}

// Tests that greedy keeps within the budgets, and reports a task that fits no worker within them.
TEST(AvailabilityPolicyTest, GreedyRespectsBudgets) {
  Problem p(2, 2);
  p.setCost(0, 0, 1.0);
  p.setCost(1, 0, 2.0);
  p.setCost(0, 1, 1.0);
  p.setCost(1, 1, 2.0);
  Budget energy;
  energy.name = "energy";
  energy.limit = 5;
  energy.usage = {4, 4, 1, 1};  // worker 0 uses 4 per task, worker 1 uses 1
  p.addBudget(energy);
  const Solution s = policy("greedy")->allocate(p, {{}, {}}, SolverChoice::kAuto);
  EXPECT_EQ(s.status, SolveStatus::kOptimal);
  double used = 0;
  for (int j = 0; j < 2; ++j) used += energy.usage[static_cast<std::size_t>(s.worker_of_task[j]) * 2 + j];
  EXPECT_LE(used, 5.0);
  Problem q = p;
  Budget tight = energy;
  tight.name = "tight";
  tight.limit = 1;
  q.addBudget(tight);
  const Solution t = policy("greedy")->allocate(q, {{}, {}}, SolverChoice::kAuto);
  EXPECT_EQ(t.status, SolveStatus::kInfeasible);
  EXPECT_THAT(t.message, HasSubstr("within the budgets"));
}

// Tests that a policy refuses a worker list of the wrong length and says why.
TEST(AvailabilityPolicyTest, RejectsWrongWorkerCount) {
  Problem p(2, 1);
  for (const auto& name : availabilityPolicyNames()) {
    try {
      policy(name)->apply(p, {{}});
      ADD_FAILURE() << name << " accepted one availability for two workers";
    } catch (const std::invalid_argument& e) {
      EXPECT_THAT(e.what(), HasSubstr("got 1 worker availabilities for a problem with 2 workers"));
    }
  }
}

}  // namespace
}  // namespace workcell::alloc
