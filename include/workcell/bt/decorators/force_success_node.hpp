#pragma once

#include "workcell/bt/decorators/result_mapping_node.hpp"

namespace workcell::bt {

/// A completed child gives SUCCESS whatever its result.
class ForceSuccessNode : public ResultMappingNode {
 public:
  using ResultMappingNode::ResultMappingNode;
  static PortsList providedPorts() { return {}; }

 protected:
  NodeStatus tick() override;
};

}  // namespace workcell::bt
