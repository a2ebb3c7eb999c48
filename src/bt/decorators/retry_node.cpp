#include "workcell/bt/decorators/retry_node.hpp"

namespace workcell::bt {

NodeStatus RetryNode::tick() {
  auto max_attempts = getInput<int>("num_attempts");
  if (!max_attempts) throw RuntimeError(max_attempts.error());
  const int limit = *max_attempts;
  if (status() == NodeStatus::kIdle) all_skipped_ = true;
  setStatus(NodeStatus::kRunning);
  bool again = attempts_ < limit || limit == -1;
  while (again) {
    const NodeStatus s = child_->executeTick();
    all_skipped_ = all_skipped_ && s == NodeStatus::kSkipped;
    switch (s) {
      case NodeStatus::kSuccess:
        attempts_ = 0;
        resetChild();
        return NodeStatus::kSuccess;
      case NodeStatus::kFailure:
        ++attempts_;
        again = attempts_ < limit || limit == -1;
        resetChild();
        break;
      case NodeStatus::kRunning:
        return NodeStatus::kRunning;
      case NodeStatus::kSkipped:
        resetChild();
        return NodeStatus::kSkipped;
      case NodeStatus::kIdle:
        throw LogicError("[" + name() + "]: the child returned IDLE");
    }
  }
  attempts_ = 0;
  return all_skipped_ ? NodeStatus::kSkipped : NodeStatus::kFailure;
}

void RetryNode::halt() {
  attempts_ = 0;
  DecoratorNode::halt();
}

}  // namespace workcell::bt
