#include "workcell/bt/controls/reactive_control_node.hpp"

namespace workcell::bt {

NodeStatus ReactiveControlNode::tickReactively(NodeStatus stop) {
  bool all_skipped = true;
  setStatus(NodeStatus::kRunning);
  for (std::size_t index = 0; index < children_.size(); ++index) {
    const NodeStatus child_status = children_[index]->executeTick();
    all_skipped = all_skipped && child_status == NodeStatus::kSkipped;
    switch (child_status) {
      case NodeStatus::kRunning:
        // only one child may run: halt the others so they start afresh next time
        for (std::size_t i = 0; i < children_.size(); ++i) {
          if (i != index) haltChild(i);
        }
        return NodeStatus::kRunning;
      case NodeStatus::kSuccess:
      case NodeStatus::kFailure:
        if (child_status == stop) {
          resetChildren();
          return stop;
        }
        break;
      case NodeStatus::kSkipped:
        haltChild(index);
        break;
      case NodeStatus::kIdle:
        throw LogicError("[" + name() + "]: a child returned IDLE");
    }
  }
  resetChildren();
  if (all_skipped) return NodeStatus::kSkipped;
  return stop == NodeStatus::kFailure ? NodeStatus::kSuccess : NodeStatus::kFailure;
}

}  // namespace workcell::bt
