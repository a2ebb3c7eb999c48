#pragma once

#include "workcell/bt/tree_node.hpp"

namespace workcell::bt {

/// Returns SUCCESS at once.
class AlwaysSuccessNode : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;
  static PortsList providedPorts() { return {}; }

 protected:
  NodeStatus syncTick() override { return NodeStatus::kSuccess; }
};

/// Returns FAILURE at once.
class AlwaysFailureNode : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;
  static PortsList providedPorts() { return {}; }

 protected:
  NodeStatus syncTick() override { return NodeStatus::kFailure; }
};

}  // namespace workcell::bt
