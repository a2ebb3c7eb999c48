#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fake_nodes.hpp"

namespace demo {
struct Pose2D {
  double x = 0, y = 0, theta = 0;
};
}  // namespace demo

namespace workcell::bt {

// a user type converts through a specialisation, as in BehaviorTree.CPP
template <>
demo::Pose2D convertFromString<demo::Pose2D>(std::string_view text) {
  auto parts = splitString(text, ';');
  if (parts.size() != 3) throw RuntimeError("a Pose2D is written x;y;theta, not '" + std::string(text) + "'");
  return {convertFromString<double>(parts[0]), convertFromString<double>(parts[1]),
          convertFromString<double>(parts[2])};
}

namespace {

using ::testing::HasSubstr;
using testing::xmlTree;

// a node that copies typed inputs to outputs, so tests can observe what the port layer did
class Probe : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;
  static PortsList providedPorts() {
    return {InputPort<int>("count"), InputPort<double>("ratio", "0.5", "a ratio"),
            InputPort<std::vector<double>>("weights", "", ""), InputPort<demo::Pose2D>("pose", "0;0;0", ""),
            InputPort<bool>("flag", "false", ""), OutputPort<int>("doubled")};
  }
  static inline int last_count = 0;
  static inline double last_ratio = 0;
  static inline std::vector<double> last_weights;
  static inline demo::Pose2D last_pose;
  static inline bool last_flag = false;

 protected:
  NodeStatus syncTick() override {
    auto count = getInput<int>("count");
    if (!count) return NodeStatus::kFailure;
    last_count = *count;
    last_ratio = getInput<double>("ratio").value();
    last_weights = getInput<std::vector<double>>("weights").value();
    last_pose = getInput<demo::Pose2D>("pose").value();
    last_flag = getInput<bool>("flag").value();
    (void)setOutput("doubled", *count * 2);
    return NodeStatus::kSuccess;
  }
};

// a node with a double port named like Probe's int output, to provoke type conflicts
class DoubleReader : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;
  static PortsList providedPorts() { return {InputPort<double>("value")}; }

 protected:
  NodeStatus syncTick() override { return NodeStatus::kSuccess; }
};

class PortsTest : public ::testing::Test {
 protected:
  PortsTest() {
    factory_.registerNodeType<Probe>("Probe");
    factory_.registerNodeType<DoubleReader>("DoubleReader");
  }
  Factory factory_;
};

// Tests that literals convert to numbers, bools, ;-separated vectors and user types.
TEST_F(PortsTest, LiteralsConvert) {
  Tree t = factory_.createTreeFromText(
      xmlTree(R"(<Probe count="7" ratio="0.25" weights="1;2.5;3" pose="1;2;0.5" flag="true" doubled="{d}"/>)"));
  EXPECT_EQ(t.tickOnce(), NodeStatus::kSuccess);
  EXPECT_EQ(Probe::last_count, 7);
  EXPECT_DOUBLE_EQ(Probe::last_ratio, 0.25);
  EXPECT_EQ(Probe::last_weights, (std::vector<double>{1, 2.5, 3}));
  EXPECT_DOUBLE_EQ(Probe::last_pose.y, 2);
  EXPECT_TRUE(Probe::last_flag);
  EXPECT_EQ(t.rootBlackboard()->get<int>("d").value(), 14);
}

// Tests that a port left out takes its declared default.
TEST_F(PortsTest, DefaultsApply) {
  Tree t = factory_.createTreeFromText(xmlTree(R"(<Probe count="1" doubled="{d}"/>)"));
  t.tickOnce();
  EXPECT_DOUBLE_EQ(Probe::last_ratio, 0.5);
  EXPECT_FALSE(Probe::last_flag);
}

// Tests that {key} reads the blackboard and {=} uses the port's own name as key.
TEST_F(PortsTest, BlackboardRemapping) {
  auto bb = Blackboard::create();
  bb->set<int>("n", 21);
  bb->set<int>("count", 5);
  Tree t = factory_.createTreeFromText(
      xmlTree(R"(<Sequence><Probe count="{n}" doubled="{out}"/><Probe count="{=}" doubled="{=}"/></Sequence>)"), bb);
  EXPECT_EQ(t.tickOnce(), NodeStatus::kSuccess);
  EXPECT_EQ(bb->get<int>("out").value(), 42);
  EXPECT_EQ(bb->get<int>("doubled").value(), 10);
}

// Tests that a string stored by SetBlackboard converts to the typed port that reads it.
TEST_F(PortsTest, SetBlackboardStringConvertsOnRead) {
  Tree t = factory_.createTreeFromText(xmlTree(
      R"(<Sequence><SetBlackboard value="12" output_key="n"/><Probe count="{n}" doubled="{out}"/></Sequence>)"));
  EXPECT_EQ(t.tickOnce(), NodeStatus::kSuccess);
  EXPECT_EQ(t.rootBlackboard()->get<int>("out").value(), 24);
}

// Tests that an unset blackboard key makes getInput return an error value, not throw.
TEST_F(PortsTest, MissingBlackboardValueIsAnErrorValue) {
  Tree t = factory_.createTreeFromText(xmlTree(R"(<Probe count="{missing}" doubled="{out}"/>)"));
  EXPECT_EQ(t.tickOnce(), NodeStatus::kFailure);
}

// Tests that two ports of different types on one key are rejected when the tree is built.
TEST_F(PortsTest, TypeConflictOnKeyIsRejected) {
  try {
    factory_.createTreeFromText(
        xmlTree(R"(<Sequence><Probe count="1" doubled="{x}"/>
<DoubleReader value="{x}"/></Sequence>)"));
    FAIL() << "expected a ParseError";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_THAT(e.message(), HasSubstr("declared with type int"));
    EXPECT_THAT(e.message(), HasSubstr("double"));
  }
}

// Tests that once a key has a type, writing another type throws.
TEST_F(PortsTest, BlackboardTypeStays) {
  auto bb = Blackboard::create();
  bb->set<int>("k", 1);
  EXPECT_NO_THROW(bb->set<int>("k", 2));
  EXPECT_NO_THROW(bb->set<std::string>("k", "3"));  // a string converts
  EXPECT_EQ(bb->get<int>("k").value(), 3);
  try {
    bb->set<double>("k", 1.5);
    FAIL();
  } catch (const RuntimeError& e) {
    EXPECT_THAT(e.what(), HasSubstr("once declared"));
  }
}

// Tests that a missing required port is rejected with its name.
TEST_F(PortsTest, MissingRequiredPort) {
  try {
    factory_.createTreeFromText(xmlTree(R"(<Probe doubled="{d}"/>)"));
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_THAT(e.message(), HasSubstr("missing its required port 'count'"));
  }
}

// Tests that a SubTree sees only what is remapped into it, and writes back through the remapping.
TEST_F(PortsTest, SubTreeRemapping) {
  const char* xml = R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main"><Sequence>
    <SetBlackboard value="4" output_key="outer_in"/>
    <SubTree ID="Sub" in="{outer_in}" out="{outer_out}" literal="3"/>
  </Sequence></BehaviorTree>
  <BehaviorTree ID="Sub"><Sequence><Probe count="{in}" doubled="{out}"/><Probe count="{literal}" doubled="{local}"/></Sequence></BehaviorTree>
</root>)";
  Tree t = factory_.createTreeFromText(xml);
  EXPECT_EQ(t.tickOnce(), NodeStatus::kSuccess);
  EXPECT_EQ(t.rootBlackboard()->get<int>("outer_out").value(), 8);
  EXPECT_EQ(t.rootBlackboard()->getEntry("local"), nullptr);  // stays inside the subtree
  EXPECT_EQ(t.subtrees().at(1)->blackboard->get<int>("local").value(), 6);
}

// Tests that _autoremap exposes every parent key to the SubTree.
TEST_F(PortsTest, SubTreeAutoremap) {
  const char* xml = R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main"><Sequence><SetBlackboard value="5" output_key="count"/><SubTree ID="Sub" _autoremap="true"/></Sequence></BehaviorTree>
  <BehaviorTree ID="Sub"><Probe count="{count}" doubled="{doubled}"/></BehaviorTree>
</root>)";
  Tree t = factory_.createTreeFromText(xml);
  EXPECT_EQ(t.tickOnce(), NodeStatus::kSuccess);
  EXPECT_EQ(t.rootBlackboard()->get<int>("doubled").value(), 10);
}

}  // namespace
}  // namespace workcell::bt
