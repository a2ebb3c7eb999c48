// Google Benchmark of one allocation solve: our fast path (LsapSolver) against a textbook reference
// written for the benchmark (lsap_reference.cpp), and glpk at small sizes, on the cost families of
// issue #14; after the run a table gives ours / reference per family and size.
//
//   workcell_alloc_bench [--benchmark_filter=REGEX] [--benchmark_min_time=SEC] [--benchmark_repetitions=N]
//
// Without --benchmark_min_time each size gets its own short minimum time. Every benchmark runs three
// times (--benchmark_repetitions changes that), the runs of all benchmarks in a random order (Google
// Benchmark's random interleaving; --benchmark_enable_random_interleaving=false turns it off), and the
// table uses each one's fastest run. The whole run takes about half a minute on two cores.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "lsap_reference.hpp"
#include "workcell/alloc/problem.hpp"
#include "workcell/alloc/solver.hpp"

namespace {

using workcell::alloc::GlpkSolver;
using workcell::alloc::LsapSolver;
using workcell::alloc::Problem;
using workcell::alloc::Solution;
using workcell::alloc::SolveStatus;
using workcell::bench::referenceAssignment;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kRelativeTolerance = 1e-9;
// glpk takes milliseconds already at a few hundred pairs
constexpr long kMaxGlpkPairs = 1000;
// runs per benchmark when --benchmark_repetitions is not given
constexpr int kDefaultRepetitions = 3;

enum class CostKind { kReal, kInteger };

/// One cost family of issue #14 and the sizes (workers x tasks) it is measured at.
struct Family {
  std::string name;
  CostKind kind = CostKind::kReal;
  double incapable_share = 0;   ///< Share of pairs made incapable; every task keeps a capable worker.
  double target_at_1000 = 1.0;  ///< Ours / reference allowed at 1000x1000 (1.5 with ties); 1.0 at every other size.
  std::vector<std::pair<int, int>> sizes;
};

std::vector<Family> families() {
  // one family per line reads as a table
  // clang-format off
  return {
      {"real", CostKind::kReal, 0.0, 1.0, {{4, 4}, {10, 10}, {30, 30}, {100, 100}, {300, 300}, {1000, 1000}}},
      {"tall", CostKind::kReal, 0.0, 1.0, {{4, 1}, {10, 3}, {100, 30}, {300, 100}, {1000, 300}}},
      {"wide", CostKind::kReal, 0.0, 1.0, {{4, 10}, {4, 100}, {30, 100}, {100, 300}, {300, 1000}}},
      {"tied", CostKind::kInteger, 0.0, 1.5, {{100, 100}, {300, 300}, {1000, 1000}}},
      {"incapable", CostKind::kReal, 0.2, 1.0, {{10, 10}, {100, 100}, {300, 300}, {1000, 1000}, {300, 100}, {100, 300}}},
  };
  // clang-format on
}

/// The same seeded instance in the two forms the solvers take.
struct Instance {
  Problem problem;            ///< What LsapSolver and GlpkSolver get (workers = rows).
  std::vector<double> dense;  ///< What the reference gets: workers x tasks row-major, +inf = incapable.
};

// real costs uniform in [5, 80] s, integer costs in 5..9 (many ties); incapable pairs drawn at the
// given share, then a hidden matching of the smaller side and one worker per task kept capable, so
// min(N, L) assignments always exist (as SciPy requires for the same families)
Instance makeInstance(const Family& family, int workers, int tasks, unsigned long long seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> real(5.0, 80.0);
  std::uniform_int_distribution<int> integer(5, 9);
  std::bernoulli_distribution incapable(family.incapable_share);
  const auto w = static_cast<std::size_t>(workers);
  const auto t = static_cast<std::size_t>(tasks);

  std::vector<double> cost(w * t);
  std::vector<char> capable(w * t, 1);
  for (std::size_t k = 0; k < cost.size(); ++k) {
    cost[k] = family.kind == CostKind::kReal ? real(rng) : static_cast<double>(integer(rng));
    if (family.incapable_share > 0 && incapable(rng)) capable[k] = 0;
  }
  if (family.incapable_share > 0) {
    std::vector<std::size_t> workerOrder(w);
    std::vector<std::size_t> taskOrder(t);
    for (std::size_t i = 0; i < w; ++i) workerOrder[i] = i;
    for (std::size_t j = 0; j < t; ++j) taskOrder[j] = j;
    std::shuffle(workerOrder.begin(), workerOrder.end(), rng);
    std::shuffle(taskOrder.begin(), taskOrder.end(), rng);
    for (std::size_t k = 0; k < std::min(w, t); ++k) capable[workerOrder[k] * t + taskOrder[k]] = 1;
    std::uniform_int_distribution<std::size_t> anyWorker(0, w - 1);
    for (std::size_t j = 0; j < t; ++j) {
      bool covered = false;
      for (std::size_t i = 0; i < w && !covered; ++i) covered = capable[i * t + j] != 0;
      if (!covered) capable[anyWorker(rng) * t + j] = 1;
    }
  }

  Instance instance{Problem(workers, tasks), std::vector<double>(w * t)};
  for (int i = 0; i < workers; ++i) {
    for (int j = 0; j < tasks; ++j) {
      const std::size_t k = static_cast<std::size_t>(i) * t + static_cast<std::size_t>(j);
      if (capable[k]) {
        instance.problem.setCost(i, j, cost[k]);
        instance.dense[k] = cost[k];
      } else {
        instance.problem.setCapable(i, j, false);
        instance.dense[k] = kInf;
      }
    }
  }
  return instance;
}

bool sameObjective(double a, double b) {
  return std::abs(a - b) <= kRelativeTolerance * std::max({1.0, std::abs(a), std::abs(b)});
}

[[noreturn]] void fail(const std::string& message) {
  std::fprintf(stderr, "workcell_alloc_bench: %s\n", message.c_str());
  std::exit(EXIT_FAILURE);
}

/// One family at one size: the instance is built and checked on first use, outside any timing.
class Case {
 public:
  Case(const Family& family, int workers, int tasks, unsigned long long seed)
      : family_(family), workers_(workers), tasks_(tasks), seed_(seed) {}

  const Family& family() const { return family_; }
  int workers() const { return workers_; }
  int tasks() const { return tasks_; }
  std::string size() const { return std::to_string(workers_) + "x" + std::to_string(tasks_); }
  std::string label() const { return family_.name + "/" + size(); }
  bool withGlpk() const { return static_cast<long>(workers_) * tasks_ <= kMaxGlpkPairs; }

  const Instance& instance() {
    if (!instance_) {
      instance_ = makeInstance(family_, workers_, tasks_, seed_);
      check(*instance_);
    }
    return *instance_;
  }

 private:
  // every solver must reach the reference's objective before anything is timed
  void check(const Instance& instance) const {
    const auto reference = referenceAssignment(workers_, tasks_, instance.dense);
    if (!reference.feasible) fail(label() + ": the reference found no assignment of min(N, L) pairs");
    const auto compare = [&](const Solution& solution, const char* solver) {
      if (solution.status != SolveStatus::kOptimal) {
        fail(label() + ": " + solver + " returned status '" + std::string(toString(solution.status)) + "' (" +
             solution.message + "), expected optimal");
      }
      if (!sameObjective(solution.objective, reference.cost)) {
        char buffer[160];
        std::snprintf(buffer, sizeof buffer, ": %s objective %.17g, reference %.17g", solver, solution.objective,
                      reference.cost);
        fail(label() + buffer);
      }
    };
    compare(LsapSolver().solve(instance.problem), "lsap");
    if (withGlpk()) compare(GlpkSolver().solve(instance.problem), "glpk");
  }

  Family family_;
  int workers_;
  int tasks_;
  unsigned long long seed_;
  std::optional<Instance> instance_;
};

void solveLsap(benchmark::State& state, Case* c) {
  const Problem& problem = c->instance().problem;
  const LsapSolver solver;
  for (auto _ : state) {
    auto solution = solver.solve(problem);
    benchmark::DoNotOptimize(solution);
  }
}

void solveGlpk(benchmark::State& state, Case* c) {
  const Problem& problem = c->instance().problem;
  const GlpkSolver solver;
  for (auto _ : state) {
    auto solution = solver.solve(problem);
    benchmark::DoNotOptimize(solution);
  }
}

void solveReference(benchmark::State& state, Case* c) {
  const std::vector<double>& dense = c->instance().dense;
  for (auto _ : state) {
    auto assignment = referenceAssignment(c->workers(), c->tasks(), dense);
    benchmark::DoNotOptimize(assignment);
  }
}

/// Real and CPU time of one solve, in microseconds.
struct Times {
  double real_us = 0;
  double cpu_us = 0;
};

/// Passes every report to the display reporter and keeps the fastest real time per benchmark.
class RatioCollector final : public benchmark::BenchmarkReporter {
 public:
  explicit RatioCollector(benchmark::BenchmarkReporter* display) : display_(display) {}

  bool ReportContext(const Context& context) override { return display_->ReportContext(context); }

  void ReportRuns(const std::vector<Run>& runs) override {
    display_->ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.run_type != Run::RT_Iteration || run.error_occurred || run.iterations == 0) continue;
      const double iterations = static_cast<double>(run.iterations);
      const Times times{run.real_accumulated_time / iterations * 1e6, run.cpu_accumulated_time / iterations * 1e6};
      // the registered name, without the min_time / repeats suffixes the run name may carry
      auto [it, inserted] = times_.emplace(run.run_name.function_name, times);
      if (!inserted && times.real_us < it->second.real_us) it->second = times;
    }
  }

  void Finalize() override { display_->Finalize(); }

  /// The times per iteration of the fastest run (by real time) of a benchmark, if it ran.
  std::optional<Times> times(const std::string& name) const {
    const auto it = times_.find(name);
    if (it == times_.end()) return std::nullopt;
    return it->second;
  }

  /// Whether the wrapped reporter writes the console format (else the table goes to stderr).
  bool console() const { return dynamic_cast<benchmark::ConsoleReporter*>(display_) != nullptr; }

 private:
  benchmark::BenchmarkReporter* display_;
  std::map<std::string, Times> times_;
};

std::string benchmarkName(const Case& c, const char* solver) { return "BM_Solve/" + c.label() + "/" + solver; }

// small sizes settle fast; the largest get one or two iterations of a few hundred ms
double minTimeFor(const Case& c) {
  const long pairs = static_cast<long>(c.workers()) * c.tasks();
  if (pairs <= 10000) return 0.05;
  if (pairs <= 100000) return 0.1;
  return 0.3;
}

void printTable(std::FILE* out, const std::vector<std::unique_ptr<Case>>& cases, const RatioCollector& collector) {
  // nothing ran (a filter matching nothing, --benchmark_list_tests): no table
  const bool any = std::any_of(cases.begin(), cases.end(), [&](const auto& c) {
    return collector.times(benchmarkName(*c, "lsap")) || collector.times(benchmarkName(*c, "reference"));
  });
  if (!any) return;
  const auto format = [](const std::optional<Times>& t) {
    char text[32] = "-";
    if (t) std::snprintf(text, sizeof text, "%.2f", t->real_us);
    return std::string(text);
  };
  // on shared cores real time also counts waiting; the CPU-time ratio shows how much
  std::fprintf(out, "\nours (lsap) / reference, real time per solve (fastest run); cpu ratio from CPU time\n");
  std::fprintf(out, "%-10s %-10s %12s %12s %9s %9s %7s %12s\n", "family", "size", "ours us", "reference us", "ours/ref",
               "cpu ratio", "target", "glpk us");
  int misses = 0;
  for (const auto& c : cases) {
    const auto ours = collector.times(benchmarkName(*c, "lsap"));
    const auto reference = collector.times(benchmarkName(*c, "reference"));
    if (!ours && !reference) continue;
    const auto glpk = collector.times(benchmarkName(*c, "glpk"));
    const double target = c->workers() >= 1000 && c->tasks() >= 1000 ? c->family().target_at_1000 : 1.0;
    char ratio[32] = "-";
    char cpuRatio[32] = "-";
    const char* mark = "";
    if (ours && reference) {
      const double r = ours->real_us / reference->real_us;
      std::snprintf(ratio, sizeof ratio, "%.3f", r);
      std::snprintf(cpuRatio, sizeof cpuRatio, "%.3f", ours->cpu_us / reference->cpu_us);
      if (r > target) {
        mark = "  MISS";
        ++misses;
      }
    }
    std::fprintf(out, "%-10s %-10s %12s %12s %9s %9s %7.2f %12s%s\n", c->family().name.c_str(), c->size().c_str(),
                 format(ours).c_str(), format(reference).c_str(), ratio, cpuRatio, target, format(glpk).c_str(), mark);
  }
  std::fprintf(out, "%d row(s) over target (by real time)\n", misses);
}

}  // namespace

int main(int argc, char** argv) {
  // a --benchmark_min_time given on the command line applies to every size
  bool userMinTime = false;
  bool userRepetitions = false;
  for (int k = 1; k < argc; ++k) {
    userMinTime = userMinTime || std::strncmp(argv[k], "--benchmark_min_time", 20) == 0;
    userRepetitions = userRepetitions || std::strncmp(argv[k], "--benchmark_repetitions", 23) == 0;
  }

  std::vector<std::unique_ptr<Case>> cases;
  unsigned long long familyIndex = 0;
  for (const Family& family : families()) {
    ++familyIndex;
    for (const auto& [workers, tasks] : family.sizes) {
      const unsigned long long seed = 0x5eed0000ULL + familyIndex * 100000000ULL +
                                      static_cast<unsigned long long>(workers) * 10000ULL +
                                      static_cast<unsigned long long>(tasks);
      cases.push_back(std::make_unique<Case>(family, workers, tasks, seed));
    }
  }
  for (const auto& c : cases) {
    Case* raw = c.get();
    std::vector<benchmark::internal::Benchmark*> registered = {
        benchmark::RegisterBenchmark(benchmarkName(*raw, "lsap").c_str(), solveLsap, raw),
        benchmark::RegisterBenchmark(benchmarkName(*raw, "reference").c_str(), solveReference, raw)};
    if (raw->withGlpk()) {
      registered.push_back(benchmark::RegisterBenchmark(benchmarkName(*raw, "glpk").c_str(), solveGlpk, raw));
    }
    for (auto* b : registered) {
      b->Unit(benchmark::kMicrosecond);
      if (!userMinTime) b->MinTime(minTimeFor(*raw));
      // three runs of every benchmark unless told otherwise; the table keeps each one's fastest
      if (!userRepetitions) b->Repetitions(kDefaultRepetitions);
    }
  }

  // the runs of all benchmarks in a random order (unless told otherwise), so that a slow spell of the
  // shared machine falls on ours and the reference's alike rather than on one of them
  std::vector<char*> args(argv, argv + argc);
  std::string interleave = "--benchmark_enable_random_interleaving=true";
  bool userInterleaving = false;
  for (int k = 1; k < argc; ++k) {
    userInterleaving = userInterleaving || std::strncmp(argv[k], "--benchmark_enable_random_interleaving", 38) == 0;
  }
  if (!userInterleaving) args.push_back(interleave.data());
  argc = static_cast<int>(args.size());
  argv = args.data();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioCollector collector(benchmark::CreateDefaultDisplayReporter());
  benchmark::RunSpecifiedBenchmarks(&collector);
  std::fflush(stdout);
  printTable(collector.console() ? stdout : stderr, cases, collector);
  benchmark::Shutdown();
  return 0;
}
