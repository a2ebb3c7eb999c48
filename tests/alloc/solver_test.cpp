#include "workcell/alloc/solver.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "canonical.hpp"
#include "workcell/alloc/problem.hpp"

namespace workcell::alloc {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

constexpr double kObjectiveTolerance = 1e-6;

/// What brute force found: feasible or not, and the canonical best.
struct Reference {
  bool feasible = false;
  int cardinality = 0;
  double objective = 0;
  std::vector<int> workerOfTask;
};

bool withinBudgets(const Problem& p, const std::vector<int>& wot) {
  for (const Budget& b : p.budgets()) {
    double used = 0;
    for (int j = 0; j < p.tasks(); ++j) {
      const int i = wot[static_cast<std::size_t>(j)];
      if (i >= 0 && !b.usage.empty()) used += b.usage[static_cast<std::size_t>(i * p.tasks() + j)];
    }
    if (used > b.limit + 1e-9) return false;
  }
  return true;
}

// Calls f(wot, cardinality, objective) for every partial injective map of capable pairs, in the
// tie rule's lexicographic order (workers ascending, unassigned last).
void enumerateAssignments(const Problem& p, const std::function<void(const std::vector<int>&, int, double)>& f) {
  std::vector<int> wot(static_cast<std::size_t>(p.tasks()), -1);
  std::vector<bool> used(static_cast<std::size_t>(p.workers()), false);
  std::function<void(int, int, double)> rec = [&](int j, int card, double obj) {
    if (j == p.tasks()) {
      f(wot, card, obj);
      return;
    }
    for (int i = 0; i < p.workers(); ++i) {
      if (used[static_cast<std::size_t>(i)] || !p.capable(i, j)) continue;
      used[static_cast<std::size_t>(i)] = true;
      wot[static_cast<std::size_t>(j)] = i;
      rec(j + 1, card + 1, obj + p.cost(i, j) + p.availabilityCost(i));
      used[static_cast<std::size_t>(i)] = false;
    }
    wot[static_cast<std::size_t>(j)] = -1;
    rec(j + 1, card, obj);
  };
  rec(0, 0, 0.0);
}

// max cardinality K over capable maps; then, among budget-feasible maps of cardinality K, the
// min objective and the lexicographically first map reaching it
Reference bruteForce(const Problem& p) {
  int maxCard = 0;
  enumerateAssignments(p, [&](const std::vector<int>&, int card, double) { maxCard = std::max(maxCard, card); });
  Reference ref;
  ref.cardinality = maxCard;
  enumerateAssignments(p, [&](const std::vector<int>& wot, int card, double obj) {
    if (card != maxCard || !withinBudgets(p, wot)) return;
    if (!ref.feasible || obj < ref.objective - 1e-9) {
      ref.feasible = true;
      ref.objective = obj;
      ref.workerOfTask = wot;
    }
  });
  return ref;
}

/// Shape of a random instance.
struct InstanceSpec {
  int workers = 1;
  int tasks = 1;
  bool integerCosts = false;  // costs in 0..3, g in 0..2: many ties
};

Problem randomProblem(std::mt19937_64& rng, const InstanceSpec& spec) {
  Problem p(spec.workers, spec.tasks);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> small(0, 3);
  const double forbidden = std::vector<double>{0.0, 0.1, 0.3, 0.6}[std::uniform_int_distribution<int>(0, 3)(rng)];
  for (int i = 0; i < spec.workers; ++i) {
    for (int j = 0; j < spec.tasks; ++j) {
      p.setCost(i, j, spec.integerCosts ? small(rng) : 100.0 * unit(rng));
      if (unit(rng) < forbidden) p.setCapable(i, j, false);
    }
  }
  // sometimes a worker or a task that nobody can pair with at all
  if (unit(rng) < 0.2) {
    const int i = std::uniform_int_distribution<int>(0, spec.workers - 1)(rng);
    for (int j = 0; j < spec.tasks; ++j) p.setCapable(i, j, false);
  }
  if (unit(rng) < 0.2) {
    const int j = std::uniform_int_distribution<int>(0, spec.tasks - 1)(rng);
    for (int i = 0; i < spec.workers; ++i) p.setCapable(i, j, false);
  }
  if (unit(rng) < 0.6) {
    for (int i = 0; i < spec.workers; ++i) {
      if (unit(rng) < 0.5) p.setAvailabilityCost(i, spec.integerCosts ? small(rng) % 3 : 50.0 * unit(rng));
    }
  }
  return p;
}

// the structural promises every solution of a problem without budgets keeps
void expectValid(const Problem& p, const Solution& s) {
  ASSERT_EQ(s.worker_of_task.size(), static_cast<std::size_t>(p.tasks()));
  std::vector<bool> used(static_cast<std::size_t>(p.workers()), false);
  double objective = 0;
  int card = 0;
  for (int j = 0; j < p.tasks(); ++j) {
    const int i = s.worker_of_task[static_cast<std::size_t>(j)];
    if (i < 0) continue;
    ASSERT_LT(i, p.workers());
    EXPECT_TRUE(p.capable(i, j)) << "incapable pair (" << i << ", " << j << ") chosen";
    EXPECT_FALSE(used[static_cast<std::size_t>(i)]) << "worker " << i << " used twice";
    used[static_cast<std::size_t>(i)] = true;
    objective += p.cost(i, j) + p.availabilityCost(i);
    ++card;
  }
  EXPECT_NEAR(s.objective, objective, 1e-9 * std::max(1.0, objective));
  EXPECT_EQ(s.uncoverable_tasks, detail::uncoverableTasks(p));
  EXPECT_EQ(card, detail::maxMatchingSize(p));
  EXPECT_EQ(s.status, card == std::min(p.workers(), p.tasks()) ? SolveStatus::kOptimal : SolveStatus::kPartial);
}

// Tests that lsap and glpk agree exactly (objective, vector, status) on 1200 seeded random
// instances from 1x1 to 30x30, and equal brute force on every instance up to 5x5.
TEST(SolverAgreementTest, RandomInstancesAgreeAndMatchBruteForce) {
  std::mt19937_64 rng(20240611);
  const LsapSolver lsap;
  const GlpkSolver glpk;
  int bruteForced = 0;
  int partial = 0;
  int transposed = 0;
  for (int trial = 0; trial < 1200; ++trial) {
    InstanceSpec spec;
    const bool small = trial % 2 == 0;
    std::uniform_int_distribution<int> size(1, small ? 5 : 30);
    spec.workers = size(rng);
    spec.tasks = size(rng);
    spec.integerCosts = trial % 3 != 0;
    const Problem p = randomProblem(rng, spec);
    SCOPED_TRACE("trial " + std::to_string(trial) + ": " + std::to_string(spec.workers) + "x" +
                 std::to_string(spec.tasks) + (spec.integerCosts ? " integer" : " real"));

    const Solution a = lsap.solve(p);
    const Solution b = glpk.solve(p);
    expectValid(p, a);
    expectValid(p, b);
    EXPECT_EQ(a.status, b.status);
    EXPECT_NEAR(a.objective, b.objective, kObjectiveTolerance);
    EXPECT_EQ(a.worker_of_task, b.worker_of_task);
    if (a.status == SolveStatus::kPartial) ++partial;
    if (spec.workers > spec.tasks) ++transposed;

    if (spec.workers <= 5 && spec.tasks <= 5) {
      const Reference ref = bruteForce(p);
      ASSERT_TRUE(ref.feasible);
      EXPECT_NEAR(a.objective, ref.objective, kObjectiveTolerance);
      EXPECT_EQ(a.worker_of_task, ref.workerOfTask);
      ++bruteForced;
    }
    if (HasFailure()) break;  // one trace is enough to debug
  }
  EXPECT_GE(bruteForced, 600);
  EXPECT_GT(partial, 50);
  EXPECT_GT(transposed, 300);
}

// Tests that max cardinality comes before cost: two workers able to do only task 0, at costs 10 and 1,
// give it to the cost-1 worker (a row-by-row Hungarian that skips a stuck row would pick 10).
TEST(SolverSemanticsTest, MaxCardinalityThenMinCostPitfall) {
  Problem p(2, 2);
  p.setCost(0, 0, 10.0);
  p.setCost(1, 0, 1.0);
  p.setCapable(0, 1, false);
  p.setCapable(1, 1, false);
  for (const auto choice : {SolverChoice::kLsap, SolverChoice::kGlpk}) {
    const Solution s = solveWith(choice, p);
    EXPECT_EQ(s.status, SolveStatus::kPartial) << toString(choice);
    EXPECT_THAT(s.worker_of_task, ElementsAre(1, -1)) << toString(choice);
    EXPECT_DOUBLE_EQ(s.objective, 1.0) << toString(choice);
    EXPECT_THAT(s.uncoverable_tasks, ElementsAre(1));
    EXPECT_THAT(s.message, HasSubstr("tasks with no capable worker: 1"));
  }
}

// Tests the pitfall in a larger form: the cheap row comes last and the matching must reroute through others.
TEST(SolverSemanticsTest, MaxCardinalityThenMinCostWithRerouting) {
  // workers 0,1,2; tasks 0,1; worker 0 only task 0 (cost 9), worker 1 both (cost 5, 5), worker 2 only task 1 (cost 1)
  Problem p(3, 2);
  p.setCost(0, 0, 9.0);
  p.setCapable(0, 1, false);
  p.setCost(1, 0, 5.0);
  p.setCost(1, 1, 5.0);
  p.setCapable(2, 0, false);
  p.setCost(2, 1, 1.0);
  for (const auto choice : {SolverChoice::kLsap, SolverChoice::kGlpk}) {
    const Solution s = solveWith(choice, p);
    EXPECT_EQ(s.status, SolveStatus::kOptimal);
    EXPECT_THAT(s.worker_of_task, ElementsAre(1, 2)) << toString(choice);
    EXPECT_DOUBLE_EQ(s.objective, 6.0);
  }
}

// Tests that capability can cap the cardinality without any uncoverable task (too few distinct workers).
TEST(SolverSemanticsTest, PartialWithoutUncoverableTask) {
  Problem p(2, 2);
  p.setCapable(1, 0, false);
  p.setCapable(1, 1, false);
  p.setCost(0, 0, 4.0);
  p.setCost(0, 1, 2.0);
  for (const auto choice : {SolverChoice::kLsap, SolverChoice::kGlpk}) {
    const Solution s = solveWith(choice, p);
    EXPECT_EQ(s.status, SolveStatus::kPartial);
    EXPECT_THAT(s.worker_of_task, ElementsAre(-1, 0));
    EXPECT_TRUE(s.uncoverable_tasks.empty());
    EXPECT_THAT(s.message, HasSubstr("capability allows only 1 of min(L, N) = 2 assignments"));
  }
}

// Tests that an uncoverable task is listed, stays unassigned and never gets an incapable worker,
// even when that worker would be free and cheap.
TEST(SolverSemanticsTest, UncoverableTaskIsListedAndForbiddenPairsNeverChosen) {
  Problem p(3, 3);
  for (int i = 0; i < 3; ++i) {
    p.setCapable(i, 1, false);
    for (int j = 0; j < 3; ++j) {
      if (j != 1) p.setCost(i, j, 10.0 + i + j);
    }
  }
  p.setCapable(0, 0, false);
  for (const auto choice : {SolverChoice::kLsap, SolverChoice::kGlpk}) {
    const Solution s = solveWith(choice, p);
    EXPECT_EQ(s.status, SolveStatus::kPartial);
    EXPECT_THAT(s.uncoverable_tasks, ElementsAre(1));
    EXPECT_EQ(s.worker_of_task[1], -1);
    EXPECT_NE(s.worker_of_task[0], 0);
    EXPECT_THAT(s.worker_of_task, ElementsAre(1, -1, 0));
  }
  // listed even when the status is optimal: 1 worker, 2 tasks, one of them uncoverable
  Problem q(1, 2);
  q.setCapable(0, 1, false);
  const Solution s = solveWith(SolverChoice::kAuto, q);
  EXPECT_EQ(s.status, SolveStatus::kOptimal);
  EXPECT_THAT(s.uncoverable_tasks, ElementsAre(1));
  EXPECT_THAT(s.worker_of_task, ElementsAre(0, -1));
  EXPECT_TRUE(s.message.empty());
}

// Tests the tie rule on all-equal costs: square, more tasks than workers, more workers than tasks.
TEST(SolverSemanticsTest, TieRuleOnEqualCosts) {
  for (const auto choice : {SolverChoice::kLsap, SolverChoice::kGlpk}) {
    EXPECT_THAT(solveWith(choice, Problem(3, 3)).worker_of_task, ElementsAre(0, 1, 2));
    EXPECT_THAT(solveWith(choice, Problem(2, 4)).worker_of_task, ElementsAre(0, 1, -1, -1));
    EXPECT_THAT(solveWith(choice, Problem(4, 2)).worker_of_task, ElementsAre(0, 1));
  }
}

// Tests ties that need the source and sink arcs: an idle worker swapped in, a task swapped out.
TEST(SolverSemanticsTest, TieRuleThroughSourceAndSink) {
  // three workers, two tasks: task 0 costs 1 for everyone, task 1 costs 1 for worker 0 only, 5 otherwise
  Problem p(3, 2);
  for (int i = 0; i < 3; ++i) {
    p.setCost(i, 0, 1.0);
    p.setCost(i, 1, i == 0 ? 1.0 : 5.0);
  }
  // two tasks, one worker: both cost 2, so task 0 gets it (-1 ranks last)
  Problem q(1, 2);
  q.setCost(0, 0, 2.0);
  q.setCost(0, 1, 2.0);
  for (const auto choice : {SolverChoice::kLsap, SolverChoice::kGlpk}) {
    EXPECT_THAT(solveWith(choice, p).worker_of_task, ElementsAre(1, 0)) << toString(choice);
    EXPECT_THAT(solveWith(choice, q).worker_of_task, ElementsAre(0, -1)) << toString(choice);
  }
}

// Tests empty problems: no workers, no tasks.
TEST(SolverSemanticsTest, EmptyProblems) {
  for (const auto choice : {SolverChoice::kLsap, SolverChoice::kGlpk}) {
    const Solution none = solveWith(choice, Problem(0, 2));
    EXPECT_EQ(none.status, SolveStatus::kOptimal);
    EXPECT_THAT(none.worker_of_task, ElementsAre(-1, -1));
    EXPECT_THAT(none.uncoverable_tasks, ElementsAre(0, 1));
    const Solution empty = solveWith(choice, Problem(3, 0));
    EXPECT_EQ(empty.status, SolveStatus::kOptimal);
    EXPECT_TRUE(empty.worker_of_task.empty());
    EXPECT_EQ(empty.objective, 0.0);
  }
}

// Tests that lsap refuses budgets with a message that says so, directly and through solveWith.
TEST(BudgetTest, LsapRefusesBudgets) {
  Problem p(2, 2);
  p.addBudget({"energy", 10.0, {}});
  try {
    (void)solveWith(SolverChoice::kLsap, p);
    FAIL() << "lsap accepted a problem with budgets";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("budget"));
    EXPECT_THAT(e.what(), HasSubstr("glpk"));
  }
  EXPECT_THROW((void)LsapSolver().solve(p), std::invalid_argument);
}

// Tests that auto uses glpk for budgets: the budget forces a costlier but budget-feasible answer.
TEST(BudgetTest, AutoUsesGlpkForBudgets) {
  Problem p(2, 2);
  p.setCost(0, 0, 1.0);
  p.setCost(0, 1, 10.0);
  p.setCost(1, 0, 10.0);
  p.setCost(1, 1, 1.0);
  EXPECT_THAT(solveWith(SolverChoice::kAuto, p).worker_of_task, ElementsAre(0, 1));
  // the diagonal uses 5 + 5 of a 6 limit; the anti-diagonal 1 + 1
  p.addBudget({"ergonomics", 6.0, {5, 1, 1, 5}});
  const Solution s = solveWith(SolverChoice::kAuto, p);
  EXPECT_EQ(s.status, SolveStatus::kOptimal);
  EXPECT_THAT(s.worker_of_task, ElementsAre(1, 0));
  EXPECT_DOUBLE_EQ(s.objective, 20.0);
  EXPECT_EQ(s.worker_of_task, solveWith(SolverChoice::kGlpk, p).worker_of_task);
}

// Tests that a budget no assignment can meet gives kInfeasible, all -1, objective 0, and names the budget.
TEST(BudgetTest, InfeasibleBudgetIsReported) {
  Problem p(2, 3);
  p.setCapable(0, 2, false);
  p.setCapable(1, 2, false);
  p.addBudget({"fine", 100.0, {}});
  p.addBudget({"energy", 3.0, std::vector<double>(6, 2.0)});  // two assignments need 4
  const Solution s = solveWith(SolverChoice::kGlpk, p);
  EXPECT_EQ(s.status, SolveStatus::kInfeasible);
  EXPECT_THAT(s.worker_of_task, ElementsAre(-1, -1, -1));
  EXPECT_EQ(s.objective, 0.0);
  EXPECT_THAT(s.uncoverable_tasks, ElementsAre(2));
  EXPECT_THAT(s.message, HasSubstr("budgets are infeasible"));
  EXPECT_THAT(s.message, HasSubstr("budget 'energy' admits no assignment of 2 task(s)"));
  EXPECT_THAT(s.message, ::testing::Not(HasSubstr("'fine'")));
}

// Tests that budgets each satisfiable alone but not together are reported as jointly infeasible.
TEST(BudgetTest, JointlyInfeasibleBudgets) {
  // 2 workers, 2 tasks: one budget forbids the diagonal, the other the anti-diagonal
  Problem p(2, 2);
  p.addBudget({"left", 1.0, {1, 0, 0, 1}});
  p.addBudget({"right", 1.0, {0, 1, 1, 0}});
  const Solution s = GlpkSolver().solve(p);
  EXPECT_EQ(s.status, SolveStatus::kInfeasible);
  EXPECT_THAT(s.message, HasSubstr("budget 'left', budget 'right' are jointly infeasible"));
}

// Tests that a budget with no usage and a negative limit makes even the empty assignment infeasible.
TEST(BudgetTest, NegativeLimitWithoutUsage) {
  Problem p(0, 1);
  p.addBudget({"", -1.0, {}});
  const Solution s = GlpkSolver().solve(p);
  EXPECT_EQ(s.status, SolveStatus::kInfeasible);
  EXPECT_THAT(s.message, HasSubstr("budget 0 admits no assignment of 0 task(s)"));
  Problem q(2, 2);
  q.addBudget({"b", -1.0, {}});
  EXPECT_EQ(GlpkSolver().solve(q).status, SolveStatus::kInfeasible);
}

// Tests that glpk with budgets equals brute force with budgets on 400 seeded small instances,
// feasible and infeasible ones, with partial cardinality too.
TEST(BudgetTest, GlpkMatchesBruteForceWithBudgets) {
  std::mt19937_64 rng(777);
  const GlpkSolver glpk;
  int infeasible = 0;
  int binding = 0;
  for (int trial = 0; trial < 400; ++trial) {
    InstanceSpec spec;
    std::uniform_int_distribution<int> size(1, 5);
    spec.workers = size(rng);
    spec.tasks = size(rng);
    spec.integerCosts = false;  // real costs: the optimum is unique, so vectors compare exactly
    Problem p = randomProblem(rng, spec);
    const Reference unconstrained = bruteForce(p);
    const int budgets = std::uniform_int_distribution<int>(1, 2)(rng);
    const int k = std::min(spec.workers, spec.tasks);
    for (int b = 0; b < budgets; ++b) {
      std::vector<double> usage(static_cast<std::size_t>(spec.workers * spec.tasks));
      for (auto& u : usage) u = std::uniform_int_distribution<int>(0, 3)(rng);
      const double limit = std::uniform_int_distribution<int>(0, 3 * k)(rng);
      p.addBudget({std::string("b").append(std::to_string(b)), limit, std::move(usage)});
    }
    SCOPED_TRACE("trial " + std::to_string(trial));
    const Reference ref = bruteForce(p);
    const Solution s = glpk.solve(p);
    EXPECT_EQ(s.uncoverable_tasks, detail::uncoverableTasks(p));
    if (!ref.feasible) {
      ++infeasible;
      EXPECT_EQ(s.status, SolveStatus::kInfeasible);
      EXPECT_EQ(s.objective, 0.0);
      EXPECT_EQ(s.worker_of_task, std::vector<int>(static_cast<std::size_t>(spec.tasks), -1));
      EXPECT_THAT(s.message, HasSubstr("budget"));
    } else {
      if (std::abs(ref.objective - unconstrained.objective) > 1e-9) ++binding;
      EXPECT_EQ(s.status, ref.cardinality == k ? SolveStatus::kOptimal : SolveStatus::kPartial);
      EXPECT_NEAR(s.objective, ref.objective, kObjectiveTolerance);
      EXPECT_EQ(s.worker_of_task, ref.workerOfTask);
      EXPECT_TRUE(withinBudgets(p, s.worker_of_task));
    }
    if (HasFailure()) break;
  }
  EXPECT_GT(infeasible, 30);
  EXPECT_GT(binding, 30);
}

// Tests that canonicalise turns every optimal assignment of tie-heavy instances into the same
// brute-force canonical one, using its own Bellman-Ford potentials.
TEST(CanonicalTest, EveryOptimalAssignmentMapsToTheCanonicalOne) {
  std::mt19937_64 rng(99);
  int inputs = 0;
  for (int trial = 0; trial < 600; ++trial) {
    InstanceSpec spec;
    std::uniform_int_distribution<int> size(1, 5);
    spec.workers = size(rng);
    spec.tasks = size(rng);
    spec.integerCosts = true;
    const Problem p = randomProblem(rng, spec);
    const Reference ref = bruteForce(p);
    SCOPED_TRACE("trial " + std::to_string(trial));
    enumerateAssignments(p, [&](const std::vector<int>& wot, int card, double obj) {
      if (card != ref.cardinality || std::abs(obj - ref.objective) > 1e-9) return;
      std::vector<int> copy = wot;
      detail::canonicalise(p, copy);
      EXPECT_EQ(copy, ref.workerOfTask);
      ++inputs;
    });
    if (HasFailure()) break;
  }
  EXPECT_GT(inputs, 500);
}

// Tests that canonicalise repairs a suboptimal assignment of maximum cardinality by cancelling
// negative cycles, then applies the tie rule.
TEST(CanonicalTest, RepairsSuboptimalInput) {
  std::mt19937_64 rng(4242);
  int repaired = 0;
  for (int trial = 0; trial < 150; ++trial) {
    InstanceSpec spec;
    std::uniform_int_distribution<int> size(1, 4);
    spec.workers = size(rng);
    spec.tasks = size(rng);
    spec.integerCosts = trial % 2 == 0;
    const Problem p = randomProblem(rng, spec);
    const Reference ref = bruteForce(p);
    SCOPED_TRACE("trial " + std::to_string(trial));
    enumerateAssignments(p, [&](const std::vector<int>& wot, int card, double obj) {
      if (card != ref.cardinality) return;
      std::vector<int> copy = wot;
      detail::canonicalise(p, copy);
      EXPECT_EQ(copy, ref.workerOfTask);
      if (obj > ref.objective + 1e-9) ++repaired;
    });
    if (HasFailure()) break;
  }
  EXPECT_GT(repaired, 200);
}

// Tests that wrong potential hints are detected and replaced by computed ones.
TEST(CanonicalTest, IgnoresInfeasibleHint) {
  Problem p(2, 2);
  p.setCost(0, 0, 1.0);
  p.setCost(0, 1, 1.0);
  p.setCost(1, 0, 1.0);
  p.setCost(1, 1, 1.0);
  std::vector<int> wot = {1, 0};
  const detail::Potentials bad{{0.0, 0.0}, {100.0, -100.0}, 0.0, 0.0};
  detail::canonicalise(p, wot, &bad);
  EXPECT_THAT(wot, ElementsAre(0, 1));
  std::vector<int> wot2 = {1, 0};
  const detail::Potentials wrongSize{{0.0}, {}, 0.0, 0.0};
  detail::canonicalise(p, wot2, &wrongSize);
  EXPECT_THAT(wot2, ElementsAre(0, 1));
}

// Tests that canonicalise rejects assignments that are not valid, naming the bad pair.
TEST(CanonicalTest, RejectsInvalidAssignment) {
  Problem p(2, 2);
  p.setCapable(1, 1, false);
  std::vector<int> tooShort = {0};
  EXPECT_THROW(detail::canonicalise(p, tooShort), std::logic_error);
  std::vector<int> twice = {0, 0};
  EXPECT_THROW(detail::canonicalise(p, twice), std::logic_error);
  std::vector<int> incapable = {0, 1};
  try {
    detail::canonicalise(p, incapable);
    ADD_FAILURE() << "incapable pair accepted";
  } catch (const std::logic_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("worker 1 to task 1"));
  }
}

// Tests that GLPK solves on two threads at once give what they give one at a time: Debian's GLPK keeps its
// environment per thread (glp_config("TLS")), which sweeps on a thread pool rely on.
TEST(SolverThreadsTest, GlpkOnTwoThreadsAgreesWithOne) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> cost(1.0, 50.0);
  std::vector<Problem> problems;
  for (int k = 0; k < 60; ++k) {
    Problem p(5, 7);
    for (int i = 0; i < 5; ++i) {
      for (int j = 0; j < 7; ++j) p.setCost(i, j, std::round(cost(rng)));
    }
    Budget b;
    b.limit = 60;
    b.usage.assign(35, 0.0);
    for (auto& u : b.usage) u = std::round(cost(rng) / 5);
    p.addBudget(b);
    problems.push_back(p);
  }
  std::vector<std::vector<int>> alone, together(problems.size());
  for (const auto& p : problems) alone.push_back(solveWith(SolverChoice::kGlpk, p).worker_of_task);
  auto half = [&](std::size_t from) {
    for (int rep = 0; rep < 5; ++rep) {
      for (std::size_t k = from; k < problems.size(); k += 2) together[k] = solveWith(SolverChoice::kGlpk, problems[k]).worker_of_task;
    }
  };
  std::thread other(half, 1);
  half(0);
  other.join();
  EXPECT_EQ(together, alone);
}

}  // namespace
}  // namespace workcell::alloc
