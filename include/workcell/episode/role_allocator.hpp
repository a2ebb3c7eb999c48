#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "workcell/alloc/availability_policy.hpp"
#include "workcell/alloc/problem.hpp"
#include "workcell/alloc/solver.hpp"
#include "workcell/bt/tree_node.hpp"
#include "workcell/episode/allocation.hpp"
#include "workcell/episode/episode_context.hpp"

namespace workcell::episode {

/// The Role Allocator of docs/method.md section 3.1: a control node over one PAH child per task that may run in
/// parallel. Each tick it allocates the not-yet-started tasks by solving the MILP of section 4 over all
/// workers, writes the allocation to its output port, starts the children whose worker is free, polls the
/// running ones, and fails as soon as one child fails. A task allocated to a busy worker waits and is
/// allocated again at the next tick.
class RoleAllocator : public bt::ControlNode {
 public:
  RoleAllocator(std::string name, bt::NodeConfig config, EpisodeContext* context);
  static bt::PortsList providedPorts();
  void halt() override;

 protected:
  bt::NodeStatus tick() override;

 private:
  // the task of each child, from the tasks port or the children's task remapping
  void resolveTasks();
  // solves for the tasks not started yet; false when the episode must fail
  bool allocate();
  // finds or creates the allocation map behind the output port
  void bindAllocation();
  bt::NodeStatus fail(const std::string& reason);
  // ticks child k and records its state; the failure's sentence when it failed
  std::optional<std::string> tickChild(std::size_t k);
  // whether worker i's cost is the executor's estimate (costs: estimate, a robot)
  bool estimated(int worker) const;
  // for each worker of the job, why it cannot do task: not capable, or the executor's reason
  std::string whyNobody(const std::string& task) const;
  // builds problem_ for the children `tasks` with these budget limits
  void applySolution(const alloc::Problem& problem, const alloc::Solution& solution, const std::vector<int>& pending,
                     const std::vector<alloc::WorkerAvailability>& availability, exec::Allocated& e);
  void buildProblem(const std::vector<int>& tasks, const std::vector<double>& limits);
  // sets availability_ from the worker board and the executor's observed progress
  void updateAvailability();

  EpisodeContext* ctx_;
  std::vector<std::string> tasks_;
  // the job's index of each child's task
  std::vector<std::size_t> task_index_;
  std::vector<char> started_;
  // c_ij of each child's task for each worker, NaN where the worker cannot do it (resolved once): the
  // episode's row of the task, or, where an executor's estimate stands for a cost, a row of estimates_
  std::vector<const double*> cost_rows_;
  std::vector<double> estimates_;
  // the children in the order of their task names: a solve's tasks are the not-started ones in this order
  std::vector<std::size_t> by_name_;
  // the shared allocation map of the output port's blackboard entry, updated in place
  std::shared_ptr<Allocation::Map> allocation_;
  // the worker index each child's task is allocated to (-1: none), mirrored into allocation_ on change
  std::vector<int> assigned_;
  // the children not started, in the order they may start (the last solve's order)
  std::vector<std::size_t> start_order_;
  // the time and the episode's change count at the last solve: with neither changed, the result cannot
  double last_solve_time_ = -1;
  std::uint64_t last_solve_changes_ = 0;
  // the last solve's problem, its tasks (children) and budget limits: while these stand, only the g_i
  // differ, and the policy sets every g_i, so the problem is kept
  std::optional<alloc::Problem> problem_;
  std::vector<int> problem_tasks_;
  std::vector<double> problem_limits_;
  // what the solver knows of each worker; only the entries of the workers in marked_ (ascending) differ
  // from a free worker's, so a solve updates the busy ones, not all
  std::vector<alloc::WorkerAvailability> availability_;
  std::vector<std::size_t> marked_;
};

}  // namespace workcell::episode
