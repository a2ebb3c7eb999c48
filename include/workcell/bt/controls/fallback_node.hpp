#pragma once

#include "workcell/bt/tree_node.hpp"

namespace workcell::bt {

/// Ticks children in order; SUCCESS at the first success, FAILURE when all fail.
class FallbackNode : public ControlNode {
 public:
  using ControlNode::ControlNode;
  static PortsList providedPorts() { return {}; }
  void halt() override;

 protected:
  NodeStatus tick() override;

 private:
  std::size_t current_child_ = 0;
  std::size_t skipped_ = 0;
};

}  // namespace workcell::bt
