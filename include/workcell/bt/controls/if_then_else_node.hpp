#pragma once

#include "workcell/bt/tree_node.hpp"

namespace workcell::bt {

/// Two or three children: if the first succeeds, tick the second; if it fails, the third (or FAILURE).
class IfThenElseNode : public ControlNode {
 public:
  using ControlNode::ControlNode;
  static PortsList providedPorts() { return {}; }
  void halt() override;

 protected:
  NodeStatus tick() override;

 private:
  std::size_t child_idx_ = 0;
};

}  // namespace workcell::bt
