#include "workcell/bt/controls/sequence_with_memory_node.hpp"

namespace workcell::bt {

// yields after a child that completed within this tick, as BehaviorTree.CPP does; after a failure the
// next run resumes at the child that failed
NodeStatus SequenceWithMemoryNode::tick() { return tickInOrder(NodeStatus::kFailure, true, true); }

// the memory survives a halt, as in BehaviorTree.CPP: a halted sequence resumes where it was
void SequenceWithMemoryNode::halt() { ControlNode::halt(); }

}  // namespace workcell::bt
