#pragma once

#include "workcell/bt/decorators/result_mapping_node.hpp"

namespace workcell::bt {

/// Restarts its child after each success and stays RUNNING; FAILURE when the child fails.
class KeepRunningUntilFailureNode : public ResultMappingNode {
 public:
  using ResultMappingNode::ResultMappingNode;
  static PortsList providedPorts() { return {}; }

 protected:
  NodeStatus tick() override;
};

}  // namespace workcell::bt
