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
#include "workcell/report/plot.hpp"
#ifdef WORKCELL_HAS_SIM
#include <sys/resource.h>

#include "workcell/job/job.hpp"
#include "workcell/render/frame_recorder.hpp"
#include "workcell/render/renderer.hpp"
#include "workcell/sim/physics_executor.hpp"
#endif

namespace workcell::cli {

namespace fs = std::filesystem;

namespace {

struct BenchArgs {
  int reps = 10;
  std::string solver = "auto";
  std::string out = "out/bench-alloc";
  std::vector<int> sizes = episode::kAllocBenchSizes;
  std::vector<std::string> experiments = episode::kAllocExperiments;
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
  const fs::path out = a.out;
  episode::writeFolderAtomically(out, [&](const fs::path& tmp) {
    std::ofstream(tmp / "alloc.csv") << csv.str();
    std::ofstream(tmp / "alloc.svg") << report::linePlotSvg(series, opts);
  });
  std::printf("wrote %s, alloc.svg\n", (out / "alloc.csv").c_str());
  return 0;
}

#ifdef WORKCELL_HAS_SIM
// the physics episode against a bare loop of mj_step on the same compiled model for as many steps
int benchPhysics(const std::string& job_path) {
  using Clock = std::chrono::steady_clock;
  const job::Job job = job::loadJob(job_path);
  const bt::TreeDocument tree = episode::loadJobTree(job);
  episode::EpisodeOptions options;
  options.executor = "physics";
  auto executor = std::make_unique<sim::PhysicsExecutor>(job);
  sim::PhysicsExecutor* physics = executor.get();
  const auto t0 = Clock::now();
  episode::Episode ep(job, tree, options, std::move(executor));
  ep.run();
  const double episode_s = std::chrono::duration<double>(Clock::now() - t0).count();
  const long steps = physics->steps();
  const double sim_s = steps * physics->model()->opt.timestep;
  const auto result = ep.finish();

  sim::PhysicsExecutor bare(job);
  const auto t1 = Clock::now();
  for (long k = 0; k < steps; ++k) mj_step(bare.model(), bare.data());
  const double bare_s = std::chrono::duration<double>(Clock::now() - t1).count();

  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf("job %s: %s, %ld physics steps, %.2f s simulated\n", job.name.c_str(),
              result.success ? "success" : "FAILURE", steps, sim_s);
  std::printf("  physics episode (tree, allocation, control, IK, physics): %.3f s wall\n", episode_s);
  std::printf("  bare mj_step loop, same model, same steps:               %.3f s wall\n", bare_s);
  std::printf("  ratio episode / bare: %.2f (target < 1.3)\n", episode_s / bare_s);
  std::printf("  inside the episode: mj_step %.3f s, everything else %.3f s (%.0f%% of the physics)\n",
              physics->physicsSeconds(), episode_s - physics->physicsSeconds(),
              100 * (episode_s - physics->physicsSeconds()) / physics->physicsSeconds());
  std::printf("  real-time factor of the episode: %.1f\n", sim_s / episode_s);
  std::printf("  peak memory: %.1f MB (target < 200 MB)\n", usage.ru_maxrss / 1024.0);
  return result.success ? 0 : 1;
}

// the default episode without rendering, with rendering, and rendering alone, in one run
int benchRender(const std::string& job_path, double fps, const std::string& size_text) {
  using Clock = std::chrono::steady_clock;
  const auto size = render::parseSize(size_text);
  if (!size) throw std::runtime_error("--size: expected WIDTHxHEIGHT, found '" + size_text + "'");
  const job::Job job = job::loadJob(job_path);
  const bt::TreeDocument tree = episode::loadJobTree(job);
  episode::EpisodeOptions options;
  options.executor = "physics";
  const auto frames_dir = std::filesystem::temp_directory_path() / "workcell_bench_render";

  auto timeEpisode = [&](bool rendering, int* frames) {
    auto executor = std::make_unique<sim::PhysicsExecutor>(job);
    sim::PhysicsExecutor* ex = executor.get();
    std::unique_ptr<render::FrameRecorder> recorder;
    if (rendering) {
      render::RecorderOptions ro;
      ro.dir = frames_dir.string();
      ro.width = size->first;
      ro.height = size->second;
      ro.fps = fps;
      recorder = std::make_unique<render::FrameRecorder>(ex->model(), ro);
      ex->setStepObserver([r = recorder.get()](const mjData* d, double t) {
        if (r->due(t)) r->offer(d, t, "bench");
      });
    }
    const auto t0 = Clock::now();
    if (recorder) recorder->offer(ex->data(), 0, "bench");
    episode::Episode ep(job, tree, options, std::move(executor));
    ep.run();
    if (recorder) {
      recorder->finish(ex->data(), ex->clock().now(), "bench");
      if (frames != nullptr) *frames = recorder->framesWritten();
    }
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    (void)ep.finish();
    return s;
  };
  int frames = 0;
  const double sim_alone = timeEpisode(false, nullptr);
  const double both = timeEpisode(true, &frames);

  // rendering alone: the same number of frames of one state, rendered and written the same way
  sim::PhysicsExecutor still(job);
  render::RecorderOptions ro;
  ro.dir = frames_dir.string();
  ro.width = size->first;
  ro.height = size->second;
  ro.fps = fps;
  double render_alone = 0;
  {
    const auto t0 = Clock::now();
    render::FrameRecorder recorder(still.model(), ro);
    for (int k = 0; k < frames; ++k) recorder.offer(still.data(), k / fps, "bench");
    recorder.finish(still.data(), (frames - 1) / fps, "bench");
    render_alone = std::chrono::duration<double>(Clock::now() - t0).count();
  }
  std::filesystem::remove_all(frames_dir);
  const double larger = std::max(sim_alone, render_alone);
  std::printf("job %s, %d frames of %dx%d at %.1f fps of simulation time\n", job.name.c_str(), frames, size->first,
              size->second, fps);
  std::printf("  episode without rendering: %.3f s\n", sim_alone);
  std::printf("  rendering alone:           %.3f s (%.1f frames/s, PNGs written)\n", render_alone, frames / render_alone);
  std::printf("  episode with rendering:    %.3f s = %.2f x the larger of the two (target <= 1.2)\n", both,
              both / larger);
  return 0;
}
#endif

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
  alloc_cmd->callback([args] {
    int code = 0;
    try {
      code = benchAlloc(*args);
    } catch (const std::exception& e) {
      std::cerr << "bench alloc: " << e.what() << "\n";
      code = 1;
    }
    throw CLI::RuntimeError(code);
  });
#ifdef WORKCELL_HAS_SIM
  auto job_path = std::make_shared<std::string>("jobs/kitting");
  auto* physics_cmd = bench->add_subcommand("physics", "Wall time of a physics episode against a bare mj_step loop");
  physics_cmd->add_option("JOB", *job_path, "job folder with a physics workcell")->capture_default_str();
  physics_cmd->callback([job_path] {
    int code = 0;
    try {
      code = benchPhysics(*job_path);
    } catch (const std::exception& e) {
      std::cerr << "bench physics: " << e.what() << "\n";
      code = 2;
    }
    throw CLI::RuntimeError(code);
  });
  auto render_job = std::make_shared<std::string>("jobs/kitting");
  auto render_fps = std::make_shared<double>(10);
  auto render_size = std::make_shared<std::string>("640x480");
  auto* render_cmd = bench->add_subcommand("render", "The default episode without rendering, with it, and rendering alone");
  render_cmd->add_option("JOB", *render_job, "job folder with a physics workcell")->capture_default_str();
  render_cmd->add_option("--fps", *render_fps, "frames per second of simulation time")->capture_default_str();
  render_cmd->add_option("--size", *render_size, "frame size")->capture_default_str();
  render_cmd->callback([render_job, render_fps, render_size] {
    int code = 0;
    try {
      code = benchRender(*render_job, *render_fps, *render_size);
    } catch (const std::exception& e) {
      std::cerr << "bench render: " << e.what() << "\n";
      code = 2;
    }
    throw CLI::RuntimeError(code);
  });
#endif
}

}  // namespace workcell::cli
