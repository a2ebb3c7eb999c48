#include "workcell/bt/decorators/delay_node.hpp"

namespace workcell::bt {

NodeStatus DelayNode::tick() {
  if (!started_) {
    auto msec = getInput<unsigned>("delay_msec");
    if (!msec) throw RuntimeError(msec.error());
    started_ = true;
    due_ = now() + *msec / 1000.0;
    setStatus(NodeStatus::kRunning);
  }
  if (now() < due_) {
    requestWakeUp(due_);
    return NodeStatus::kRunning;
  }
  const NodeStatus s = child_->executeTick();
  if (isCompleted(s)) {
    started_ = false;
    resetChild();
  }
  return s;
}

void DelayNode::halt() {
  started_ = false;
  DecoratorNode::halt();
}

}  // namespace workcell::bt
