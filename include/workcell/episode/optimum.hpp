#pragma once

#include <limits>
#include <map>
#include <string>
#include <vector>

#include "workcell/alloc/makespan.hpp"
#include "workcell/job/job.hpp"

namespace workcell::episode {

/// The offline optimum of one group: the least makespan of its tasks over the job's workers at nominal
/// durations (each task to one capable worker, a worker's tasks back to back).
struct GroupOptimum {
  std::string name;                ///< "group1", "group2", ... as in standardTree
  std::vector<std::string> tasks;  ///< the group's tasks, in the order the job lists them
  alloc::MakespanStatus status = alloc::MakespanStatus::kOptimal;
  /// Seconds; the best found at a time limit; NaN when infeasible.
  double optimum = std::numeric_limits<double>::quiet_NaN();
  /// Task -> worker of an optimal schedule (empty when infeasible).
  std::map<std::string, std::string> assignment;
  /// Why the status is not optimal, naming the tasks no worker can do; empty when optimal.
  std::string message;
};

/// The offline optimum of a job whose groups run in sequence: the sum of its groups' optima.
///
/// Budgets are not modelled: with budgets the total is a lower bound of what a schedule can reach.
struct JobOptimum {
  std::vector<GroupOptimum> groups;  ///< in job order
  /// Sum of the groups' optima, seconds; NaN when a group has no solution.
  double total = std::numeric_limits<double>::quiet_NaN();
  /// True when every group's optimum is proven (none stopped at the time limit, none infeasible).
  bool proven() const;
};

/// The offline optimum of the job at its nominal durations (Task::duration), group by group, each
/// solved by alloc::minimiseMakespan with that time limit per group.
JobOptimum jobOptimum(const job::Job& job, const alloc::MakespanOptions& options = {});

}  // namespace workcell::episode
