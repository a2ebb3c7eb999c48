#pragma once

#include "workcell/bt/tree_node.hpp"

namespace workcell::bt {

/// SUCCESS becomes FAILURE and FAILURE becomes SUCCESS; RUNNING and SKIPPED pass through.
class InverterNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList providedPorts() { return {}; }

 protected:
  NodeStatus tick() override;
};

}  // namespace workcell::bt
