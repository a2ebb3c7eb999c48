#include "workcell/alloc/problem.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "workcell/alloc/solver.hpp"

namespace workcell::alloc {
namespace {

using ::testing::HasSubstr;

template <typename Exception, typename F>
std::string messageOf(F&& f) {
  try {
    f();
  } catch (const Exception& e) {
    return e.what();
  }
  return "<no exception>";
}

// Tests that a new problem has every pair capable, zero costs and no budgets.
TEST(ProblemTest, DefaultsAreCapableAndFree) {
  const Problem p(2, 3);
  EXPECT_EQ(p.workers(), 2);
  EXPECT_EQ(p.tasks(), 3);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(p.availabilityCost(i), 0.0);
    for (int j = 0; j < 3; ++j) {
      EXPECT_TRUE(p.capable(i, j));
      EXPECT_EQ(p.cost(i, j), 0.0);
    }
  }
  EXPECT_TRUE(p.budgets().empty());
  EXPECT_EQ(p.maxCapableCost(), 0.0);
}

// Tests that costs, capability and availability costs are stored per pair and per worker.
TEST(ProblemTest, StoresValues) {
  Problem p(2, 2);
  p.setCost(0, 1, 4.5);
  p.setCost(1, 0, 7.0);
  p.setCapable(1, 1, false);
  p.setAvailabilityCost(1, 2.0);
  EXPECT_EQ(p.cost(0, 1), 4.5);
  EXPECT_EQ(p.cost(1, 0), 7.0);
  EXPECT_FALSE(p.capable(1, 1));
  EXPECT_TRUE(p.capable(0, 1));
  EXPECT_EQ(p.availabilityCost(1), 2.0);
  EXPECT_EQ(p.pairCost(1, 0), 9.0);
}

// Tests that maxCapableCost ignores incapable pairs and availability costs.
TEST(ProblemTest, MaxCapableCostSkipsIncapablePairs) {
  Problem p(2, 2);
  p.setCost(0, 0, 3.0);
  p.setCost(1, 1, 100.0);
  p.setCapable(1, 1, false);
  p.setAvailabilityCost(0, 50.0);
  EXPECT_EQ(p.maxCapableCost(), 3.0);
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) p.setCapable(i, j, false);
  }
  EXPECT_EQ(p.maxCapableCost(), 0.0);
}

// Tests that negative and non-finite costs are rejected with a message naming the pair.
TEST(ProblemTest, RejectsBadCosts) {
  Problem p(2, 2);
  EXPECT_THAT(messageOf<std::invalid_argument>([&] { p.setCost(1, 0, -1.0); }),
              HasSubstr("cost of worker 1 for task 0 must be finite and >= 0"));
  EXPECT_THROW(p.setCost(0, 0, std::numeric_limits<double>::infinity()), std::invalid_argument);
  EXPECT_THROW(p.setCost(0, 0, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  EXPECT_THAT(messageOf<std::invalid_argument>([&] { p.setAvailabilityCost(0, -0.5); }),
              HasSubstr("availability cost of worker 0"));
  EXPECT_THROW(Problem(-1, 2), std::invalid_argument);
}

// Tests that out-of-range indices throw std::out_of_range.
TEST(ProblemTest, ChecksIndices) {
  Problem p(2, 3);
  EXPECT_THAT(messageOf<std::out_of_range>([&] { p.setCost(2, 0, 1.0); }), HasSubstr("pair (2, 0) out of range"));
  EXPECT_THROW((void)p.cost(0, 3), std::out_of_range);
  EXPECT_THROW(p.setCapable(-1, 0, true), std::out_of_range);
  EXPECT_THROW((void)p.availabilityCost(2), std::out_of_range);
}

// Tests that budgets must have 0 or N*L finite usage entries and a finite limit.
TEST(ProblemTest, ValidatesBudgets) {
  Problem p(2, 3);
  p.addBudget({"energy", 5.0, {}});
  p.addBudget({"time", 5.0, {1, 2, 3, 4, 5, 6}});
  EXPECT_EQ(p.budgets().size(), 2U);
  EXPECT_EQ(p.budgets()[1].name, "time");
  EXPECT_THAT(messageOf<std::invalid_argument>([&] { p.addBudget({"short", 1.0, {1, 2}}); }),
              HasSubstr("budget 'short' has 2 usage entries, expected 0 or N*L = 6"));
  EXPECT_THROW(p.addBudget({"x", std::numeric_limits<double>::infinity(), {}}), std::invalid_argument);
  EXPECT_THROW(p.addBudget({"y", 1.0, {1, 2, 3, 4, 5, std::numeric_limits<double>::quiet_NaN()}}),
               std::invalid_argument);
  EXPECT_EQ(p.budgets().size(), 2U);
}

// Tests that solver choices parse and print back, and that unknown names are rejected.
TEST(SolverChoiceTest, ParsesNames) {
  EXPECT_EQ(parseSolverChoice("auto"), SolverChoice::kAuto);
  EXPECT_EQ(parseSolverChoice("glpk"), SolverChoice::kGlpk);
  EXPECT_EQ(parseSolverChoice("lsap"), SolverChoice::kLsap);
  EXPECT_EQ(parseSolverChoice("cplex"), std::nullopt);
  EXPECT_EQ(parseSolverChoice("GLPK"), std::nullopt);
  for (const auto choice : {SolverChoice::kAuto, SolverChoice::kGlpk, SolverChoice::kLsap}) {
    EXPECT_EQ(parseSolverChoice(toString(choice)), choice);
  }
  EXPECT_EQ(toString(SolveStatus::kPartial), "partial");
}

// Tests that auto resolves to lsap without budgets and to glpk with them.
TEST(SolverChoiceTest, AutoDependsOnBudgets) {
  Problem p(2, 2);
  EXPECT_EQ(resolveSolverChoice(SolverChoice::kAuto, p), SolverChoice::kLsap);
  EXPECT_EQ(resolveSolverChoice(SolverChoice::kGlpk, p), SolverChoice::kGlpk);
  p.addBudget({"b", 1.0, {}});
  EXPECT_EQ(resolveSolverChoice(SolverChoice::kAuto, p), SolverChoice::kGlpk);
  EXPECT_EQ(resolveSolverChoice(SolverChoice::kLsap, p), SolverChoice::kLsap);
  EXPECT_EQ(LsapSolver().name(), "lsap");
  EXPECT_EQ(GlpkSolver().name(), "glpk");
}

}  // namespace
}  // namespace workcell::alloc

namespace workcell::alloc {
namespace {

TEST(ProblemTest, SetTaskFillsAColumnAsTheSingleSettersWould) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Problem bulk(3, 2);
  Problem single(3, 2);
  const double cost[] = {4.0, nan, 7.5};
  const double duration[] = {nan, 2.0, 9.0};
  bulk.setTask(1, cost, duration);
  single.setCost(0, 1, 4.0);
  single.setCapable(1, 1, false);
  single.setCost(2, 1, 7.5);
  single.setDuration(2, 1, 9.0);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 2; ++j) {
      EXPECT_EQ(bulk.capable(i, j), single.capable(i, j)) << i << "," << j;
      EXPECT_EQ(bulk.cost(i, j), single.cost(i, j)) << i << "," << j;
      EXPECT_EQ(bulk.duration(i, j), single.duration(i, j)) << i << "," << j;
    }
  }
  // worker 0 has a NaN duration, which means none: its duration is its cost
  EXPECT_EQ(bulk.duration(0, 1), 4.0);
  EXPECT_GE(bulk.pairCostBound(), 7.5);
  bulk.setTask(0, cost, nullptr);
  EXPECT_EQ(bulk.duration(2, 0), 7.5);
}

TEST(ProblemTest, SetTaskRefusesBadValuesAndTasks) {
  Problem p(2, 1);
  const double negative[] = {1.0, -1.0};
  const double infinite[] = {std::numeric_limits<double>::infinity(), 1.0};
  const double fine[] = {1.0, 2.0};
  const double badDuration[] = {-3.0, 1.0};
  EXPECT_THROW(p.setTask(0, negative, nullptr), std::invalid_argument);
  EXPECT_THROW(p.setTask(0, infinite, nullptr), std::invalid_argument);
  EXPECT_THROW(p.setTask(0, fine, badDuration), std::invalid_argument);
  EXPECT_THROW(p.setTask(1, fine, nullptr), std::out_of_range);
  EXPECT_THROW(p.setTask(-1, fine, nullptr), std::out_of_range);
  const double minusInfinity[] = {-std::numeric_limits<double>::infinity(), 1.0};
  EXPECT_THROW(p.setTask(0, minusInfinity, nullptr), std::invalid_argument);
  EXPECT_THROW(p.setTask(0, fine, minusInfinity), std::invalid_argument);
}

// Tests that setTask reads a duration only where the pair is capable, as the single setters would never
// see the others, and that a NaN duration leaves the one set before.
TEST(ProblemTest, SetTaskIgnoresTheDurationsOfIncapablePairs) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Problem p(3, 1);
  const double first[] = {2.0, 3.0, 4.0};
  const double firstDuration[] = {20.0, 30.0, 40.0};
  p.setTask(0, first, firstDuration);
  const double cost[] = {5.0, nan, 6.0};
  const double duration[] = {nan, -1.0, 60.0};  // -1 belongs to an incapable pair: never read
  EXPECT_NO_THROW(p.setTask(0, cost, duration));
  EXPECT_FALSE(p.capable(1, 0));
  EXPECT_EQ(p.cost(0, 0), 5.0);
  EXPECT_EQ(p.duration(0, 0), 20.0);  // NaN: the duration set before stays
  EXPECT_EQ(p.duration(2, 0), 60.0);
  EXPECT_GE(p.pairCostBound(), 6.0);
}

}  // namespace
}  // namespace workcell::alloc
