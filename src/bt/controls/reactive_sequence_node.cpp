#include "workcell/bt/controls/reactive_sequence_node.hpp"

namespace workcell::bt {

NodeStatus ReactiveSequenceNode::tick() { return tickReactively(NodeStatus::kFailure); }

}  // namespace workcell::bt
