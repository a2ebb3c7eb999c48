#pragma once

#include "workcell/bt/tree_node.hpp"

namespace workcell::bt {

/// Stays RUNNING for delay_msec (tree clock), then ticks its child and returns its status.
class DelayNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList providedPorts() {
    return {InputPort<unsigned>("delay_msec", "delay before the child is ticked, in milliseconds of the tree clock")};
  }
  void halt() override;

 protected:
  NodeStatus tick() override;

 private:
  bool started_ = false;
  double due_ = 0;
};

}  // namespace workcell::bt
