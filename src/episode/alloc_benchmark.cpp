#include "workcell/episode/alloc_benchmark.hpp"
#include "workcell/episode/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <stdexcept>

#include "workcell/episode/episode.hpp"
#include "workcell/episode/nodes.hpp"

namespace workcell::episode {

namespace {
// "a17", "w3" (appended in steps: GCC 12 warns falsely on "a" + std::to_string(n))
std::string numbered(char prefix, int n) {
  std::string s(1, prefix);
  s += std::to_string(n);
  return s;
}
}  // namespace

job::Job makeAllocBenchJob(const std::string& experiment, int n, unsigned seed) {
  std::vector<int> groups;
  int workers = 4;
  if (experiment == "series") groups.assign(static_cast<std::size_t>(n), 1);
  else if (experiment == "parallel") groups = {n};
  else if (experiment == "workers") {
    groups = kWorkersExperimentGroups;
    workers = n;
  } else {
    throw std::invalid_argument("unknown experiment '" + experiment + "'; expected series, parallel or workers");
  }
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> cost(5.0, 80.0);
  job::Job job;
  job.name = experiment;
  job.name += '-';
  job.name += std::to_string(n);
  for (int i = 0; i < workers; ++i) {
    job::Worker w;
    w.name = numbered('w', i + 1);
    w.kind = job::WorkerKind::kRobot;
    job.workers.push_back(w);
  }
  int next = 1;
  for (int size : groups) {
    std::vector<std::string> group;
    for (int k = 0; k < size; ++k) {
      job::Task t;
      t.name = numbered('a', next++);
      for (const auto& w : job.workers) {
        t.duration[w.name] = 0;  // the action takes no time: only planning is measured
        t.cost[w.name] = std::round(cost(rng));
      }
      group.push_back(t.name);
      job.tasks.push_back(std::move(t));
    }
    job.groups.push_back(std::move(group));
  }
  return job;
}

std::vector<AllocBenchPoint> runAllocBenchmark(const std::vector<std::string>& experiments,
                                               const std::vector<int>& sizes,
                                               const std::vector<alloc::SolverChoice>& solvers, int reps,
                                               const std::function<void(int, int)>& progress) {
  std::vector<AllocBenchPoint> points;
  const int total = static_cast<int>(experiments.size() * sizes.size() * solvers.size());
  for (const auto& experiment : experiments) {
    for (alloc::SolverChoice solver : solvers) {
      for (int n : sizes) {
        const job::Job job = makeAllocBenchJob(experiment, n, 1000u + static_cast<unsigned>(n));
        // the XML is parsed once; building the tree from it is part of what is timed
        const bt::TreeDocument doc = standardTree(job);
        EpisodeOptions options;
        options.policy = "remaining";
        options.solver = solver;
        AllocBenchPoint p;
        p.experiment = experiment;
        p.n = n;
        p.solver = solverName(solver);
        p.reps = reps;
        p.min_ms = 1e300;
        double sum = 0;
        double build_sum = 0;
        // one untimed warm-up run, so that the first timed repetition does not pay for cold caches
        {
          Episode warm_up(job, doc, options);
          warm_up.run();
        }
        for (int r = 0; r < reps; ++r) {
          using Clock = std::chrono::steady_clock;
          const auto t0 = Clock::now();
          Episode episode(job, doc, options);
          // the clock runs from the initialised tree until every action has started (and, taking no
          // time, ended); building the nodes is timed apart
          const auto t1 = Clock::now();
          episode.run();
          const auto t2 = Clock::now();
          const RunResult result = episode.result();
          if (!result.success) throw std::runtime_error(job.name + ": the benchmark episode failed: " + result.failure());
          const double ms = std::chrono::duration<double, std::milli>(t2 - t1).count();
          build_sum += std::chrono::duration<double, std::milli>(t1 - t0).count();
          sum += ms;
          p.min_ms = std::min(p.min_ms, ms);
          p.max_ms = std::max(p.max_ms, ms);
          p.solves = result.solves;
        }
        p.mean_ms = sum / reps;
        p.build_ms = build_sum / reps;
        points.push_back(p);
        if (progress) progress(static_cast<int>(points.size()), total);
      }
    }
  }
  return points;
}

LinearFit fitLine(const std::vector<AllocBenchPoint>& points) {
  LinearFit fit;
  const double n = static_cast<double>(points.size());
  if (points.size() < 2) return fit;
  double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  for (const auto& p : points) {
    sx += p.n;
    sy += p.mean_ms;
    sxx += static_cast<double>(p.n) * p.n;
    sxy += p.n * p.mean_ms;
    syy += p.mean_ms * p.mean_ms;
  }
  const double den = n * sxx - sx * sx;
  if (den == 0) return fit;
  fit.slope = (n * sxy - sx * sy) / den;
  fit.intercept = (sy - fit.slope * sx) / n;
  const double ss_tot = syy - sy * sy / n;
  double ss_res = 0;
  for (const auto& p : points) {
    const double e = p.mean_ms - (fit.intercept + fit.slope * p.n);
    ss_res += e * e;
  }
  fit.r2 = ss_tot > 0 ? 1 - ss_res / ss_tot : 1;
  return fit;
}

int plateauStart(const std::vector<AllocBenchPoint>& points, double tolerance) {
  if (points.empty()) return 0;
  const double last = points.back().mean_ms;
  int start = points.back().n;
  for (auto it = points.rbegin(); it != points.rend(); ++it) {
    if (std::abs(it->mean_ms - last) > tolerance * last) break;
    start = it->n;
  }
  return start;
}

}  // namespace workcell::episode
