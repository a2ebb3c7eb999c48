#include "workcell/bt/decorators/counting_decorator_node.hpp"

namespace workcell::bt {

void CountingDecoratorNode::halt() {
  count_ = 0;
  DecoratorNode::halt();
}

int CountingDecoratorNode::readLimit(const char* port) {
  auto limit = getInput<int>(port);
  if (!limit) throw RuntimeError(limit.error());
  return *limit;
}

NodeStatus CountingDecoratorNode::tickCounting(const char* port, NodeStatus counted, bool reread) {
  int limit = readLimit(port);
  bool again = count_ < limit || limit == -1;
  setStatus(NodeStatus::kRunning);
  while (again) {
    const NodeStatus before = child_->status();
    const NodeStatus s = child_->executeTick();
    switch (s) {
      case NodeStatus::kSuccess:
      case NodeStatus::kFailure:
        if (s != counted) {
          count_ = 0;
          resetChild();
          return s;
        }
        ++count_;
        if (reread) limit = readLimit(port);
        again = count_ < limit || limit == -1;
        resetChild();
        // a run that completed within this tick yields before the next one (the tree ticks again at
        // once), so a reactive parent sees every run
        if (before == NodeStatus::kIdle && again) {
          emitWakeUpSignal();
          return NodeStatus::kRunning;
        }
        break;
      case NodeStatus::kRunning:
        return NodeStatus::kRunning;
      case NodeStatus::kSkipped:
        // the count is kept, as in BehaviorTree.CPP
        resetChild();
        return NodeStatus::kSkipped;
      case NodeStatus::kIdle:
        throw LogicError("[" + name() + "]: the child returned IDLE");
    }
  }
  count_ = 0;
  return counted;
}

}  // namespace workcell::bt
