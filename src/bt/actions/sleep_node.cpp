#include "workcell/bt/actions/sleep_node.hpp"

namespace workcell::bt {

NodeStatus SleepNode::onStart() {
  auto msec = getInput<unsigned>("msec");
  if (!msec) throw RuntimeError(msec.error());
  if (*msec == 0) return NodeStatus::kSuccess;
  due_ = now() + *msec / 1000.0;
  requestWakeUp(due_);
  return NodeStatus::kRunning;
}

NodeStatus SleepNode::onRunning() {
  if (now() >= due_) return NodeStatus::kSuccess;
  requestWakeUp(due_);
  return NodeStatus::kRunning;
}

}  // namespace workcell::bt
