// Google Benchmark of one allocation solve, lsap versus glpk, for the sizes a RoleAllocator meets.

#include <benchmark/benchmark.h>

#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "workcell/alloc/problem.hpp"
#include "workcell/alloc/solver.hpp"

namespace {

using workcell::alloc::GlpkSolver;
using workcell::alloc::LsapSolver;
using workcell::alloc::Problem;
using workcell::alloc::Solver;

constexpr double kMinCost = 5.0;   // seconds
constexpr double kMaxCost = 80.0;  // seconds

// all pairs capable, costs uniform in [5, 80] s, fixed seed per size
Problem makeProblem(int workers, int tasks) {
  std::mt19937_64 rng(0x5eed0000ULL + static_cast<unsigned long long>(workers) * 1000ULL +
                      static_cast<unsigned long long>(tasks));
  std::uniform_real_distribution<double> cost(kMinCost, kMaxCost);
  Problem problem(workers, tasks);
  for (int i = 0; i < workers; ++i) {
    for (int j = 0; j < tasks; ++j) problem.setCost(i, j, cost(rng));
  }
  return problem;
}

void solveOnce(benchmark::State& state, std::shared_ptr<const Solver> solver, int workers, int tasks) {
  const Problem problem = makeProblem(workers, tasks);
  for (auto _ : state) {
    auto solution = solver->solve(problem);
    benchmark::DoNotOptimize(solution);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::shared_ptr<const Solver>> solvers = {std::make_shared<LsapSolver>(),
                                                              std::make_shared<GlpkSolver>()};
  std::vector<std::pair<int, int>> sizes;
  for (const int tasks : {1, 3, 5, 10, 15, 20, 25, 35, 45, 60, 80, 100}) sizes.emplace_back(4, tasks);
  sizes.emplace_back(100, 100);
  for (const auto& solver : solvers) {
    for (const auto& [workers, tasks] : sizes) {
      const std::string name = "BM_Solve/" + std::string(solver->name()) + "/" + std::to_string(workers) + "x" +
                               std::to_string(tasks);
      benchmark::RegisterBenchmark(name.c_str(), solveOnce, solver, workers, tasks)->Unit(benchmark::kMicrosecond);
    }
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
