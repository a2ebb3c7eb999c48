#pragma once

#include <functional>
#include <string>
#include <vector>

#include "workcell/alloc/solver.hpp"
#include "workcell/job/job.hpp"

namespace workcell::episode {

/// The reference's computational-cost experiments (docs/method.md section 6.1): "series", "parallel", "workers".
inline const std::vector<std::string> kAllocExperiments = {"series", "parallel", "workers"};

/// The x axis of the reference's figure.
inline const std::vector<int> kAllocBenchSizes = {1, 3, 5, 10, 15, 20, 25, 35, 45, 60, 80, 100};

/// The group sizes of the fixed tree of the "workers" experiment: 11 RoleAllocators, 100 tasks.
inline const std::vector<int> kWorkersExperimentGroups = {12, 8, 10, 12, 8, 10, 12, 8, 10, 5, 5};

/// A job for one point of an experiment: n tasks in series (n groups of one), in parallel (one group of n),
/// or n workers on the fixed tree. Costs are seeded random durations (5-80 s); the tasks themselves take
/// no time, so an episode measures planning and allocation only.
job::Job makeAllocBenchJob(const std::string& experiment, int n, unsigned seed);

/// One measured point.
struct AllocBenchPoint {
  std::string experiment;
  int n = 0;
  std::string solver;
  int reps = 0;
  double mean_ms = 0, min_ms = 0, max_ms = 0;
  int solves = 0;  // MILPs solved in one repetition
  double build_ms = 0;  // mean time to build the tree's nodes from the parsed XML, not part of mean_ms
};

/// Runs each experiment at each size with each solver: the wall time from the initialised tree (nodes
/// built) until every action has started and the tree has finished, repeated reps times. The repetitions
/// go round all points in turn, so that drift in the machine's speed falls on every point alike, and
/// each timed run follows an untimed warm-up run of its own point. progress(done, reps) is called after
/// each round.
std::vector<AllocBenchPoint> runAllocBenchmark(const std::vector<std::string>& experiments,
                                               const std::vector<int>& sizes,
                                               const std::vector<alloc::SolverChoice>& solvers, int reps,
                                               const std::function<void(int, int)>& progress = {});

/// Least-squares slope (ms per unit of n) and R^2 of mean_ms against n.
struct LinearFit {
  double slope = 0, intercept = 0, r2 = 0;
};
LinearFit fitLine(const std::vector<AllocBenchPoint>& points);

/// The smallest n from which every later point stays within tolerance of the last point's mean.
int plateauStart(const std::vector<AllocBenchPoint>& points, double tolerance = 0.2);

}  // namespace workcell::episode
