#include "workcell/bt/decorators/timeout_node.hpp"

namespace workcell::bt {

NodeStatus TimeoutNode::tick() {
  if (!started_) {
    auto msec = getInput<unsigned>("msec");
    if (!msec) throw RuntimeError(msec.error());
    started_ = true;
    deadline_ = *msec > 0 ? now() + *msec / 1000.0 : kNever;
    setStatus(NodeStatus::kRunning);
  }
  // the deadline is checked before the child is ticked again, on the tree clock
  if (now() >= deadline_) {
    started_ = false;
    resetChild();
    return NodeStatus::kFailure;
  }
  const NodeStatus s = child_->executeTick();
  if (isCompleted(s)) {
    started_ = false;
    resetChild();
  } else {
    requestWakeUp(deadline_);
  }
  return s;
}

void TimeoutNode::halt() {
  started_ = false;
  DecoratorNode::halt();
}

}  // namespace workcell::bt
