#include "workcell/bt/decorators/force_success_node.hpp"

namespace workcell::bt {

NodeStatus ForceSuccessNode::tick() { return tickMapped(NodeStatus::kSuccess, NodeStatus::kSuccess); }

}  // namespace workcell::bt
