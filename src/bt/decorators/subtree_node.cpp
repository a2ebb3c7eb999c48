#include "workcell/bt/decorators/subtree_node.hpp"

namespace workcell::bt {

NodeStatus SubTreeNode::tick() {
  if (status() == NodeStatus::kIdle) setStatus(NodeStatus::kRunning);
  const NodeStatus s = child_->executeTick();
  if (isCompleted(s)) resetChild();
  return s;
}

}  // namespace workcell::bt
