#include "bench_commands.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "workcell/episode/alloc_benchmark.hpp"
#include "workcell/episode/episode.hpp"
#include "guard.hpp"
#include "workcell/report/output_folder.hpp"
#include "workcell/report/plot.hpp"

namespace workcell::cli {

namespace fs = std::filesystem;

namespace {

struct BenchArgs {
  int reps = 10;
  std::string solver = "auto";
  std::string out = "out/bench-alloc";
  std::vector<int> sizes = episode::kAllocBenchSizes;
  std::vector<std::string> experiments = episode::kAllocExperiments;
  bool force = false;
};

std::vector<episode::AllocBenchPoint> select(const std::vector<episode::AllocBenchPoint>& all,
                                             const std::string& experiment, const std::string& solver) {
  std::vector<episode::AllocBenchPoint> out;
  for (const auto& p : all) {
    if (p.experiment == experiment && p.solver == solver) out.push_back(p);
  }
  return out;
}

int benchAlloc(const BenchArgs& a) {
  std::vector<alloc::SolverChoice> solvers;
  if (a.solver == "all") solvers = {alloc::SolverChoice::kLsap, alloc::SolverChoice::kGlpk};
  else solvers = {*alloc::parseSolverChoice(a.solver)};

  // progress on a terminal only
  const bool tty = isatty(STDERR_FILENO) != 0;
  const auto t0 = std::chrono::steady_clock::now();
  const auto points = episode::runAllocBenchmark(a.experiments, a.sizes, solvers, a.reps, [&](int done, int total) {
    if (tty) std::fprintf(stderr, "\rbench alloc: %d/%d points", done, total);
  });
  const double sweep_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (tty) std::fprintf(stderr, "\r%40s\r", "");

  std::ostringstream csv;
  csv << "experiment,n,solver,reps,mean_ms,min_ms,max_ms,solves\n";
  std::printf("experiment  %5s  %-6s %10s %10s %10s %7s %10s\n", "n", "solver", "mean_ms", "min_ms", "max_ms", "solves",
              "build_ms");
  for (const auto& p : points) {
    char line[160];
    std::snprintf(line, sizeof line, "%s,%d,%s,%d,%.6f,%.6f,%.6f,%d\n", p.experiment.c_str(), p.n, p.solver.c_str(),
                  p.reps, p.mean_ms, p.min_ms, p.max_ms, p.solves);
    csv << line;
    std::printf("%-10s  %5d  %-6s %10.4f %10.4f %10.4f %7d %10.4f\n", p.experiment.c_str(), p.n, p.solver.c_str(),
                p.mean_ms, p.min_ms, p.max_ms, p.solves, p.build_ms);
  }

  // the reference's three findings, read off the curves
  std::printf("\nfindings (%d repetitions per point):\n", a.reps);
  std::vector<report::Series> series;
  for (alloc::SolverChoice s : solvers) {
    const std::string name = episode::solverName(s);
    for (const auto& experiment : a.experiments) {
      const auto curve = select(points, experiment, name);
      if (curve.empty()) continue;
      report::Series line;
      line.label = experiment + " (" + name + ")";
      for (const auto& p : curve) {
        line.x.push_back(p.n);
        line.y.push_back(p.mean_ms);
      }
      series.push_back(line);
      if (experiment == "workers") {
        std::printf("  workers  (%s): time stays within 20%% of its final value from n = %d workers\n", name.c_str(),
                    episode::plateauStart(curve));
      } else {
        const auto fit = episode::fitLine(curve);
        std::printf("  %-8s (%s): slope %.5f ms per task, R^2 %.3f\n", experiment.c_str(), name.c_str(), fit.slope,
                    fit.r2);
      }
    }
    const auto ser = select(points, "series", name);
    const auto par = select(points, "parallel", name);
    if (!ser.empty() && !par.empty() && ser.back().n == par.back().n) {
      std::printf("  one MILP of %d tasks vs %d MILPs of one (%s): %.4f ms vs %.4f ms\n", par.back().n, ser.back().n,
                  name.c_str(), par.back().mean_ms, ser.back().mean_ms);
    }
  }
  if (solvers.size() == 2) {
    const auto l = select(points, "parallel", "lsap");
    const auto g = select(points, "parallel", "glpk");
    if (!l.empty() && !g.empty()) {
      std::printf("  parallel at n = %d: glpk %.4f ms, lsap %.4f ms, ratio %.1f\n", l.back().n, g.back().mean_ms,
                  l.back().mean_ms, g.back().mean_ms / l.back().mean_ms);
    }
  }
  std::printf("  whole sweep: %.2f s\n", sweep_s);

  report::PlotOptions opts;
  opts.title = "Time to plan and allocate, until every action has started";
  opts.x_label = "tasks (series, parallel) or workers";
  opts.y_label = "time [ms]";
  opts.log_y = true;
  report::OutputRequest request;
  request.dir = a.out;
  request.force = a.force;
  request.command = commandLine();
  report::OutputFolder out(request);
  out.write("alloc.csv", csv.str());
  out.write("alloc.svg", report::linePlotSvg(series, opts));
  out.commit();
  std::printf("wrote %s, alloc.svg\n", (out.destination() / "alloc.csv").c_str());
  return 0;
}


}  // namespace

void addBenchCommands(CLI::App& app) {
  auto* bench = app.add_subcommand("bench", "Benchmarks that users run on their own machine");
  bench->require_subcommand(1);
  auto args = std::make_shared<BenchArgs>();
  auto* alloc_cmd = bench->add_subcommand(
      "alloc", "The reference's computational-cost experiments: tasks in series, tasks in parallel, workers");
  alloc_cmd->add_option("--reps", args->reps, "repetitions per point")->check(CLI::Range(1, 100000))->capture_default_str();
  alloc_cmd->add_option("--solver", args->solver, "allocation solver; all = glpk and lsap side by side")
      ->check(CLI::IsMember({"auto", "glpk", "lsap", "all"}))
      ->capture_default_str();
  alloc_cmd->add_option("--out", args->out, "output folder")->capture_default_str();
  alloc_cmd->add_option("--sizes", args->sizes, "the x axis (default: the reference's 1..100)")
      ->delimiter(',')
      ->check(CLI::Range(1, 1000));
  alloc_cmd->add_option("--experiments", args->experiments, "which experiments")
      ->delimiter(',')
      ->check(CLI::IsMember({"series", "parallel", "workers"}));
  alloc_cmd->add_flag("--force", args->force, "replace an earlier output of bench alloc");
  alloc_cmd->callback([args] { guarded([&] { return benchAlloc(*args); }); });
}

}  // namespace workcell::cli
