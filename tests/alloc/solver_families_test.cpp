// Seeded instance families for the allocator solvers (issue #14): ties, rectangles, incapable pairs,
// availability costs, sizes up to 300x300. Each instance is checked three ways that do not share code
// with the solvers: lsap against glpk, enumeration on the small ones, and a potential-based
// certificate of the tie rule on the ones with lattice costs (any size). A failure names the family and
// the seed: drawFamilyInstance(family, seed) draws that instance again, on any standard library.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <climits>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <ostream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "workcell/alloc/problem.hpp"
#include "workcell/alloc/solver.hpp"

// AddressSanitizer builds (scripts/sanitize.sh) skip the heaviest GLPK instances
#if defined(__SANITIZE_ADDRESS__)
#define WORKCELL_FAMILIES_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define WORKCELL_FAMILIES_ASAN 1
#endif
#endif

namespace workcell::alloc {
namespace {

#if defined(WORKCELL_FAMILIES_ASAN)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

// brute force when the partial injective maps number at most this (7x7 has 130922)
constexpr double kMaxEnumerated = 140000;

std::size_t at(int k) { return static_cast<std::size_t>(k); }

/// How pair costs are drawn.
enum class Costs {
  kReal,      ///< uniform in [0, 100): a unique optimum, almost surely
  k5to9,      ///< integers 5..9: many ties
  k0to2,      ///< integers 0..2: very many ties, zero costs
  kAllEqual,  ///< every pair costs 3: only the tie rule decides
  kDecimal,   ///< tenths such as 0.1, 0.2, 0.3: ties that floating-point sums break in the last bit
  kMixed,     ///< one of the above, drawn per instance
};

const char* toString(Costs costs) {
  switch (costs) {
    case Costs::kReal:
      return "real 0..100";
    case Costs::k5to9:
      return "integers 5..9";
    case Costs::k0to2:
      return "integers 0..2";
    case Costs::kAllEqual:
      return "all equal";
    case Costs::kDecimal:
      return "tenths";
    case Costs::kMixed:
      return "mixed";
  }
  return "?";
}

// costs are multiples of 1/scale, so the certificate can work in exact integers; 0 = not on a lattice
int latticeScale(Costs costs) {
  switch (costs) {
    case Costs::kReal:
      return 0;
    case Costs::kDecimal:
      return 10;
    default:
      return 1;
  }
}

/// What to draw for one instance.
struct Shape {
  int workers = 1;
  int tasks = 1;
  Costs costs = Costs::kReal;
  double density = 1.0;            ///< chance that a pair is capable
  int uncoverable = 0;             ///< tasks that no worker can do
  int idle = 0;                    ///< workers that can do no task
  double availabilityShare = 0.0;  ///< chance that a worker gets g_i > 0
};

/// A drawn problem with what is needed to reproduce and judge it.
struct Instance {
  Problem problem{0, 0};
  int scale = 0;  ///< lattice of the costs, 0 = none
  int withAvailability = 0;
  std::string description;
};

// straight from the engine's 32-bit output (the std distributions differ between standard libraries), so a
// seed gives the same instance everywhere
double draw(std::mt19937& rng, double lo, double hi) {
  return lo + (hi - lo) * (static_cast<double>(rng()) / 4294967296.0);
}
int drawInt(std::mt19937& rng, int lo, int hi) {
  return lo + static_cast<int>(rng() % static_cast<std::uint32_t>(hi - lo + 1));
}

Instance drawInstance(std::mt19937& rng, Shape shape) {
  if (shape.costs == Costs::kMixed) shape.costs = static_cast<Costs>(drawInt(rng, 0, 4));
  const int n = shape.workers;
  const int l = shape.tasks;
  Instance out;
  out.problem = Problem(n, l);
  Problem& p = out.problem;
  out.scale = latticeScale(shape.costs);
  static const double kTenths[] = {0.1, 0.2, 0.3, 0.4, 0.6, 0.7};
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < l; ++j) {
      double c = 3.0;
      switch (shape.costs) {
        case Costs::kReal:
          c = draw(rng, 0.0, 100.0);
          break;
        case Costs::k5to9:
          c = drawInt(rng, 5, 9);
          break;
        case Costs::k0to2:
          c = drawInt(rng, 0, 2);
          break;
        case Costs::kDecimal:
          c = kTenths[drawInt(rng, 0, 5)];
          break;
        default:
          break;
      }
      p.setCost(i, j, c);
      if (draw(rng, 0.0, 1.0) >= shape.density) p.setCapable(i, j, false);
    }
  }
  // whole tasks nobody can do and whole workers that can do nothing
  for (int k = 0; k < shape.uncoverable && l > 0; ++k) {
    const int j = drawInt(rng, 0, l - 1);
    for (int i = 0; i < n; ++i) p.setCapable(i, j, false);
  }
  for (int k = 0; k < shape.idle && n > 0; ++k) {
    const int i = drawInt(rng, 0, n - 1);
    for (int j = 0; j < l; ++j) p.setCapable(i, j, false);
  }
  // g_i on the lattice of the costs, so ties survive it
  for (int i = 0; i < n && shape.availabilityShare > 0; ++i) {
    if (draw(rng, 0.0, 1.0) >= shape.availabilityShare) continue;
    double g = drawInt(rng, 1, 3);
    if (shape.costs == Costs::kReal) g = draw(rng, 0.5, 50.0);
    if (shape.costs == Costs::kDecimal) g = 0.1 * drawInt(rng, 1, 3);
    p.setAvailabilityCost(i, g);
    ++out.withAvailability;
  }
  std::ostringstream d;
  d << n << "x" << l << " (workers x tasks), costs " << toString(shape.costs) << ", density " << shape.density << ", "
    << shape.uncoverable << " uncoverable task draw(s), " << shape.idle << " idle worker draw(s), g_i > 0 on "
    << out.withAvailability << " worker(s)";
  out.description = d.str();
  return out;
}

// --- references that share no code with the solvers ---------------------------------------------

// ties are judged as the solvers promise: within 1e-9 * max(1, max |c_ij + g_i|)
double tieTolerance(const Problem& p) {
  double largest = 1.0;
  for (int i = 0; i < p.workers(); ++i) {
    for (int j = 0; j < p.tasks(); ++j) {
      if (p.capable(i, j)) largest = std::max(largest, std::abs(p.pairCost(i, j)));
    }
  }
  return 1e-9 * largest;
}

// the tie rule's order: task by task, workers ascending, unassigned (-1) after every worker
bool lexLess(const std::vector<int>& a, const std::vector<int>& b) {
  auto rank = [](int w) { return w < 0 ? INT_MAX : w; };
  for (std::size_t j = 0; j < a.size() && j < b.size(); ++j) {
    if (a[j] != b[j]) return rank(a[j]) < rank(b[j]);
  }
  return a.size() < b.size();
}

// Kuhn's augmenting paths
int maxMatching(const Problem& p) {
  std::vector<int> workerOf(at(p.tasks()), -1);
  std::vector<char> seen;
  std::function<bool(int)> place = [&](int i) {
    for (int j = 0; j < p.tasks(); ++j) {
      if (!p.capable(i, j) || seen[at(j)]) continue;
      seen[at(j)] = 1;
      if (workerOf[at(j)] < 0 || place(workerOf[at(j)])) {
        workerOf[at(j)] = i;
        return true;
      }
    }
    return false;
  };
  int size = 0;
  for (int i = 0; i < p.workers(); ++i) {
    seen.assign(at(p.tasks()), 0);
    if (place(i)) ++size;
  }
  return size;
}

std::vector<int> uncoverable(const Problem& p) {
  std::vector<int> out;
  for (int j = 0; j < p.tasks(); ++j) {
    bool any = false;
    for (int i = 0; i < p.workers() && !any; ++i) any = p.capable(i, j);
    if (!any) out.push_back(j);
  }
  return out;
}

double partialMapCount(int n, int l) {
  // sum over k of C(n, k) C(l, k) k!
  double total = 0;
  double term = 1;
  for (int k = 0; k <= std::min(n, l); ++k) {
    total += term;
    term *= static_cast<double>(n - k) * static_cast<double>(l - k) / static_cast<double>(k + 1);
  }
  return total;
}

/// Every optimal assignment, found by enumeration.
struct Enumerated {
  int cardinality = 0;
  double objective = 0;
  std::vector<std::vector<int>> optima;  ///< In no particular order.
  std::vector<int> smallest;             ///< The lexicographically smallest optimum.
};

// calls f(worker_of_task, cardinality, objective summed in task order) for every partial injective map
// of capable pairs
void enumerate(const Problem& p, const std::function<void(const std::vector<int>&, int, double)>& f) {
  std::vector<int> wot(at(p.tasks()), -1);
  std::vector<char> used(at(p.workers()), 0);
  std::function<void(int, int, double)> rec = [&](int j, int card, double obj) {
    if (j == p.tasks()) {
      f(wot, card, obj);
      return;
    }
    wot[at(j)] = -1;
    rec(j + 1, card, obj);
    for (int i = 0; i < p.workers(); ++i) {
      if (used[at(i)] || !p.capable(i, j)) continue;
      used[at(i)] = 1;
      wot[at(j)] = i;
      rec(j + 1, card + 1, obj + p.pairCost(i, j));
      used[at(i)] = 0;
    }
    wot[at(j)] = -1;
  };
  rec(0, 0, 0.0);
}

Enumerated enumerateOptima(const Problem& p) {
  Enumerated e;
  bool any = false;
  enumerate(p, [&](const std::vector<int>&, int card, double obj) {
    if (card > e.cardinality || (card == e.cardinality && (!any || obj < e.objective))) {
      e.cardinality = card;
      e.objective = obj;
    }
    any = true;
  });
  const double tol = tieTolerance(p);
  enumerate(p, [&](const std::vector<int>& wot, int card, double obj) {
    if (card == e.cardinality && obj <= e.objective + tol) e.optima.push_back(wot);
  });
  e.smallest = *std::min_element(e.optima.begin(), e.optima.end(), lexLess);
  return e;
}

// Why worker_of_task is not the canonical optimum, or "" when it is, proven with node potentials so that it
// scales to 300x300. The network is S -> worker -> task -> T with pair arcs costing c_ij + g_i; the
// assignment is min-cost among those of its cardinality iff its residual graph has no negative cycle
// (Bellman-Ford). Every other optimum differs from it by zero-cost residual cycles, each made of tight
// arcs; one that gives task j a smaller worker while leaving tasks < j alone exists iff, for a worker
// w ranked before the current one, the arc w -> j is tight and w is reachable from j over tight arcs
// avoiding tasks < j. Needs costs on a lattice (multiples of 1/scale), so that ties are exact; the
// assignment must already be valid (see expectValid).
std::string certificateFailure(const Problem& p, const std::vector<int>& wot, int scale) {
  const int n = p.workers();
  const int l = p.tasks();
  const int source = n + l;
  const int sink = n + l + 1;
  const int nodes = n + l + 2;
  auto taskNode = [n](int j) { return n + j; };
  std::vector<int> taskOf(at(n), -1);
  for (int j = 0; j < l; ++j) {
    if (wot[at(j)] >= 0) taskOf[at(wot[at(j)])] = j;
  }
  struct Arc {
    int from, to;
    long long cost;
  };
  std::vector<Arc> arcs;
  std::vector<long long> pairCost(at(n) * at(l), 0);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < l; ++j) {
      if (!p.capable(i, j)) continue;
      const double scaled = p.pairCost(i, j) * scale;
      const long long c = std::llround(scaled);
      if (std::abs(scaled - static_cast<double>(c)) > 1e-6) return "certificate: a cost is not on the lattice";
      pairCost[at(i) * at(l) + at(j)] = c;
      if (wot[at(j)] == i) {
        arcs.push_back({taskNode(j), i, -c});
      } else {
        arcs.push_back({i, taskNode(j), c});
      }
    }
  }
  for (int i = 0; i < n; ++i) arcs.push_back(taskOf[at(i)] < 0 ? Arc{source, i, 0} : Arc{i, source, 0});
  for (int j = 0; j < l; ++j) arcs.push_back(wot[at(j)] < 0 ? Arc{taskNode(j), sink, 0} : Arc{sink, taskNode(j), 0});

  // potentials: distances from a virtual node joined to every node at cost 0
  std::vector<long long> d(at(nodes), 0);
  for (int round = 0;; ++round) {
    bool changed = false;
    for (const Arc& a : arcs) {
      if (d[at(a.from)] + a.cost < d[at(a.to)]) {
        d[at(a.to)] = d[at(a.from)] + a.cost;
        changed = true;
      }
    }
    if (!changed) break;
    if (round > nodes) {
      return "not optimal: the residual graph has a negative cycle (a cheaper assignment of the same cardinality "
             "exists)";
    }
  }

  std::vector<std::vector<int>> tight(at(nodes));
  for (const Arc& a : arcs) {
    if (a.cost + d[at(a.from)] - d[at(a.to)] == 0) tight[at(a.from)].push_back(a.to);
  }
  std::vector<char> reached(at(nodes));
  std::vector<int> queue;
  for (int j = 0; j < l; ++j) {
    const int current = wot[at(j)];
    const int bound = current >= 0 ? current : n;
    // what task j reaches over tight arcs without touching tasks before it
    reached.assign(at(nodes), 0);
    for (int k = 0; k <= j; ++k) reached[at(taskNode(k))] = 1;
    queue.assign(1, taskNode(j));
    for (std::size_t q = 0; q < queue.size(); ++q) {
      for (const int v : tight[at(queue[q])]) {
        if (reached[at(v)]) continue;
        reached[at(v)] = 1;
        queue.push_back(v);
      }
    }
    for (int w = 0; w < bound; ++w) {
      if (!p.capable(w, j) || !reached[at(w)]) continue;
      if (pairCost[at(w) * at(l) + at(j)] + d[at(w)] - d[at(taskNode(j))] != 0) continue;
      return "not canonical: task " + std::to_string(j) + " could take worker " + std::to_string(w) + " instead of " +
             std::to_string(current) + " at the same total cost, leaving tasks before it alone";
    }
  }
  return "";
}

// the structural promises of a solution of a problem without budgets, checked against the references above
void expectValid(const Problem& p, const Solution& s, const char* who) {
  SCOPED_TRACE(who);
  ASSERT_EQ(s.worker_of_task.size(), at(p.tasks()));
  std::vector<char> used(at(p.workers()), 0);
  double objective = 0;
  int card = 0;
  for (int j = 0; j < p.tasks(); ++j) {
    const int i = s.worker_of_task[at(j)];
    if (i == -1) continue;
    ASSERT_GE(i, 0) << "task " << j;
    ASSERT_LT(i, p.workers()) << "task " << j;
    EXPECT_TRUE(p.capable(i, j)) << "incapable pair (" << i << ", " << j << ") chosen";
    EXPECT_FALSE(used[at(i)]) << "worker " << i << " used twice";
    used[at(i)] = 1;
    objective += p.pairCost(i, j);
    ++card;
  }
  const int k = maxMatching(p);
  EXPECT_EQ(card, k) << "cardinality is not that of a maximum matching";
  EXPECT_NEAR(s.objective, objective, 1e-9 * std::max(1.0, objective));
  EXPECT_EQ(s.status, k == std::min(p.workers(), p.tasks()) ? SolveStatus::kOptimal : SolveStatus::kPartial);
  EXPECT_EQ(s.message.empty(), s.status == SolveStatus::kOptimal) << s.message;
  EXPECT_EQ(s.uncoverable_tasks, uncoverable(p));
  EXPECT_TRUE(s.start_order.empty());
}

// --- the families -------------------------------------------------------------------------------

enum class Orientation { kAny, kMoreWorkers, kMoreTasks };

/// A seeded family of instances and the coverage it must reach (so a generator change cannot hollow it out).
struct Family {
  std::string name;
  Costs costs = Costs::kMixed;
  int instances = 1;
  std::uint32_t seed = 1;  ///< Instance k is drawn from std::mt19937(seed + k).
  int minWorkers = 1, maxWorkers = 1, minTasks = 1, maxTasks = 1;
  Orientation orientation = Orientation::kAny;
  double minDensity = 1.0, maxDensity = 1.0;
  double uncoverableChance = 0.0;   ///< Chance of 1..2 tasks nobody can do, and 0..2 workers that can do nothing.
  double availabilityChance = 0.0;  ///< Chance that an instance has g_i > 0 on some workers.
  bool heavy = false;               ///< Skipped under AddressSanitizer.
  int minPartial = 0, minTied = 0, minEnumerated = 0, minCertified = 0, minUncoverable = 0, minAvailability = 0;

  Family(std::string n, Costs c, int count, std::uint32_t s)
      : name(std::move(n)), costs(c), instances(count), seed(s) {}
  Family& sizes(int w0, int w1, int t0, int t1, Orientation o = Orientation::kAny) {
    minWorkers = w0, maxWorkers = w1, minTasks = t0, maxTasks = t1, orientation = o;
    return *this;
  }
  Family& density(double lo, double hi) {
    minDensity = lo, maxDensity = hi;
    return *this;
  }
  Family& uncoverable(double chance) {
    uncoverableChance = chance;
    return *this;
  }
  Family& availability(double chance) {
    availabilityChance = chance;
    return *this;
  }
  Family& heavyInstance() {
    heavy = true;
    return *this;
  }
  Family& atLeast(int partial, int tied, int enumerated, int certified, int uncoverableOnes, int availabilityOnes) {
    minPartial = partial, minTied = tied, minEnumerated = enumerated, minCertified = certified;
    minUncoverable = uncoverableOnes, minAvailability = availabilityOnes;
    return *this;
  }
};

void PrintTo(const Family& f, std::ostream* os) { *os << f.name; }

Instance drawFamilyInstance(const Family& f, std::uint32_t seed) {
  std::mt19937 rng(seed);
  Shape shape;
  shape.costs = f.costs;
  for (;;) {
    shape.workers = drawInt(rng, f.minWorkers, f.maxWorkers);
    shape.tasks = drawInt(rng, f.minTasks, f.maxTasks);
    if (f.orientation == Orientation::kMoreWorkers && shape.workers <= shape.tasks) continue;
    if (f.orientation == Orientation::kMoreTasks && shape.tasks <= shape.workers) continue;
    break;
  }
  shape.density = f.minDensity == f.maxDensity ? f.minDensity : draw(rng, f.minDensity, f.maxDensity);
  if (draw(rng, 0.0, 1.0) < f.uncoverableChance) {
    shape.uncoverable = drawInt(rng, 1, 2);
    shape.idle = drawInt(rng, 0, 2);
  }
  if (draw(rng, 0.0, 1.0) < f.availabilityChance) shape.availabilityShare = draw(rng, 0.2, 1.0);
  Instance inst = drawInstance(rng, shape);
  inst.description = "family " + f.name + ", seed " + std::to_string(seed) + ": " + inst.description;
  return inst;
}

std::vector<Family> smallFamilies() {
  using O = Orientation;
  return {
      // ties: where a fast solver goes wrong
      Family("Costs5to9", Costs::k5to9, 200, 1000)
          .sizes(1, 9, 1, 9)
          .density(0.6, 1.0)
          .uncoverable(0.15)
          .availability(0.3)
          .atLeast(15, 60, 150, 200, 30, 35),
      Family("Costs0to2", Costs::k0to2, 200, 2000)
          .sizes(1, 9, 1, 9)
          .density(0.6, 1.0)
          .uncoverable(0.15)
          .availability(0.3)
          .atLeast(15, 70, 150, 200, 35, 35),
      Family("AllEqualCosts", Costs::kAllEqual, 150, 3000)
          .sizes(1, 12, 1, 12)
          .density(0.5, 1.0)
          .uncoverable(0.2)
          .availability(0.4)
          .atLeast(20, 60, 80, 150, 30, 35),
      Family("DecimalCosts", Costs::kDecimal, 150, 4000)
          .sizes(1, 9, 1, 9)
          .density(0.6, 1.0)
          .uncoverable(0.15)
          .availability(0.4)
          .atLeast(15, 35, 110, 150, 20, 35),
      Family("TiedMedium", Costs::kMixed, 60, 5000)
          .sizes(10, 40, 10, 40)
          .density(0.3, 1.0)
          .uncoverable(0.3)
          .availability(0.5)
          .atLeast(6, 0, 0, 35, 8, 18),
      Family("RealMedium", Costs::kReal, 30, 6000)
          .sizes(20, 80, 20, 80)
          .density(0.2, 1.0)
          .availability(0.5)
          .atLeast(0, 0, 0, 0, 0, 10),
      // rectangles, both orientations, down to a single row or column
      Family("MoreWorkersThanTasks", Costs::kMixed, 120, 7000)
          .sizes(2, 60, 1, 30, O::kMoreWorkers)
          .density(0.3, 1.0)
          .uncoverable(0.2)
          .availability(0.5)
          .atLeast(10, 4, 8, 65, 10, 40),
      Family("MoreTasksThanWorkers", Costs::kMixed, 120, 8000)
          .sizes(1, 30, 2, 60, O::kMoreTasks)
          .density(0.3, 1.0)
          .uncoverable(0.2)
          .availability(0.5)
          .atLeast(8, 8, 10, 65, 25, 35),
      Family("OneWorker", Costs::kMixed, 60, 9000)
          .sizes(1, 1, 1, 80)
          .density(0.2, 1.0)
          .availability(0.5)
          .atLeast(0, 28, 60, 35, 35, 15),
      Family("OneTask", Costs::kMixed, 60, 10000)
          .sizes(1, 80, 1, 1)
          .density(0.2, 1.0)
          .availability(0.5)
          .atLeast(0, 25, 60, 30, 0, 18),
      // incapable pairs: capability limits the cardinality, tasks with no capable worker
      Family("SparseCapability", Costs::kMixed, 150, 11000)
          .sizes(2, 30, 2, 30)
          .density(0.03, 0.3)
          .uncoverable(0.5)
          .availability(0.3)
          .atLeast(65, 4, 12, 90, 80, 30),
      Family("SparseCapabilityTied", Costs::k0to2, 150, 12000)
          .sizes(2, 7, 2, 7)
          .density(0.1, 0.5)
          .uncoverable(0.5)
          .atLeast(75, 28, 150, 150, 85, 0),
      // availability costs g_i > 0 on some workers
      Family("AvailabilityCosts", Costs::kMixed, 150, 13000)
          .sizes(1, 40, 1, 40)
          .density(0.5, 1.0)
          .availability(1.0)
          .atLeast(0, 10, 18, 85, 0, 135),
      Family("AvailabilityTied", Costs::kAllEqual, 150, 14000)
          .sizes(1, 7, 1, 7)
          .density(0.6, 1.0)
          .availability(1.0)
          .atLeast(0, 90, 150, 150, 10, 120),
  };
}

// one instance each, 60..300 a side; GLPK takes ~3 s on the dense 300x300 one, ~0.3..1.5 s on the others
std::vector<Family> largeFamilies() {
  using O = Orientation;
  return {
      Family("AllEqual300x300", Costs::kAllEqual, 1, 100).sizes(300, 300, 300, 300).availability(1.0).heavyInstance(),
      Family("Costs0to2_300x300Sparse", Costs::k0to2, 1, 200).sizes(300, 300, 300, 300).density(0.1, 0.1),
      Family("Costs5to9_300x300Sparse", Costs::k5to9, 1, 300)
          .sizes(300, 300, 300, 300)
          .density(0.05, 0.05)
          .availability(1.0),
      Family("Decimal300x300Sparse", Costs::kDecimal, 1, 400)
          .sizes(300, 300, 300, 300)
          .density(0.05, 0.05)
          .availability(1.0),
      Family("Real300x300Sparse", Costs::kReal, 1, 500).sizes(300, 300, 300, 300).density(0.05, 0.05).availability(1.0),
      Family("AllEqual300x300Partial", Costs::kAllEqual, 1, 600)
          .sizes(300, 300, 300, 300)
          .density(0.01, 0.01)
          .uncoverable(1.0)
          .atLeast(1, 0, 0, 1, 1, 0),
      Family("Costs0to2_200x200", Costs::k0to2, 1, 700).sizes(200, 200, 200, 200).availability(1.0).heavyInstance(),
      Family("Costs0to2_300x100", Costs::k0to2, 1, 800).sizes(300, 300, 100, 100).availability(1.0),
      Family("Costs5to9_100x300", Costs::k5to9, 1, 900).sizes(100, 100, 300, 300).availability(1.0),
      Family("Real300x60", Costs::kReal, 1, 1000).sizes(300, 300, 60, 60, O::kMoreWorkers).availability(1.0),
      Family("Decimal60x300", Costs::kDecimal, 1, 1100).sizes(60, 60, 300, 300, O::kMoreTasks).availability(1.0),
      Family("AllEqual1x300", Costs::kAllEqual, 1, 1200).sizes(1, 1, 300, 300).density(0.5, 0.5),
      Family("Costs0to2_300x1", Costs::k0to2, 1, 1300).sizes(300, 300, 1, 1).density(0.5, 0.5).availability(1.0),
      // the solver's size thresholds: the bit-set uniqueness test up to 63 rows (a 64-node graph at 63),
      // the two-pass first scan from 16 columns, and the four- and two-wide tails of its row scans
      Family("Real62to65", Costs::kReal, 6, 1400).sizes(62, 65, 62, 65).availability(1.0),
      Family("Costs5to9_62to65", Costs::k5to9, 6, 1500).sizes(62, 65, 62, 65).density(0.8, 1.0),
      Family("Real63xWide", Costs::kReal, 3, 1600).sizes(63, 63, 90, 110, O::kMoreTasks).density(0.8, 1.0),
      Family("Costs0to2_63xWide", Costs::k0to2, 3, 1700).sizes(63, 63, 64, 80, O::kMoreTasks),
      Family("Real13to19", Costs::kReal, 30, 1800).sizes(13, 19, 13, 19).density(0.7, 1.0).availability(0.5),
      Family("Costs5to9_13to19", Costs::k5to9, 30, 1900).sizes(13, 19, 13, 19).density(0.7, 1.0),
  };
}

class SolverFamilyTest : public ::testing::TestWithParam<Family> {};

// Tests that lsap and glpk give the same status, worker_of_task and objective on every instance of the
// family, that both are valid maximum-cardinality assignments, that the answer equals the lexicographically
// smallest optimum found by enumeration on the small ones, and that the tie-rule certificate accepts it
// wherever costs are on a lattice.
TEST_P(SolverFamilyTest, LsapAgreesWithGlpkEnumerationAndCertificate) {
  const Family& f = GetParam();
  if (kSanitized && f.heavy) GTEST_SKIP() << "heavy GLPK instance, skipped under AddressSanitizer";
  const LsapSolver lsap;
  const GlpkSolver glpk;
  int partial = 0, tied = 0, enumerated = 0, certified = 0, withUncoverable = 0, withAvailability = 0;
  for (int k = 0; k < f.instances; ++k) {
    const std::uint32_t seed = f.seed + static_cast<std::uint32_t>(k);
    const Instance inst = drawFamilyInstance(f, seed);
    const Problem& p = inst.problem;
    SCOPED_TRACE(inst.description);

    const Solution a = lsap.solve(p);
    const Solution b = glpk.solve(p);
    expectValid(p, a, "lsap");
    expectValid(p, b, "glpk");
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.worker_of_task, b.worker_of_task) << "lsap and glpk disagree";
    EXPECT_NEAR(a.objective, b.objective, tieTolerance(p));
    EXPECT_EQ(a.uncoverable_tasks, b.uncoverable_tasks);

    if (partialMapCount(p.workers(), p.tasks()) <= kMaxEnumerated) {
      const Enumerated e = enumerateOptima(p);
      EXPECT_NEAR(a.objective, e.objective, tieTolerance(p)) << "not the optimum found by enumeration";
      EXPECT_EQ(a.worker_of_task, e.smallest) << "not the smallest of " << e.optima.size() << " optima";
      ++enumerated;
      if (e.optima.size() > 1) ++tied;
    }
    if (inst.scale > 0) {
      EXPECT_EQ(certificateFailure(p, a.worker_of_task, inst.scale), "");
      ++certified;
    }
    if (a.status == SolveStatus::kPartial) ++partial;
    if (!a.uncoverable_tasks.empty()) ++withUncoverable;
    if (inst.withAvailability > 0) ++withAvailability;
    if (HasFailure()) return;  // one reproducible instance is enough to debug
  }
  EXPECT_GE(partial, f.minPartial) << "instances with status partial";
  EXPECT_GE(tied, f.minTied) << "enumerated instances with several optima";
  EXPECT_GE(enumerated, f.minEnumerated) << "instances checked by enumeration";
  EXPECT_GE(certified, f.minCertified) << "instances checked by the certificate";
  EXPECT_GE(withUncoverable, f.minUncoverable) << "instances with a task no worker can do";
  EXPECT_GE(withAvailability, f.minAvailability) << "instances with g_i > 0";
}

std::string familyName(const ::testing::TestParamInfo<Family>& info) { return info.param.name; }

INSTANTIATE_TEST_SUITE_P(Small, SolverFamilyTest, ::testing::ValuesIn(smallFamilies()), familyName);
INSTANTIATE_TEST_SUITE_P(Large, SolverFamilyTest, ::testing::ValuesIn(largeFamilies()), familyName);

// --- the tie rule without GLPK ------------------------------------------------------------------

// small instances with many optima: costs 0..2, 5..9, all equal or tenths; some incapable pairs and g_i
Instance drawTiedInstance(std::uint32_t seed) {
  std::mt19937 rng(seed);
  Shape shape;
  shape.workers = drawInt(rng, 1, 6);
  shape.tasks = drawInt(rng, 1, 6);
  const Costs kinds[] = {Costs::k0to2, Costs::k5to9, Costs::kAllEqual, Costs::kDecimal};
  shape.costs = kinds[drawInt(rng, 0, 3)];
  shape.density = std::vector<double>{1.0, 0.8, 0.5}[at(drawInt(rng, 0, 2))];
  if (drawInt(rng, 0, 4) == 0) shape.uncoverable = 1;
  if (drawInt(rng, 0, 1) == 0) shape.availabilityShare = 0.5;
  Instance inst = drawInstance(rng, shape);
  inst.description = "tied instance, seed " + std::to_string(seed) + ": " + inst.description;
  return inst;
}

// Tests the tie rule against enumeration alone: on 500 small tied instances both solvers return the
// lexicographically smallest of all optimal assignments (task order, -1 last).
TEST(TieRuleTest, SolversReturnTheLexicographicallySmallestOptimum) {
  const LsapSolver lsap;
  const GlpkSolver glpk;
  int tied = 0;
  for (std::uint32_t seed = 50000; seed < 50500; ++seed) {
    const Instance inst = drawTiedInstance(seed);
    SCOPED_TRACE(inst.description);
    const Enumerated e = enumerateOptima(inst.problem);
    if (e.optima.size() > 1) ++tied;
    EXPECT_EQ(lsap.solve(inst.problem).worker_of_task, e.smallest) << "lsap; " << e.optima.size() << " optima";
    EXPECT_EQ(glpk.solve(inst.problem).worker_of_task, e.smallest) << "glpk; " << e.optima.size() << " optima";
    if (HasFailure()) return;
  }
  EXPECT_GT(tied, 170);
}

// Tests that the certificate used on the large instances is itself right: on small tied instances it
// accepts the smallest optimum and rejects every other optimum and every suboptimal maximum assignment.
TEST(TieRuleTest, CertificateAcceptsOnlyTheSmallestOptimum) {
  int rejected = 0;
  int suboptimal = 0;
  for (std::uint32_t seed = 60000; seed < 60200; ++seed) {
    const Instance inst = drawTiedInstance(seed);
    const Problem& p = inst.problem;
    SCOPED_TRACE(inst.description);
    const Enumerated e = enumerateOptima(p);
    EXPECT_EQ(certificateFailure(p, e.smallest, inst.scale), "");
    const double tol = tieTolerance(p);
    enumerate(p, [&](const std::vector<int>& wot, int card, double obj) {
      if (card != e.cardinality || wot == e.smallest) return;
      const std::string why = certificateFailure(p, wot, inst.scale);
      EXPECT_NE(why, "") << "accepted a non-canonical assignment";
      const bool optimal = obj <= e.objective + tol;
      EXPECT_EQ(why.rfind(optimal ? "not canonical" : "not optimal", 0), 0u) << why;
      ++(optimal ? rejected : suboptimal);
    });
    if (HasFailure()) return;
  }
  EXPECT_GT(rejected, 1500);
  EXPECT_GT(suboptimal, 5000);
}

// --- one solver object, many solves -------------------------------------------------------------

void expectSameSolution(const Solution& a, const Solution& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.worker_of_task, b.worker_of_task);
  EXPECT_EQ(a.objective, b.objective);
  EXPECT_EQ(a.uncoverable_tasks, b.uncoverable_tasks);
  EXPECT_EQ(a.message, b.message);
  EXPECT_EQ(a.start_order, b.start_order);
}

// problem k of a sequence whose sizes and orientations change at every step, empty ones included
Instance drawChangingInstance(std::uint32_t seed, int k) {
  std::mt19937 rng(seed);
  Shape shape;
  switch (k % 8) {
    case 0:
      shape.workers = drawInt(rng, 1, 4), shape.tasks = drawInt(rng, 1, 4);
      break;
    case 1:
      shape.tasks = drawInt(rng, 1, 20), shape.workers = shape.tasks + drawInt(rng, 1, 40);
      break;
    case 2:
      shape.workers = drawInt(rng, 1, 20), shape.tasks = shape.workers + drawInt(rng, 1, 40);
      break;
    case 3:
      shape.workers = shape.tasks = drawInt(rng, 1, 40);
      break;
    case 4:
      shape.workers = 1, shape.tasks = drawInt(rng, 1, 50);
      break;
    case 5:
      shape.workers = drawInt(rng, 1, 50), shape.tasks = 1;
      break;
    case 6:
      // no workers or no tasks
      shape.workers = drawInt(rng, 0, 1) * drawInt(rng, 1, 5);
      shape.tasks = shape.workers == 0 ? drawInt(rng, 0, 5) : 0;
      break;
    default:
      shape.workers = drawInt(rng, 60, 120), shape.tasks = drawInt(rng, 1, 120);
      break;
  }
  shape.costs = static_cast<Costs>(drawInt(rng, 0, 4));
  shape.density = std::vector<double>{1.0, 0.7, 0.3, 0.1}[at(drawInt(rng, 0, 3))];
  if (drawInt(rng, 0, 3) == 0) shape.uncoverable = 1, shape.idle = 1;
  if (drawInt(rng, 0, 1) == 0) shape.availabilityShare = 0.5;
  Instance inst = drawInstance(rng, shape);
  inst.description = "step " + std::to_string(k) + ", seed " + std::to_string(seed) + ": " + inst.description;
  return inst;
}

// Tests that one LsapSolver object used for 1000 solves in a row, sizes and orientations changing every time,
// answers each exactly as a fresh LsapSolver does (workspace kept between solves must not leak into the next).
TEST(SolverReuseTest, ReusedLsapSolverAgreesWithFreshOne) {
  const LsapSolver reused;
  Instance first = drawChangingInstance(70000, 0);
  const Solution firstAnswer = LsapSolver().solve(first.problem);
  for (int k = 0; k < 1000; ++k) {
    const Instance inst = drawChangingInstance(70000 + static_cast<std::uint32_t>(k), k);
    SCOPED_TRACE(inst.description);
    const Solution a = reused.solve(inst.problem);
    expectSameSolution(a, LsapSolver().solve(inst.problem));
    expectValid(inst.problem, a, "reused lsap");
    if (inst.scale > 0) {
      EXPECT_EQ(certificateFailure(inst.problem, a.worker_of_task, inst.scale), "");
    }
    if (HasFailure()) return;
  }
  // and the first problem again, after everything else
  expectSameSolution(reused.solve(first.problem), firstAnswer);
}

// Tests that one LsapSolver object shared by two threads solving at the same time (problems of different
// sizes in opposite orders) gives what it gives on one thread.
TEST(SolverThreadsTest, SharedLsapSolverOnTwoThreadsAgreesWithOne) {
  const LsapSolver shared;
  std::vector<Instance> instances;
  for (int k = 0; k < 120; ++k) instances.push_back(drawChangingInstance(80000 + static_cast<std::uint32_t>(k), k));
  std::vector<Solution> alone;
  for (const Instance& inst : instances) alone.push_back(shared.solve(inst.problem));

  // what one thread saw: its last answer to each problem, the problems it ever answered differently, a throw.
  struct Seen {
    std::vector<Solution> last;
    std::vector<std::size_t> mismatches;
    std::string error;
  };
  constexpr int kRounds = 4;
  std::atomic<int> ready{0};
  // each thread solves everything kRounds times, one forwards and one backwards, starting together
  auto run = [&](bool backwards, Seen& seen) {
    seen.last.assign(instances.size(), Solution{});
    ready.fetch_add(1);
    while (ready.load() < 2) {
    }
    std::size_t k = 0;
    try {
      for (int round = 0; round < kRounds; ++round) {
        for (std::size_t s = 0; s < instances.size(); ++s) {
          k = backwards ? instances.size() - 1 - s : s;
          Solution answer = shared.solve(instances[k].problem);
          if (answer.worker_of_task != alone[k].worker_of_task || answer.objective != alone[k].objective ||
              answer.status != alone[k].status) {
            seen.mismatches.push_back(k);
          }
          seen.last[k] = std::move(answer);
        }
      }
    } catch (const std::exception& e) {
      seen.error = std::string(e.what()) + " on " + instances[k].description;
    }
  };
  Seen forwards, backwards;
  std::thread other(run, true, std::ref(backwards));
  run(false, forwards);
  other.join();

  for (const Seen* seen : {&forwards, &backwards}) {
    SCOPED_TRACE(seen == &forwards ? "forwards" : "backwards");
    EXPECT_EQ(seen->error, "") << "a solve threw";
    EXPECT_TRUE(seen->mismatches.empty()) << seen->mismatches.size() << " mismatched answers, the first on "
                                          << instances[seen->mismatches.empty() ? 0 : seen->mismatches[0]].description;
    for (std::size_t k = 0; k < instances.size() && seen->error.empty() && !HasFailure(); ++k) {
      SCOPED_TRACE(instances[k].description);
      expectSameSolution(seen->last[k], alone[k]);
    }
  }
}

}  // namespace
}  // namespace workcell::alloc
