#pragma once

#include "workcell/bt/tree_node.hpp"

namespace workcell::bt {

/// RUNNING for msec on the tree clock, then SUCCESS.
class SleepNode : public StatefulActionNode {
 public:
  using StatefulActionNode::StatefulActionNode;
  static PortsList providedPorts() {
    return {InputPort<unsigned>("msec", "how long to sleep, in milliseconds of the tree clock")};
  }

 protected:
  NodeStatus onStart() override;
  NodeStatus onRunning() override;
  void onHalted() override {}

 private:
  double due_ = 0;
};

}  // namespace workcell::bt
