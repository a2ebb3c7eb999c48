#pragma once

#include "workcell/bt/tree_node.hpp"

namespace workcell::bt {

/// The shared part of the controls that tick their children one after the other and resume at the one
/// running (Sequence, Fallback, SequenceWithMemory, TryCatch): where the run is, and how many children
/// it skipped.
class OrderedControlNode : public ControlNode {
 public:
  using ControlNode::ControlNode;
  /// Halts the children; the next run starts at the first one.
  void halt() override;

 protected:
  /// Starts a tick: a run not already going counts its skipped children afresh.
  void beginTick();
  /// Ticks the children from the current one on until one returns stop (SUCCESS or FAILURE), which ends
  /// the run with it, or all have completed: then the other of SUCCESS and FAILURE, or SKIPPED when every
  /// child skipped. yield: after a child that completed within this tick, return RUNNING and ask to be
  /// ticked again before the next child. remember: a stop keeps the index (the next run resumes at that
  /// child) and halts only the children from it on.
  NodeStatus tickInOrder(NodeStatus stop, bool yield, bool remember);
  /// Ends a run every child of it completed: all IDLE, the next run from the first; SKIPPED when all
  /// `children` skipped, else result.
  NodeStatus finishRun(std::size_t children, NodeStatus result);
  /// Goes back to the first child, every child IDLE.
  void rewind();
  /// Counts the current child as skipped (child_status SKIPPED) and moves on to the next; a child that
  /// returned IDLE is the code's error.
  void skipChild(NodeStatus child_status);

  std::size_t current_child_ = 0;
  std::size_t skipped_ = 0;
};

}  // namespace workcell::bt
