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

#include <sys/resource.h>

#include <thread>

#include "workcell/episode/alloc_benchmark.hpp"
#include "workcell/episode/sweep.hpp"
#include "workcell/job/job.hpp"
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
    if (tty) std::fprintf(stderr, "\rbench alloc: repetition %d/%d of every point", done, total);
  });
  const double sweep_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (tty) std::fprintf(stderr, "\r%60s\r", "");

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

struct SweepBenchArgs {
  std::string job = "jobs/paper-table2";
  std::string physics_job = "jobs/kitting";
  int episodes = 4000;
  int physics_episodes = 4;
  bool nominal_only = false;
};

// the peak resident memory of the process so far, in MB
double peakMegabytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

// CPU seconds the process has used so far (every thread, user and system)
double cpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

struct Throughput {
  double per_second = 0;    // episodes per wall second
  double cpu_ms = 0;        // CPU milliseconds per episode, all threads together
};

// a sweep of `episodes` episodes (seeds 1..episodes, one policy) on `threads`
Throughput sweepRate(const job::Job& job, const std::string& executor, int episodes, int threads) {
  episode::SweepSpec spec;
  spec.jobs = {&job};
  spec.policies = {"remaining"};
  spec.seeds = episode::parseSeedList("1-" + std::to_string(episodes));
  spec.executor = executor;
  spec.threads = threads;
  spec.cancel = &cancelFlag();
  const auto keys = episode::sweepKeys(spec);
  int failed = 0;
  const double cpu0 = cpuSeconds();
  const auto t0 = std::chrono::steady_clock::now();
  episode::runSweep(spec, keys, [&](const episode::SweepKey&, episode::SweepRow row) { failed += row.status != episode::RowStatus::kSuccess; });
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = cpuSeconds() - cpu0;
  if (failed > 0) std::printf("  (%d of %d episodes failed)\n", failed, episodes);
  return {static_cast<double>(episodes) / wall, 1000.0 * cpu / episodes};
}

// what the machine itself gives two threads: independent arithmetic on 1 and on 2 threads, in one run
double machineSpeedUp() {
  auto spin = [](long n) {
    volatile double x = 0;
    for (long i = 0; i < n; ++i) x = x + static_cast<double>(i) * 0.5;
  };
  constexpr long kWork = 200'000'000;
  auto t0 = std::chrono::steady_clock::now();
  spin(kWork);
  spin(kWork);
  const double one = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  t0 = std::chrono::steady_clock::now();
  std::thread other(spin, kWork);
  spin(kWork);
  other.join();
  const double two = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return one / two;
}

void printScaling(const char* what, const Throughput& one, const Throughput& two, double machine, const char* target) {
  std::printf("  %s, 1 thread : %9.2f episodes/s  (%.3f ms per episode, %.3f CPU ms)\n", what, one.per_second,
              1000.0 / one.per_second, one.cpu_ms);
  std::printf("  %s, 2 threads: %9.2f episodes/s  speed-up %.2fx (target %s); CPU ms per episode %.3f (%.2fx of 1 thread)\n",
              what, two.per_second, two.per_second / one.per_second, target, two.cpu_ms, two.cpu_ms / one.cpu_ms);
  std::printf("  %s: speed-up over what the machine gives two threads: %.2f\n", what, two.per_second / one.per_second / machine);
}

int benchSweep(const SweepBenchArgs& a) {
  const job::Job job = job::loadJob(a.job);
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  std::printf("bench sweep: %s, nominal executor, policy remaining, %u cores\n", a.job.c_str(), cores);
  // memory first, on a fresh process: a sweep keeps rows, never episodes
  episode::SweepSpec spec;
  spec.jobs = {&job};
  spec.policies = {"remaining"};
  spec.executor = "nominal";
  spec.threads = 1;
  // kept as `workcell sweep` keeps them, in a list sized for the whole sweep
  std::vector<episode::SweepRow> rows;
  rows.reserve(10000);
  auto keep = [&](const episode::SweepKey&, episode::SweepRow row) { rows.push_back(std::move(row)); };
  spec.seeds = episode::parseSeedList("1-100");
  episode::runSweep(spec, episode::sweepKeys(spec), keep);
  const double after100 = peakMegabytes();
  spec.seeds = episode::parseSeedList("101-10000");
  episode::runSweep(spec, episode::sweepKeys(spec), keep);
  const double after10000 = peakMegabytes();
  std::printf("  peak memory: %.1f MB after 100 episodes, %.1f MB after 10,000 (ratio %.3f, target <= 1.10)\n",
              after100, after10000, after10000 / after100);
  rows.clear();
  rows.shrink_to_fit();

  const double machine = machineSpeedUp();
  std::printf("  the machine: independent arithmetic on 2 threads runs %.2fx as fast as on 1 (the ceiling here)\n", machine);
  const Throughput one = sweepRate(job, "nominal", a.episodes, 1);
  const Throughput two = sweepRate(job, "nominal", a.episodes, 2);
  printScaling("nominal", one, two, machine, ">= 1.8x");
  if (a.nominal_only) return 0;
  if (!episode::defaultRegistry().has("physics")) {
    std::printf("physics: this build has no physics executor; skipped\n");
    return 0;
  }
  const job::Job physics = job::loadJob(a.physics_job);
  std::printf("bench sweep: %s, physics executor, %d episodes per run\n", a.physics_job.c_str(), a.physics_episodes);
  (void)sweepRate(physics, "physics", 1, 1);  // warm-up: the compiled scene is cached
  const Throughput p1 = sweepRate(physics, "physics", a.physics_episodes, 1);
  const Throughput p2 = sweepRate(physics, "physics", a.physics_episodes, 2);
  printScaling("physics", p1, p2, machine, ">= 1.7x");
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

  auto sweep_args = std::make_shared<SweepBenchArgs>();
  auto* sweep_cmd = bench->add_subcommand(
      "sweep", "Episodes per second of a sweep on 1 and 2 threads (nominal and physics), and its memory");
  sweep_cmd->add_option("--job", sweep_args->job, "the nominal job")->check(CLI::ExistingDirectory)->capture_default_str();
  sweep_cmd->add_option("--physics-job", sweep_args->physics_job, "the physics job")->capture_default_str();
  sweep_cmd->add_option("--episodes", sweep_args->episodes, "nominal episodes per run")
      ->check(CLI::Range(10, 10000000))
      ->capture_default_str();
  sweep_cmd->add_option("--physics-episodes", sweep_args->physics_episodes, "physics episodes per run")
      ->check(CLI::Range(2, 1000))
      ->capture_default_str();
  sweep_cmd->add_flag("--nominal-only", sweep_args->nominal_only, "skip the physics part");
  sweep_cmd->callback([sweep_args] { guarded([&] { return benchSweep(*sweep_args); }); });
}

}  // namespace workcell::cli
