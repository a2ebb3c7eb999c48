#pragma once

#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace workcell::alloc {

/// How a makespan minimisation ended.
///
/// kOptimal: the makespan is proven minimal. kInfeasible: some task has no capable worker (no
/// assignment exists). kTimeLimit: the time limit was reached first; the best assignment found is
/// returned, which need not be optimal.
enum class MakespanStatus { kOptimal, kInfeasible, kTimeLimit };

/// "optimal", "infeasible" or "time limit".
std::string_view toString(MakespanStatus status);

/// What minimiseMakespan may spend.
struct MakespanOptions {
  /// Wall-clock seconds for the whole solve (> 0; infinity for none). Only an answer reached within it
  /// is reproducible: one that stopped at the limit depends on the machine.
  double time_limit = 60;
};

/// The answer of minimiseMakespan.
///
/// Among the assignments of minimal makespan, the one returned also has the least total work (the sum of
/// the chosen durations), when that second solve ends within the time limit; GLPK being deterministic,
/// the same input gives the same assignment on every run.
struct MakespanSolution {
  MakespanStatus status = MakespanStatus::kOptimal;
  /// The largest worker load of worker_of_task (summed in task order); NaN when infeasible.
  double makespan = std::numeric_limits<double>::quiet_NaN();
  /// max(max_j min_i d_ij, sum_j min_i d_ij / N): no assignment does better; NaN when infeasible.
  double lower_bound = std::numeric_limits<double>::quiet_NaN();
  /// The worker of each task, size L; all -1 when infeasible.
  std::vector<int> worker_of_task;
  /// The tasks no worker can do, ascending.
  std::vector<int> uncoverable_tasks;
  /// Why the status is not kOptimal; empty when it is.
  std::string message;
};

/// Minimises the makespan of L tasks on N unrelated workers (R||Cmax): each task goes to one capable
/// worker, a worker's load is the sum of its tasks' durations, the makespan is the largest load.
///
/// duration holds d_ij for N workers x L tasks, worker-major (duration[i * L + j]); NaN means worker i
/// cannot do task j. Solved as a MILP with GLPK (binary x_ij, sum_i x_ij = 1, sum_j d_ij x_ij <= C, minimise
/// C, C bounded below by lower_bound), silently. L = 0 gives makespan 0. Throws std::invalid_argument
/// when N < 1, L < 0, the size is not N*L, a duration is negative or infinite, or the time limit is not
/// positive. GLPK keeps global state: do not call from several threads at once.
MakespanSolution minimiseMakespan(int workers, int tasks, const std::vector<double>& duration,
                                  const MakespanOptions& options = {});

}  // namespace workcell::alloc
