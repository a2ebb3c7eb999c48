// The robot model rules that job.yaml and `workcell robot check` share.
#include "workcell/job/robot_rules.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace workcell::job {
namespace {

// Tests that the file name says the model's format, and nothing else is taken for a model.
TEST(RobotRulesTest, ModelFormat) {
  EXPECT_EQ(modelFormatOf("a/arm.urdf"), ModelFormat::kUrdf);
  EXPECT_EQ(modelFormatOf("arm.xml"), ModelFormat::kMjcf);
  EXPECT_EQ(modelFormatOf("arm.mjcf"), ModelFormat::kMjcf);
  EXPECT_FALSE(modelFormatOf("arm.dae"));
  EXPECT_FALSE(modelFormatOf("arm"));
}

// Tests the bounds of the tool centre point: within 1 m and 360 degrees, the bounds included.
TEST(RobotRulesTest, TcpBounds) {
  EXPECT_TRUE(tcpOffsetFits({0, 0, 1}));
  EXPECT_TRUE(tcpOffsetFits({-1, 0.5, 0}));
  EXPECT_FALSE(tcpOffsetFits({0, 0, 1.01}));
  EXPECT_FALSE(tcpOffsetFits({-5, 0, 0}));
  EXPECT_TRUE(tcpRpyFits({360, -360, 0}));
  EXPECT_FALSE(tcpRpyFits({0, 361, 0}));
}

// Tests the grippers and how fingers fit them.
TEST(RobotRulesTest, GrippersAndFingers) {
  for (const Gripper g : {Gripper::kWorkcell, Gripper::kOwn, Gripper::kNone}) EXPECT_EQ(gripperNamed(toString(g)), g);
  EXPECT_FALSE(gripperNamed("claw"));
  EXPECT_FALSE(gripperNamed(""));
  EXPECT_EQ(fingersFit(Gripper::kOwn, true), FingersFit::kFits);
  EXPECT_EQ(fingersFit(Gripper::kOwn, false), FingersFit::kMissing);
  EXPECT_EQ(fingersFit(Gripper::kWorkcell, true), FingersFit::kNotOwn);
  EXPECT_EQ(fingersFit(Gripper::kNone, false), FingersFit::kFits);
  EXPECT_FALSE(repeatedFinger({}));
  EXPECT_FALSE(repeatedFinger({"a", "b"}));
  EXPECT_EQ(repeatedFinger({"a", "b", "c", "b", "a"}), 3u);
}

}  // namespace
}  // namespace workcell::job
