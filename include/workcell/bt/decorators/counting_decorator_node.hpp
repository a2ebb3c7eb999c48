#pragma once

#include "workcell/bt/tree_node.hpp"

namespace workcell::bt {

/// The shared part of Repeat and Retry: the child is ticked again after each result of one kind, up to
/// a limit read from an input port (-1: no limit).
class CountingDecoratorNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  /// Halts the child and starts the count afresh.
  void halt() override;

 protected:
  /// Ticks the child while it returns counted and the count is under the limit of input `port` (read at
  /// every tick; after each counted result too when reread), yielding RUNNING after a run that completed
  /// within this tick. The other of SUCCESS and FAILURE ends the count with it; the limit reached gives
  /// counted; SKIPPED keeps the count, as in BehaviorTree.CPP.
  NodeStatus tickCounting(const char* port, NodeStatus counted, bool reread);

 private:
  // the limit from the port; a missing or malformed one is the data's error
  int readLimit(const char* port);

  int count_ = 0;
};

}  // namespace workcell::bt
