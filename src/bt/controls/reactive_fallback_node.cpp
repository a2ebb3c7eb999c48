#include "workcell/bt/controls/reactive_fallback_node.hpp"

namespace workcell::bt {

NodeStatus ReactiveFallbackNode::tick() {
  bool all_skipped = true;
  setStatus(NodeStatus::kRunning);
  for (std::size_t index = 0; index < children_.size(); ++index) {
    const NodeStatus child_status = children_[index]->executeTick();
    all_skipped = all_skipped && child_status == NodeStatus::kSkipped;
    switch (child_status) {
      case NodeStatus::kRunning:
        for (std::size_t i = 0; i < children_.size(); ++i) {
          if (i != index) haltChild(i);
        }
        return NodeStatus::kRunning;
      case NodeStatus::kFailure:
        break;
      case NodeStatus::kSuccess:
        resetChildren();
        return NodeStatus::kSuccess;
      case NodeStatus::kSkipped:
        haltChild(index);
        break;
      case NodeStatus::kIdle:
        throw LogicError("[" + name() + "]: a child returned IDLE");
    }
  }
  resetChildren();
  return all_skipped ? NodeStatus::kSkipped : NodeStatus::kFailure;
}

}  // namespace workcell::bt
