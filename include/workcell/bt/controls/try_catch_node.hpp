#pragma once

#include "workcell/bt/controls/ordered_control_node.hpp"

namespace workcell::bt {

/// Runs every child but the last as a Sequence (the try block). SUCCESS when they all succeed; when one
/// fails, the last child (the catch block) runs and the node then fails whatever it returns. With
/// catch_on_halt, halting the try block runs the catch block once, within the halt.
class TryCatchNode : public OrderedControlNode {
 public:
  using OrderedControlNode::OrderedControlNode;
  static PortsList providedPorts() {
    return {InputPort<bool>("catch_on_halt", "false", "run the catch block when the try block is halted")};
  }
  void halt() override;

 protected:
  NodeStatus tick() override;

 private:
  bool in_catch_ = false;
};

}  // namespace workcell::bt
