#include "workcell/bt/decorators/retry_node.hpp"

namespace workcell::bt {

// the limit is read again after a failure, as in BehaviorTree.CPP 4.7
NodeStatus RetryNode::tick() { return tickCounting("num_attempts", NodeStatus::kFailure, true); }

}  // namespace workcell::bt
