#include "workcell/bt/controls/reactive_fallback_node.hpp"

namespace workcell::bt {

NodeStatus ReactiveFallbackNode::tick() { return tickReactively(NodeStatus::kSuccess); }

}  // namespace workcell::bt
