#include "workcell/bt/controls/fallback_node.hpp"

namespace workcell::bt {

NodeStatus FallbackNode::tick() { return tickInOrder(NodeStatus::kSuccess, async_, false); }

}  // namespace workcell::bt
