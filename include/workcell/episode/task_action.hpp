#pragma once

#include <string>

#include "workcell/bt/tree_node.hpp"
#include "workcell/episode/episode_context.hpp"
#include "workcell/job/job.hpp"

namespace workcell::episode {

/// Runs its task on the allocated worker through the executor: marks the worker busy on start, stays
/// RUNNING while the executor works, frees the worker at the end. RobotTask runs a robot's primitive
/// sequence; HumanCommunication tells a person what to do and waits for the report.
class TaskAction : public bt::StatefulActionNode {
 public:
  TaskAction(std::string name, bt::NodeConfig config, EpisodeContext* context, job::WorkerKind kind);
  static bt::PortsList providedPorts();

 protected:
  bt::NodeStatus onStart() override;
  bt::NodeStatus onRunning() override;
  void onHalted() override;

 private:
  bt::NodeStatus finish(const exec::TaskProgress& p);
  EpisodeContext* ctx_;
  job::WorkerKind kind_;
  std::string task_;
  std::string worker_;
};

}  // namespace workcell::episode
