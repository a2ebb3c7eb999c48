#include "workcell/bt/decorators/inverter_node.hpp"

namespace workcell::bt {

NodeStatus InverterNode::tick() {
  setStatus(NodeStatus::kRunning);
  switch (const NodeStatus s = child_->executeTick()) {
    case NodeStatus::kSuccess:
      resetChild();
      return NodeStatus::kFailure;
    case NodeStatus::kFailure:
      resetChild();
      return NodeStatus::kSuccess;
    case NodeStatus::kRunning:
    case NodeStatus::kSkipped:
      return s;
    case NodeStatus::kIdle:
      break;
  }
  throw LogicError("[" + name() + "]: the child returned IDLE");
}

}  // namespace workcell::bt
