#pragma once

#include "workcell/bt/decorators/counting_decorator_node.hpp"

namespace workcell::bt {

/// Ticks its child num_cycles times (-1: forever) while it succeeds; FAILURE at the first failure.
class RepeatNode : public CountingDecoratorNode {
 public:
  using CountingDecoratorNode::CountingDecoratorNode;
  static PortsList providedPorts() {
    return {InputPort<int>("num_cycles", "number of successful cycles (-1: forever)")};
  }

 protected:
  NodeStatus tick() override;
};

}  // namespace workcell::bt
