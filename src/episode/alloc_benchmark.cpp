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
  // every point's job and tree, built once; the XML is parsed once, building the tree from it is timed
  struct Setup {
    job::Job job;
    bt::TreeDocument doc;
    RunSpec options;
    AllocBenchPoint point;
    double sum = 0, build_sum = 0;
  };
  std::vector<Setup> setups;
  setups.reserve(experiments.size() * sizes.size() * solvers.size());
  for (const auto& experiment : experiments) {
    for (alloc::SolverChoice solver : solvers) {
      for (int n : sizes) {
        Setup& s = setups.emplace_back();
        s.job = makeAllocBenchJob(experiment, n, 1000u + static_cast<unsigned>(n));
        s.doc = standardTree(s.job);
        s.options.policy = "remaining";
        s.options.solver = solver;
        s.point.experiment = experiment;
        s.point.n = n;
        s.point.solver = solverName(solver);
        s.point.reps = reps;
        s.point.min_ms = 1e300;
      }
    }
  }
  // Repetitions go round every point in turn: a slow spell of a shared machine then falls on every
  // point alike, so the ratios between points (the figure's shape) hold even when absolute times drift.
  // Each timed run follows an untimed one of the same point, so that it finds the caches as a run
  // repeated back to back would, not as the previous point (a glpk episode, say) left them.
  for (int r = 0; r < reps; ++r) {
    for (Setup& s : setups) {
      {
        Episode warm_up(s.job, s.doc, s.options);
        warm_up.run();
      }
      using Clock = std::chrono::steady_clock;
      const auto t0 = Clock::now();
      Episode episode(s.job, s.doc, s.options);
      // the clock runs from the initialised tree until every action has started (and, taking no
      // time, ended); building the nodes is timed apart
      const auto t1 = Clock::now();
      episode.run();
      const auto t2 = Clock::now();
      const RunResult result = episode.result();
      if (!result.success) throw std::runtime_error(s.job.name + ": the benchmark episode failed: " + result.failure());
      const double ms = std::chrono::duration<double, std::milli>(t2 - t1).count();
      s.build_sum += std::chrono::duration<double, std::milli>(t1 - t0).count();
      s.sum += ms;
      s.point.min_ms = std::min(s.point.min_ms, ms);
      s.point.max_ms = std::max(s.point.max_ms, ms);
      s.point.solves = result.solves;
    }
    if (progress) progress(r + 1, reps);
  }
  std::vector<AllocBenchPoint> points;
  points.reserve(setups.size());
  for (Setup& s : setups) {
    s.point.mean_ms = s.sum / reps;
    s.point.build_ms = s.build_sum / reps;
    points.push_back(s.point);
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
