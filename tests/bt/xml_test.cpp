#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "fake_nodes.hpp"
#include "workcell/bt/xml_writer.hpp"

namespace workcell::bt {
namespace {

using ::testing::HasSubstr;

class XmlTest : public ::testing::Test {
 protected:
  // expects building xml to fail at line with a message containing what
  void expectError(const std::string& xml, int line, const std::string& what) {
    try {
      TreeDocument doc = parseTreeText(xml, "bad.xml");
      factory_.createTree(doc);
      FAIL() << "expected an error containing: " << what;
    } catch (const ParseError& e) {
      EXPECT_EQ(e.file(), "bad.xml");
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_THAT(e.message(), HasSubstr(what));
      EXPECT_THAT(std::string(e.what()), HasSubstr("bad.xml:" + std::to_string(line) + ": "));
    }
  }
  testing::FakeFactory factory_;
};

const char* kFull = R"(<?xml version="1.0"?>
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence name="top">
      <Control ID="Fallback" name="fb">
        <Action ID="A" name="x"/>
        <Inverter><C name="c"/></Inverter>
      </Control>
      <Parallel success_count="1" failure_count="-1"><A name="p1"/><A name="p2"/></Parallel>
      <SubTree ID="Sub" value="{v}"/>
      <Custom speed="2.5"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Sub">
    <Timeout msec="100"><A name="inner"/></Timeout>
  </BehaviorTree>
  <TreeNodesModel>
    <Action ID="Custom"><input_port name="speed" type="double" default="1.0">m/s</input_port></Action>
  </TreeNodesModel>
</root>)";

void expectSameElement(const XmlElement& a, const XmlElement& b) {
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.isSubTree(), b.isSubTree());
  ASSERT_EQ(a.attributes.size(), b.attributes.size()) << a.id;
  for (std::size_t i = 0; i < a.attributes.size(); ++i) {
    EXPECT_EQ(a.attributes[i].name, b.attributes[i].name);
    EXPECT_EQ(a.attributes[i].value, b.attributes[i].value);
  }
  ASSERT_EQ(a.children.size(), b.children.size()) << a.id;
  for (std::size_t i = 0; i < a.children.size(); ++i) expectSameElement(a.children[i], b.children[i]);
}

// Tests that compact and explicit forms, SubTrees and TreeNodesModel parse into one document.
TEST_F(XmlTest, ParsesBothFormsAndModels) {
  TreeDocument doc = parseTreeText(kFull, "full.xml");
  EXPECT_EQ(doc.main_tree, "Main");
  ASSERT_EQ(doc.trees.size(), 2u);
  EXPECT_EQ(doc.trees[0].root.children[0].id, "Fallback");
  EXPECT_EQ(doc.trees[0].root.children[0].children[0].id, "A");
  ASSERT_NE(doc.findModel("Custom"), nullptr);
  EXPECT_EQ(doc.findModel("Custom")->ports.at(0).type, "double");
  TreeOptions opts;
  opts.allow_model_only = true;
  Tree t = factory_.createTree(doc, {}, nullptr, opts);
  EXPECT_EQ(t.nodeCount(), 12u);
  EXPECT_EQ(t.subtrees().size(), 2u);
}

// Tests that writing a document and parsing it again gives the same trees.
TEST_F(XmlTest, WriteParseRoundTrip) {
  TreeDocument doc = parseTreeText(kFull, "full.xml");
  const std::string written = writeDocumentXml(doc, factory_, true);
  TreeDocument again = parseTreeText(written, "again.xml");
  EXPECT_EQ(again.main_tree, doc.main_tree);
  ASSERT_EQ(again.trees.size(), doc.trees.size());
  for (std::size_t i = 0; i < doc.trees.size(); ++i) {
    EXPECT_EQ(again.trees[i].id, doc.trees[i].id);
    expectSameElement(again.trees[i].root, doc.trees[i].root);
  }
  // the model lists every node type used, the custom one with its port
  for (const char* id : {"Sequence", "Fallback", "Inverter", "Parallel", "Timeout", "A", "C", "Custom"}) {
    EXPECT_NE(again.findModel(id), nullptr) << id;
  }
  EXPECT_EQ(again.findModel("Custom")->ports.at(0).default_value, "1.0");
  EXPECT_EQ(writeDocumentXml(again, factory_, true), written);
}

// Tests that include pulls in trees from another file, relative to the including one.
TEST_F(XmlTest, IncludeResolvesRelativePath) {
  const auto dir = std::filesystem::temp_directory_path() / "workcell_xml_include_test";
  std::filesystem::create_directories(dir / "sub");
  std::ofstream(dir / "sub" / "lib.xml") << R"(<root BTCPP_format="4"><BehaviorTree ID="Lib"><A name="l"/></BehaviorTree></root>)";
  std::ofstream(dir / "main.xml")
      << R"(<root BTCPP_format="4" main_tree_to_execute="Main"><include path="sub/lib.xml"/><BehaviorTree ID="Main"><SubTree ID="Lib"/></BehaviorTree></root>)";
  Tree t = factory_.createTreeFromFile(dir / "main.xml");
  EXPECT_EQ(t.tickOnce(), NodeStatus::kSuccess);
  std::filesystem::remove_all(dir);
}

// Tests the message and line of each kind of broken file.
TEST_F(XmlTest, UnknownNodeType) {
  expectError(testing::xmlTree("<Sequence>\n<Nope/></Sequence>"), 2, "unknown node type 'Nope'");
}
TEST_F(XmlTest, UnknownPort) {
  expectError(testing::xmlTree("\n<Sleep msec=\"1\" speed=\"3\"/>"), 2, "has no port 'speed'");
}
TEST_F(XmlTest, MissingPort) {
  expectError(testing::xmlTree("\n\n<Sleep/>"), 3, "missing its required port 'msec'");
}
TEST_F(XmlTest, DecoratorWithTwoChildren) {
  expectError(testing::xmlTree("\n<Inverter><A name=\"a\"/><A name=\"b\"/></Inverter>"), 2,
              "takes exactly 1 child, found 2");
}
TEST_F(XmlTest, ControlWithoutChildren) {
  expectError(testing::xmlTree("\n<Sequence/>"), 2, "takes at least 1 child, found 0");
}
TEST_F(XmlTest, UnparsableLiteral) {
  expectError(testing::xmlTree("\n<Sleep msec=\"soon\"/>"), 2, "cannot convert 'soon'");
}
TEST_F(XmlTest, UndefinedSubTree) {
  expectError(testing::xmlTree("<Sequence>\n<SubTree ID=\"Ghost\"/></Sequence>"), 2, "SubTree 'Ghost' is not defined");
}
TEST_F(XmlTest, SubTreeIncludesItself) {
  expectError(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
<BehaviorTree ID="Main"><SubTree ID="Loop"/></BehaviorTree>
<BehaviorTree ID="Loop"><Sequence><A name="a"/>
<SubTree ID="Loop"/></Sequence></BehaviorTree></root>)",
              4, "includes itself");
}
// Tests that a closing tag that does not match is reported at its own line, naming the open element.
TEST_F(XmlTest, MalformedXml) {
  expectError("<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"Main\">\n<Sequence>\n</BehaviorTree></root>", 4,
              "malformed XML: </BehaviorTree> does not close <Sequence>, which is open since line 3");
}
TEST_F(XmlTest, WrongFormatVersion) {
  expectError("<root BTCPP_format=\"3\"><BehaviorTree ID=\"M\"><A name=\"a\"/></BehaviorTree></root>", 1,
              "expected \"4\"");
}
TEST_F(XmlTest, OutputPortGivenLiteral) {
  factory_.registerSimpleAction("Out", [](TreeNode&) { return NodeStatus::kSuccess; }, {OutputPort<int>("result")});
  expectError(testing::xmlTree("\n<Out result=\"5\"/>"), 2, "must name a blackboard key");
}
TEST_F(XmlTest, ModelOnlyNodeRejectedWhenRunning) {
  const std::string xml = R"(<root BTCPP_format="4"><BehaviorTree ID="M">
<Custom/></BehaviorTree><TreeNodesModel><Action ID="Custom"/></TreeNodesModel></root>)";
  expectError(xml, 2, "has no implementation");
}

}  // namespace
}  // namespace workcell::bt
