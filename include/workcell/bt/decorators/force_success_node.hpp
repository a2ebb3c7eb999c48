#pragma once

#include "workcell/bt/tree_node.hpp"

namespace workcell::bt {

/// A completed child gives SUCCESS whatever its result.
class ForceSuccessNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList providedPorts() { return {}; }

 protected:
  NodeStatus tick() override;
};

}  // namespace workcell::bt
