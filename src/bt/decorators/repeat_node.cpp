#include "workcell/bt/decorators/repeat_node.hpp"

namespace workcell::bt {

NodeStatus RepeatNode::tick() {
  auto num_cycles = getInput<int>("num_cycles");
  if (!num_cycles) throw RuntimeError(num_cycles.error());
  const int limit = *num_cycles;
  if (status() == NodeStatus::kIdle) all_skipped_ = true;
  setStatus(NodeStatus::kRunning);
  bool again = cycles_ < limit || limit == -1;
  while (again) {
    const NodeStatus s = child_->executeTick();
    all_skipped_ = all_skipped_ && s == NodeStatus::kSkipped;
    switch (s) {
      case NodeStatus::kSuccess:
        ++cycles_;
        again = cycles_ < limit || limit == -1;
        resetChild();
        // a child that succeeds at once with num_cycles=-1 would loop forever within one tick
        if (limit == -1) return NodeStatus::kRunning;
        break;
      case NodeStatus::kFailure:
        cycles_ = 0;
        resetChild();
        return NodeStatus::kFailure;
      case NodeStatus::kRunning:
        return NodeStatus::kRunning;
      case NodeStatus::kSkipped:
        resetChild();
        return NodeStatus::kSkipped;
      case NodeStatus::kIdle:
        throw LogicError("[" + name() + "]: the child returned IDLE");
    }
  }
  cycles_ = 0;
  return all_skipped_ ? NodeStatus::kSkipped : NodeStatus::kSuccess;
}

void RepeatNode::halt() {
  cycles_ = 0;
  DecoratorNode::halt();
}

}  // namespace workcell::bt
