#pragma once

#include "workcell/bt/tree_node.hpp"

namespace workcell::bt {

/// The shared part of the decorators that turn a completed child's result into their own (Inverter,
/// ForceSuccess, ForceFailure, KeepRunningUntilFailure): RUNNING and SKIPPED pass through.
class ResultMappingNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 protected:
  /// Ticks the child: SUCCESS gives on_success and FAILURE on_failure, the child reset for its next run.
  NodeStatus tickMapped(NodeStatus on_success, NodeStatus on_failure);
};

}  // namespace workcell::bt
