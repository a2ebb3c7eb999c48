#pragma once

#include "workcell/bt/tree_node.hpp"

namespace workcell::bt {

/// Ticks children in order; FAILURE at the first failure, SUCCESS when all succeed. A RUNNING child is
/// resumed at the next tick without re-ticking the ones before it.
class SequenceNode : public ControlNode {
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
