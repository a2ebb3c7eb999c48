#pragma once

#include "workcell/bt/controls/ordered_control_node.hpp"

namespace workcell::bt {

/// Like Sequence, but after a failure it resumes from the failed child instead of the first one.
class SequenceWithMemoryNode : public OrderedControlNode {
 public:
  using OrderedControlNode::OrderedControlNode;
  static PortsList providedPorts() { return {}; }
  void halt() override;

 protected:
  NodeStatus tick() override;
};

}  // namespace workcell::bt
