#pragma once

#include <map>
#include <string>
#include <vector>

#include "workcell/bt/factory.hpp"

namespace workcell::bt::testing {

/// An action whose next status the test sets; counts ticks and halts.
class ScriptedAction : public ActionNodeBase {
 public:
  using ActionNodeBase::ActionNodeBase;
  void setNext(NodeStatus s) { next_ = s; }
  int ticks = 0;
  int halts = 0;
  void halt() override {
    if (status() == NodeStatus::kRunning) ++halts;
    resetStatus();
  }

 protected:
  NodeStatus tick() override {
    ++ticks;
    return next_;
  }

 private:
  NodeStatus next_ = NodeStatus::kSuccess;
};

/// A condition whose result the test sets.
class ScriptedCondition : public ConditionNode {
 public:
  using ConditionNode::ConditionNode;
  void setNext(NodeStatus s) { next_ = s; }
  int ticks = 0;

 protected:
  NodeStatus tick() override {
    ++ticks;
    return next_;
  }

 private:
  NodeStatus next_ = NodeStatus::kSuccess;
};

/// A factory that knows Action and Condition fakes ("A", "C") and keeps them by name for the test.
class FakeFactory : public Factory {
 public:
  FakeFactory() {
    NodeManifest a;
    a.type = NodeType::kAction;
    a.id = "A";
    registerBuilder(a, [this](const std::string& name, NodeConfig config) {
      auto n = std::make_unique<ScriptedAction>(name, std::move(config));
      actions[name] = n.get();
      return n;
    });
    NodeManifest c;
    c.type = NodeType::kCondition;
    c.id = "C";
    registerBuilder(c, [this](const std::string& name, NodeConfig config) {
      auto n = std::make_unique<ScriptedCondition>(name, std::move(config));
      conditions[name] = n.get();
      return n;
    });
  }
  std::map<std::string, ScriptedAction*> actions;
  std::map<std::string, ScriptedCondition*> conditions;
};

/// Wraps a tree body in a v4 root.
inline std::string xmlTree(const std::string& body) {
  return R"(<root BTCPP_format="4"><BehaviorTree ID="Main">)" + body + "</BehaviorTree></root>";
}

/// Records every status change.
struct TransitionRecorder : StatusObserver {
  struct Entry {
    double t;
    std::string node;
    std::uint16_t uid;
    NodeStatus prev, status;
  };
  std::vector<Entry> entries;
  void onStatusChange(double t, const TreeNode& n, NodeStatus prev, NodeStatus s) override {
    entries.push_back({t, n.name(), n.uid(), prev, s});
  }
};

}  // namespace workcell::bt::testing
