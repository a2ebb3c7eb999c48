#include "workcell/bt/controls/sequence_node.hpp"

namespace workcell::bt {

NodeStatus SequenceNode::tick() { return tickInOrder(NodeStatus::kFailure, async_, false); }

}  // namespace workcell::bt
