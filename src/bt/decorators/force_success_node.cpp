#include "workcell/bt/decorators/force_success_node.hpp"

namespace workcell::bt {

NodeStatus ForceSuccessNode::tick() {
  setStatus(NodeStatus::kRunning);
  const NodeStatus s = child_->executeTick();
  if (s == NodeStatus::kIdle) throw LogicError("[" + name() + "]: the child returned IDLE");
  if (isCompleted(s)) {
    resetChild();
    return NodeStatus::kSuccess;
  }
  return s;
}

}  // namespace workcell::bt
