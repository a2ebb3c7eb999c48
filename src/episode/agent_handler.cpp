#include "workcell/episode/agent_handler.hpp"

#include "workcell/bt/errors.hpp"
#include "workcell/episode/allocation.hpp"

namespace workcell::episode {

AgentHandler::AgentHandler(std::string name, bt::NodeConfig config, EpisodeContext* context)
    : ConditionNode(std::move(name), std::move(config)), ctx_(context) {}

bt::PortsList AgentHandler::providedPorts() {
  return {bt::InputPort<std::string>("task", "the task whose allocation to read"),
          bt::InputPort<Allocation>("allocation", "{@allocation}", "the RoleAllocator's output")};
}

bt::NodeStatus AgentHandler::tick() {
  if (ctx_ == nullptr) throw bt::LogicError("AgentHandler '" + name() + "' has no episode to run in");
  auto task = getInput<std::string>("task");
  auto allocation = getInput<Allocation>("allocation");
  if (!task) throw bt::RuntimeError(task.error());
  if (!allocation) throw bt::RuntimeError(allocation.error());
  const int index = ctx_->workerIndex(allocation->workerOf(*task));
  const job::Worker* worker = index < 0 ? nullptr : &ctx_->job().workers[static_cast<std::size_t>(index)];
  if (worker == nullptr) {
    throw bt::LogicError("AgentHandler '" + name() + "': task '" + *task + "' is not allocated");
  }
  return worker->kind == job::WorkerKind::kRobot ? bt::NodeStatus::kSuccess : bt::NodeStatus::kFailure;
}

}  // namespace workcell::episode
