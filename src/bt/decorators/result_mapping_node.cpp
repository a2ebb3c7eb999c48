#include "workcell/bt/decorators/result_mapping_node.hpp"

namespace workcell::bt {

NodeStatus ResultMappingNode::tickMapped(NodeStatus on_success, NodeStatus on_failure) {
  setStatus(NodeStatus::kRunning);
  switch (const NodeStatus s = child_->executeTick()) {
    case NodeStatus::kSuccess:
      resetChild();
      return on_success;
    case NodeStatus::kFailure:
      resetChild();
      return on_failure;
    case NodeStatus::kRunning:
    case NodeStatus::kSkipped:
      return s;
    case NodeStatus::kIdle:
      break;
  }
  throw LogicError("[" + name() + "]: the child returned IDLE");
}

}  // namespace workcell::bt
