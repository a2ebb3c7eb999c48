#pragma once

#include "workcell/bt/decorators/counting_decorator_node.hpp"

namespace workcell::bt {

/// Ticks its child again after a failure, up to num_attempts times (-1: forever); SUCCESS at the first success.
class RetryNode : public CountingDecoratorNode {
 public:
  using CountingDecoratorNode::CountingDecoratorNode;
  static PortsList providedPorts() {
    return {InputPort<int>("num_attempts", "number of attempts before giving up (-1: forever)")};
  }

 protected:
  NodeStatus tick() override;
};

}  // namespace workcell::bt
