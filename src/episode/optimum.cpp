#include "workcell/episode/optimum.hpp"

#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace workcell::episode {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

bool JobOptimum::proven() const {
  for (const auto& g : groups) {
    if (g.status != alloc::MakespanStatus::kOptimal) return false;
  }
  return true;
}

JobOptimum jobOptimum(const job::Job& job, const alloc::MakespanOptions& options) {
  JobOptimum out;
  out.total = 0;
  const int n = static_cast<int>(job.workers.size());
  for (std::size_t g = 0; g < job.groups.size(); ++g) {
    GroupOptimum group;
    group.name = "group" + std::to_string(g + 1);
    group.tasks = job.groups[g];
    const int l = static_cast<int>(group.tasks.size());

    // the nominal duration of every pair, worker-major; NaN where the worker cannot do the task
    std::vector<double> duration(static_cast<std::size_t>(n) * static_cast<std::size_t>(l), kNaN);
    std::vector<const job::Task*> tasks;
    for (int j = 0; j < l; ++j) {
      const job::Task* task = job.findTask(group.tasks[static_cast<std::size_t>(j)]);
      tasks.push_back(task);
      if (task == nullptr) continue;  // the loader rejects such a job; here it is a task nobody can do
      for (int i = 0; i < n; ++i) {
        const auto it = task->duration.find(job.workers[static_cast<std::size_t>(i)].name);
        if (it != task->duration.end()) duration[static_cast<std::size_t>(i * l + j)] = it->second;
      }
    }
    if (n == 0) {
      group.status = l == 0 ? alloc::MakespanStatus::kOptimal : alloc::MakespanStatus::kInfeasible;
      group.optimum = l == 0 ? 0.0 : kNaN;
      if (l > 0) group.message = "the job has no workers";
    } else {
      const alloc::MakespanSolution s = alloc::minimiseMakespan(n, l, duration, options);
      group.status = s.status;
      group.optimum = s.makespan;
      if (s.status == alloc::MakespanStatus::kInfeasible) {
        std::string names;
        for (int j : s.uncoverable_tasks)
          names += (names.empty() ? "" : ", ") + group.tasks[static_cast<std::size_t>(j)];
        group.message = "no worker can do " + names;
      } else {
        group.message = s.message;
        for (int j = 0; j < l; ++j) {
          group.assignment[group.tasks[static_cast<std::size_t>(j)]] =
              job.workers[static_cast<std::size_t>(s.worker_of_task[static_cast<std::size_t>(j)])].name;
        }
      }
    }
    out.total += group.optimum;  // NaN from an infeasible group stays NaN
    out.groups.push_back(std::move(group));
  }
  return out;
}

}  // namespace workcell::episode
