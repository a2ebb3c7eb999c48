#pragma once

#include "workcell/bt/controls/reactive_control_node.hpp"

namespace workcell::bt {

/// Re-ticks every child from the first at each tick; a RUNNING child halts the others.
class ReactiveSequenceNode : public ReactiveControlNode {
 public:
  using ReactiveControlNode::ReactiveControlNode;
  static PortsList providedPorts() { return {}; }

 protected:
  NodeStatus tick() override;
};

}  // namespace workcell::bt
