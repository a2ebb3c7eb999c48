#include "workcell/bt/decorators/inverter_node.hpp"

namespace workcell::bt {

NodeStatus InverterNode::tick() { return tickMapped(NodeStatus::kFailure, NodeStatus::kSuccess); }

}  // namespace workcell::bt
