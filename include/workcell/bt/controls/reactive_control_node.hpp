#pragma once

#include "workcell/bt/tree_node.hpp"

namespace workcell::bt {

/// The shared part of ReactiveSequence and ReactiveFallback: every tick re-ticks the children from the
/// first, and only one of them may be running.
class ReactiveControlNode : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  /// Ticks every child from the first: one returning stop (SUCCESS or FAILURE) ends the tick with it,
  /// every child reset; a RUNNING one halts the others; a SKIPPED one is reset. When none stopped, the
  /// other of SUCCESS and FAILURE, or SKIPPED when every child skipped.
  NodeStatus tickReactively(NodeStatus stop);
};

}  // namespace workcell::bt
