#pragma once

#include "workcell/bt/tree_node.hpp"

namespace workcell::bt {

/// Restarts its child after each success and stays RUNNING; FAILURE when the child fails.
class KeepRunningUntilFailureNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList providedPorts() { return {}; }

 protected:
  NodeStatus tick() override;
};

}  // namespace workcell::bt
