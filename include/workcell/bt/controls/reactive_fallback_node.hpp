#pragma once

#include "workcell/bt/tree_node.hpp"

namespace workcell::bt {

/// Re-ticks every child from the first at each tick; SUCCESS at the first success.
class ReactiveFallbackNode : public ControlNode {
 public:
  using ControlNode::ControlNode;
  static PortsList providedPorts() { return {}; }

 protected:
  NodeStatus tick() override;
};

}  // namespace workcell::bt
