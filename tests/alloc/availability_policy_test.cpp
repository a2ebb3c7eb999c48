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

// Tests that the factory knows exactly the three documented names.
TEST(AvailabilityPolicyTest, FactoryNames) {
  EXPECT_THAT(availabilityPolicyNames(), ElementsAre("none", "binary", "remaining"));
  for (const auto& name : availabilityPolicyNames()) EXPECT_EQ(policy(name)->name(), name);
  EXPECT_EQ(makeAvailabilityPolicy("remaining_time"), nullptr);
  EXPECT_EQ(makeAvailabilityPolicy(""), nullptr);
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
