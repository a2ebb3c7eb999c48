#include "workcell/bt/decorators/force_failure_node.hpp"

namespace workcell::bt {

NodeStatus ForceFailureNode::tick() { return tickMapped(NodeStatus::kFailure, NodeStatus::kFailure); }

}  // namespace workcell::bt
