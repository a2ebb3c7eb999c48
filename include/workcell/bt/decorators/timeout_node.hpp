#pragma once

#include "workcell/bt/tree_node.hpp"

namespace workcell::bt {

/// Halts its child and returns FAILURE if it is still RUNNING msec after it started (tree clock).
class TimeoutNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList providedPorts() {
    return {InputPort<unsigned>("msec", "time the child may run, in milliseconds of the tree clock (0: no limit)")};
  }
  void halt() override;

 protected:
  NodeStatus tick() override;

 private:
  bool started_ = false;
  double deadline_ = 0;
};

}  // namespace workcell::bt
