#include "workcell/bt/controls/try_catch_node.hpp"

namespace workcell::bt {

NodeStatus TryCatchNode::tick() {
  const std::size_t count = children_.size();
  if (count < 2) throw RuntimeError("[" + name() + "]: TryCatch needs at least 2 children");
  if (!isActive(status())) in_catch_ = false;
  beginTick();
  const std::size_t tries = count - 1;
  while (!in_catch_ && current_child_ < tries) {
    const NodeStatus child_status = children_[current_child_]->executeTick();
    switch (child_status) {
      case NodeStatus::kRunning:
        return NodeStatus::kRunning;
      case NodeStatus::kFailure:
        // the catch block runs in the same tick
        rewind();
        in_catch_ = true;
        break;
      case NodeStatus::kSuccess:
        ++current_child_;
        break;
      case NodeStatus::kSkipped:
      case NodeStatus::kIdle:
        skipChild(child_status);
        break;
    }
  }
  if (in_catch_) {
    if (children_[tries]->executeTick() == NodeStatus::kRunning) return NodeStatus::kRunning;
    rewind();
    in_catch_ = false;
    return NodeStatus::kFailure;
  }
  return finishRun(tries, NodeStatus::kSuccess);
}

void TryCatchNode::halt() {
  auto catch_on_halt = getInput<bool>("catch_on_halt");
  if (catch_on_halt && *catch_on_halt && !in_catch_ && isActive(status()) && children_.size() >= 2) {
    const std::size_t last = children_.size() - 1;
    for (std::size_t i = 0; i < last; ++i) haltChild(i);
    // the catch block gets one tick to clean up; one still running then is halted
    if (children_[last]->executeTick() == NodeStatus::kRunning) haltChild(last);
  }
  in_catch_ = false;
  OrderedControlNode::halt();
}

}  // namespace workcell::bt
