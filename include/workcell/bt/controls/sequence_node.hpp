#pragma once

#include "workcell/bt/controls/ordered_control_node.hpp"

namespace workcell::bt {

/// Ticks children in order; FAILURE at the first failure, SUCCESS when all succeed. A RUNNING child is
/// resumed at the next tick without re-ticking the ones before it.
class SequenceNode : public OrderedControlNode {
 public:
  /// async (AsyncSequence, AsyncFallback): after a child that succeeds at once, yield before the next one.
  SequenceNode(std::string name, NodeConfig config, bool async = false)
      : OrderedControlNode(std::move(name), std::move(config)), async_(async) {}
  static PortsList providedPorts() { return {}; }

 protected:
  NodeStatus tick() override;

 private:
  bool async_ = false;
};

}  // namespace workcell::bt
