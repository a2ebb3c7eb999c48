#pragma once

#include <vector>

#include "workcell/bt/tree_node.hpp"

namespace workcell::bt {

/// Ticks all children; SUCCESS once success_count succeed, FAILURE once failure_count fail or success
/// has become impossible. Negative counts count from the number of children (-1 = all).
class ParallelNode : public ControlNode {
 public:
  ParallelNode(std::string name, NodeConfig config);
  static PortsList providedPorts();
  void halt() override;

  /// The success threshold resolved against the number of children.
  std::size_t successThreshold() const;
  /// The failure threshold resolved against the number of children.
  std::size_t failureThreshold() const;

 protected:
  NodeStatus tick() override;

 private:
  void clear();
  int success_threshold_ = -1;
  int failure_threshold_ = 1;
  std::vector<char> completed_;
  std::size_t success_count_ = 0;
  std::size_t failure_count_ = 0;
};

}  // namespace workcell::bt
