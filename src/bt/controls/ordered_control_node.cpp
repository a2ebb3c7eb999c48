#include "workcell/bt/controls/ordered_control_node.hpp"

namespace workcell::bt {

void OrderedControlNode::halt() {
  current_child_ = 0;
  skipped_ = 0;
  ControlNode::halt();
}

void OrderedControlNode::beginTick() {
  if (!isActive(status())) skipped_ = 0;
  setStatus(NodeStatus::kRunning);
}

NodeStatus OrderedControlNode::tickInOrder(NodeStatus stop, bool yield, bool remember) {
  const std::size_t count = children_.size();
  beginTick();
  while (current_child_ < count) {
    const NodeStatus before = children_[current_child_]->status();
    const NodeStatus child_status = children_[current_child_]->executeTick();
    switch (child_status) {
      case NodeStatus::kRunning:
        return NodeStatus::kRunning;
      case NodeStatus::kSuccess:
      case NodeStatus::kFailure:
        if (child_status == stop) {
          if (remember) {
            // keep the index: the next run resumes at the child that stopped it; reset the ones after it
            for (std::size_t i = current_child_; i < count; ++i) haltChild(i);
          } else {
            rewind();
          }
          return stop;
        }
        ++current_child_;
        // yield after a child that completed within this tick, so that a reactive parent re-checks its
        // conditions before the next child
        if (yield && before == NodeStatus::kIdle && current_child_ < count) {
          emitWakeUpSignal();
          return NodeStatus::kRunning;
        }
        break;
      case NodeStatus::kSkipped:
      case NodeStatus::kIdle:
        skipChild(child_status);
        break;
    }
  }
  // all children done: leave them IDLE for the next run
  return finishRun(count, stop == NodeStatus::kFailure ? NodeStatus::kSuccess : NodeStatus::kFailure);
}

NodeStatus OrderedControlNode::finishRun(std::size_t children, NodeStatus result) {
  const bool all_skipped = skipped_ == children;
  rewind();
  skipped_ = 0;
  return all_skipped ? NodeStatus::kSkipped : result;
}

void OrderedControlNode::rewind() {
  resetChildren();
  current_child_ = 0;
}

void OrderedControlNode::skipChild(NodeStatus child_status) {
  if (child_status == NodeStatus::kIdle) throw LogicError("[" + name() + "]: a child returned IDLE");
  ++current_child_;
  ++skipped_;
}

}  // namespace workcell::bt
