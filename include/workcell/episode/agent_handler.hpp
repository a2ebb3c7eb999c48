#pragma once

#include "workcell/bt/tree_node.hpp"
#include "workcell/episode/episode_context.hpp"

namespace workcell::episode {

/// Reads the allocation of its task: SUCCESS when the worker is a robot, FAILURE when it is a human.
class AgentHandler : public bt::ConditionNode {
 public:
  AgentHandler(std::string name, bt::NodeConfig config, EpisodeContext* context);
  static bt::PortsList providedPorts();

 protected:
  bt::NodeStatus tick() override;

 private:
  EpisodeContext* ctx_;
};

}  // namespace workcell::episode
