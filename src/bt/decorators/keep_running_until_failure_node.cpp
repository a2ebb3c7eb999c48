#include "workcell/bt/decorators/keep_running_until_failure_node.hpp"

namespace workcell::bt {

NodeStatus KeepRunningUntilFailureNode::tick() {
  setStatus(NodeStatus::kRunning);
  switch (const NodeStatus s = child_->executeTick()) {
    case NodeStatus::kFailure:
      resetChild();
      return NodeStatus::kFailure;
    case NodeStatus::kSuccess:
      resetChild();
      return NodeStatus::kRunning;
    case NodeStatus::kRunning:
    case NodeStatus::kSkipped:
      return s;
    case NodeStatus::kIdle:
      break;
  }
  throw LogicError("[" + name() + "]: the child returned IDLE");
}

}  // namespace workcell::bt
