#include "workcell/bt/decorators/force_failure_node.hpp"

namespace workcell::bt {

NodeStatus ForceFailureNode::tick() {
  setStatus(NodeStatus::kRunning);
  const NodeStatus s = child_->executeTick();
  if (s == NodeStatus::kIdle) throw LogicError("[" + name() + "]: the child returned IDLE");
  if (isCompleted(s)) {
    resetChild();
    return NodeStatus::kFailure;
  }
  return s;
}

}  // namespace workcell::bt
