#pragma once

#include "workcell/bt/decorators/result_mapping_node.hpp"

namespace workcell::bt {

/// SUCCESS becomes FAILURE and FAILURE becomes SUCCESS; RUNNING and SKIPPED pass through.
class InverterNode : public ResultMappingNode {
 public:
  using ResultMappingNode::ResultMappingNode;
  static PortsList providedPorts() { return {}; }

 protected:
  NodeStatus tick() override;
};

}  // namespace workcell::bt
