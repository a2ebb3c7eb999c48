#include "workcell/bt/decorators/keep_running_until_failure_node.hpp"

namespace workcell::bt {

NodeStatus KeepRunningUntilFailureNode::tick() { return tickMapped(NodeStatus::kRunning, NodeStatus::kFailure); }

}  // namespace workcell::bt
