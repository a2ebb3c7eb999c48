#include "workcell/bt/decorators/repeat_node.hpp"

namespace workcell::bt {

// the count is read at every tick, as BehaviorTree.CPP does, so a remapped count may change between cycles
NodeStatus RepeatNode::tick() { return tickCounting("num_cycles", NodeStatus::kSuccess, false); }

}  // namespace workcell::bt
