#pragma once

#include <string>
#include <vector>

#include "workcell/bt/tree_node.hpp"

namespace workcell::bt {

/// The root of an instantiated SubTree: ticks the subtree, which has its own blackboard.
class SubTreeNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  NodeType type() const override { return NodeType::kSubTree; }
  /// The ID of the BehaviorTree this node instantiates.
  const std::string& subtreeId() const { return subtree_id_; }
  void setSubtreeId(std::string id) { subtree_id_ = std::move(id); }
  /// The attributes as written in XML (remappings and _autoremap), for writing the tree back.
  std::vector<PortRemap>& remapping() { return remapping_; }
  const std::vector<PortRemap>& remapping() const { return remapping_; }

 protected:
  NodeStatus tick() override;

 private:
  std::string subtree_id_;
  std::vector<PortRemap> remapping_;
};

}  // namespace workcell::bt
