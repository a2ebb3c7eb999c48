#pragma once

#include "workcell/bt/tree_node.hpp"

namespace workcell::bt {

/// Re-ticks every child from the first at each tick; a RUNNING child halts the others.
class ReactiveSequenceNode : public ControlNode {
 public:
  using ControlNode::ControlNode;
  static PortsList providedPorts() { return {}; }

 protected:
  NodeStatus tick() override;
};

}  // namespace workcell::bt
