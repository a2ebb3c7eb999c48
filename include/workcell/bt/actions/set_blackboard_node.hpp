#pragma once

#include "workcell/bt/tree_node.hpp"

namespace workcell::bt {

/// Writes value (a literal, or "{key}" to copy another entry) into the entry named by output_key.
class SetBlackboardNode : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;
  static PortsList providedPorts() {
    return {InputPort<std::string>("value", "the value to write, or {key} to copy an entry"),
            BidirectionalPort<std::string>("output_key", "name of the blackboard entry to write")};
  }

 protected:
  NodeStatus syncTick() override;
};

}  // namespace workcell::bt
