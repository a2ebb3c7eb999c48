#pragma once

#include "workcell/bt/controls/ordered_control_node.hpp"

namespace workcell::bt {

/// Ticks children in order; SUCCESS at the first success, FAILURE when all fail.
class FallbackNode : public OrderedControlNode {
 public:
  /// async (AsyncSequence, AsyncFallback): after a child that fails at once, yield before the next one.
  FallbackNode(std::string name, NodeConfig config, bool async = false)
      : OrderedControlNode(std::move(name), std::move(config)), async_(async) {}
  static PortsList providedPorts() { return {}; }

 protected:
  NodeStatus tick() override;

 private:
  bool async_ = false;
};

}  // namespace workcell::bt
