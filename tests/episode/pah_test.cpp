#include <gtest/gtest.h>

#include <map>

#include "workcell/bt/factory.hpp"
#include "workcell/episode/nodes.hpp"

namespace workcell::episode {
namespace {

using bt::NodeStatus;

// the PAH's leaves, replaced by fakes with the same IDs and ports so the shape itself is under test
class Scripted : public bt::ActionNodeBase {
 public:
  Scripted(std::string name, bt::NodeConfig config, NodeStatus* next, int* ticks)
      : ActionNodeBase(std::move(name), std::move(config)), next_(next), ticks_(ticks) {}
  void halt() override { resetStatus(); }

 protected:
  NodeStatus tick() override {
    ++*ticks_;
    return *next_;
  }

 private:
  NodeStatus* next_;
  int* ticks_;
};

class PahTest : public ::testing::TestWithParam<std::tuple<bool, NodeStatus>> {
 protected:
  PahTest() {
    const bt::PortsList ports = {bt::InputPort<std::string>("task"), bt::InputPort<std::string>("allocation", "{@allocation}", "")};
    auto add = [&](const char* id, bt::NodeType type) {
      bt::NodeManifest m;
      m.type = type;
      m.id = id;
      m.ports = ports;
      factory_.registerBuilder(m, [this, id = std::string(id)](const std::string& name, bt::NodeConfig c) {
        return std::make_unique<Scripted>(name, std::move(c), &next_[id], &ticks_[id]);
      });
    };
    add("AgentHandler", bt::NodeType::kCondition);
    add("RobotTask", bt::NodeType::kAction);
    add("HumanCommunication", bt::NodeType::kAction);
    factory_.registerBehaviorTreeFromText(kPahTreeXml);
  }
  bt::Tree build() {
    return factory_.createTreeFromText(
        R"(<root BTCPP_format="4"><BehaviorTree ID="M"><SubTree ID="PAH" task="a1"/></BehaviorTree></root>)");
  }
  bt::Factory factory_;
  std::map<std::string, NodeStatus> next_;
  std::map<std::string, int> ticks_;
};

// Tests that the PAH runs the robot branch for a robot and the human branch for a human, and returns the
// status of the branch that ran: RUNNING while it runs, then its SUCCESS or FAILURE.
TEST_P(PahTest, ReturnsTheStatusOfTheBranchThatRan) {
  const auto [robot, branch_status] = GetParam();
  next_["AgentHandler"] = robot ? NodeStatus::kSuccess : NodeStatus::kFailure;
  const char* active = robot ? "RobotTask" : "HumanCommunication";
  const char* other = robot ? "HumanCommunication" : "RobotTask";
  next_[active] = NodeStatus::kRunning;
  next_[other] = NodeStatus::kSuccess;
  bt::Tree tree = build();
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kRunning);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kRunning);
  next_[active] = branch_status;
  EXPECT_EQ(tree.tickOnce(), branch_status);
  EXPECT_EQ(ticks_[active], 3);
  EXPECT_EQ(ticks_[other], 0);
}

INSTANTIATE_TEST_SUITE_P(AllBranches, PahTest,
                         ::testing::Combine(::testing::Bool(),
                                            ::testing::Values(NodeStatus::kSuccess, NodeStatus::kFailure)));

// Tests that the generated standard tree of a job builds, with one RoleAllocator per group.
TEST(StandardTreeTest, OneRoleAllocatorPerGroup) {
  const job::Job job = job::loadJob(WORKCELL_JOBS_DIR "/paper-table2");
  const std::string xml = standardTreeXml(job);
  const bt::TreeDocument doc = bt::parseTreeText(xml, "tree.xml");
  ASSERT_NE(doc.findTree("Job"), nullptr);
  ASSERT_NE(doc.findTree("PAH"), nullptr);
  const auto& groups = doc.findTree("Job")->root.children;
  ASSERT_EQ(groups.size(), 4u);
  EXPECT_EQ(groups[2].id, "RoleAllocator");
  EXPECT_EQ(groups[2].children.size(), 5u);
  EXPECT_NE(doc.findModel("RoleAllocator"), nullptr);
}

}  // namespace
}  // namespace workcell::episode
