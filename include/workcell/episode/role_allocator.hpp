#pragma once

#include <optional>
#include <string>
#include <vector>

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

  EpisodeContext* ctx_;
  std::vector<std::string> tasks_;
  std::vector<char> started_;
  // c_ij of each child's task for each worker, NaN where the worker cannot do it (resolved once)
  std::vector<double> costs_;
  // the shared allocation map of the output port's blackboard entry, updated in place
  std::shared_ptr<Allocation::Map> allocation_;
  // the worker index each child's task is allocated to (-1: none), mirrored into allocation_ on change
  std::vector<int> assigned_;
  // the children not started, in the order they may start (the last solve's order)
  std::vector<std::size_t> start_order_;
  // the time and the episode's change count at the last solve: with neither changed, the result cannot
  double last_solve_time_ = -1;
  std::uint64_t last_solve_changes_ = 0;
};

}  // namespace workcell::episode
