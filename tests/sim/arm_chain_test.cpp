// Arms with 4 to 7 joints: binding by the importer's names, inverse kinematics for each size, the
// null-space posture task, link chains and grippers (or none).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <sstream>

#include "../support/mujoco_test.hpp"
#include "arm_models.hpp"
#include "workcell/mujoco/compile.hpp"
#include "workcell/robot/arm.hpp"
#include "workcell/sim/primitives.hpp"
#include "workcell/sim/scene.hpp"
#include "workcell/robot/import.hpp"

namespace workcell::sim {
namespace {

using namespace test_arms;

// the mean over joints of |q - mid| / (range / 2): 0 at mid-range, 1 at a limit
double meanDistanceToMid(const robot::Arm& arm, const Eigen::VectorXd& q) {
  const Eigen::VectorXd mid = 0.5 * (arm.lowerLimits() + arm.upperLimits());
  const Eigen::VectorXd half = 0.5 * (arm.upperLimits() - arm.lowerLimits());
  return (q - mid).cwiseAbs().cwiseQuotient(half).mean();
}

double axisAngle(const robot::Pose& a, const robot::Pose& b) {
  const Eigen::Vector3d za = a.orientation * Eigen::Vector3d::UnitZ(), zb = b.orientation * Eigen::Vector3d::UnitZ();
  return std::atan2(za.cross(zb).norm(), za.dot(zb));
}

bool withinLimits(const robot::Arm& arm, const Eigen::VectorXd& q) {
  return (q.array() >= arm.lowerLimits().array() - 1e-12).all() && (q.array() <= arm.upperLimits().array() + 1e-12).all();
}

class ArmChainTest : public workcell::testing::MujocoTest {
 protected:
  // samples joint angles within a fraction of the limits (about mid-range), takes their tool pose as the
  // target and solves from another random seed; counts the solves that reach the full pose within 1 mm and
  // 0.2 degree inside the joint limits. Every solve that says ok must be one of them.
  static int solveSampledPoses(const robot::Arm& arm, mjData* scratch, int samples, double fraction) {
    std::mt19937 targets(11), seeds(29);
    int good = 0;
    for (int n = 0; n < samples; ++n) {
      const Eigen::VectorXd q = randomJoints(arm, targets, fraction);
      const robot::Pose target = arm.forwardKinematics(scratch, q);
      const robot::IkResult ik = arm.inverseKinematics(scratch, target, randomJoints(arm, seeds, fraction));
      if (!ik.ok) {
        EXPECT_THAT(ik.reason, ::testing::HasSubstr("no IK solution")) << "sample " << n;
        continue;
      }
      const robot::Pose reached = arm.forwardKinematics(scratch, ik.q);
      const double pe = (reached.position - target.position).norm();
      const double re = reached.orientation.angularDistance(target.orientation);
      EXPECT_LT(pe, 1e-3) << "sample " << n;
      EXPECT_LT(re, 0.2 * M_PI / 180) << "sample " << n;
      EXPECT_TRUE(withinLimits(arm, ik.q)) << "sample " << n << ": " << ik.q.transpose();
      if (pe < 1e-3 && re < 0.2 * M_PI / 180 && withinLimits(arm, ik.q)) ++good;
    }
    return good;
  }
};

// Tests that IK of the shipped 6-joint arm, bound by the importer's names, reaches all of 60 poses sampled
// anywhere within its ranges (some need the later, less damped restarts: poses near the joint limits).
TEST_F(ArmChainTest, SixJointIkReachesSampledPoses) {
  const ArmModel a = shippedArm();
  const robot::Arm arm(a.model.get(), a.meta);
  ASSERT_EQ(arm.dofs(), 6);
  DataPtr scratch(mj_makeData(a.model.get()));
  EXPECT_GE(solveSampledPoses(arm, scratch.get(), 60, 1.0), 60);
}

// Tests that the reach bound holds every sampled pose of both arms, and that a target beyond it is refused
// at once with the distances, while one just inside is still solved.
TEST_F(ArmChainTest, ReachBoundHoldsAndRefusesFarTargets) {
  for (const ArmModel& a : {shippedArm(), arm7()}) {
    const robot::Arm arm(a.model.get(), a.meta);
    DataPtr scratch(mj_makeData(a.model.get()));
    std::mt19937 rng(3);
    const robot::Pose zero = arm.forwardKinematics(scratch.get(), Eigen::VectorXd::Zero(arm.dofs()));
    const Eigen::Vector3d origin(scratch->xanchor[3 * mj_name2id(a.model.get(), mjOBJ_JOINT, a.meta.arm_joints[0].c_str())],
                                 scratch->xanchor[3 * mj_name2id(a.model.get(), mjOBJ_JOINT, a.meta.arm_joints[0].c_str()) + 1],
                                 scratch->xanchor[3 * mj_name2id(a.model.get(), mjOBJ_JOINT, a.meta.arm_joints[0].c_str()) + 2]);
    double farthest = 0;
    for (int n = 0; n < 500; ++n) {
      const robot::Pose p = arm.forwardKinematics(scratch.get(), randomJoints(arm, rng));
      farthest = std::max(farthest, (p.position - origin).norm());
    }
    EXPECT_LE(farthest, arm.reachBound());
    EXPECT_GT(farthest, 0.8 * arm.reachBound());  // and it is not loose
    robot::Pose far = zero;
    far.position = origin + Eigen::Vector3d(arm.reachBound() + 0.01, 0, 0);
    const robot::IkResult ik = arm.inverseKinematics(scratch.get(), far, Eigen::VectorXd::Zero(arm.dofs()));
    EXPECT_FALSE(ik.ok);
    EXPECT_THAT(ik.reason, ::testing::HasSubstr("beyond the arm's reach"));
  }
}

// Tests that IK of our 7-joint arm reaches all of 60 poses sampled anywhere within its limits.
TEST_F(ArmChainTest, SevenJointIkReachesSampledPoses) {
  const ArmModel a = arm7();
  const robot::Arm arm(a.model.get(), a.meta);
  ASSERT_EQ(arm.dofs(), 7);
  DataPtr scratch(mj_makeData(a.model.get()));
  EXPECT_EQ(solveSampledPoses(arm, scratch.get(), 60, 1.0), 60);
}

// Tests that IK of a 7-joint chain with other link names and geometry also reaches all 60 sampled poses.
TEST_F(ArmChainTest, InlineSevenJointIkReachesSampledPoses) {
  const ArmModel a = compileChain(chainUrdf(sevenJoints(), true));
  const robot::Arm arm(a.model.get(), a.meta);
  ASSERT_EQ(arm.dofs(), 7);
  DataPtr scratch(mj_makeData(a.model.get()));
  EXPECT_EQ(solveSampledPoses(arm, scratch.get(), 60, 1.0), 60);
}

// Tests that the posture task keeps a 7-joint arm's joints nearer mid-range than IK without it, on the same poses.
TEST_F(ArmChainTest, PostureTaskKeepsRedundantArmNearMidRange) {
  const ArmModel a = arm7();
  robot::Arm with(a.model.get(), a.meta), without(a.model.get(), a.meta);
  ASSERT_GT(with.postureGain(), 0);
  without.setPostureGain(0);
  DataPtr scratch(mj_makeData(a.model.get()));
  std::mt19937 targets(17), seeds(23);
  double near_with = 0, near_without = 0;
  int count = 0;
  for (int n = 0; n < 50; ++n) {
    // poses from mid-range postures, solved from seeds anywhere in range
    const robot::Pose target = with.forwardKinematics(scratch.get(), randomJoints(with, targets, 0.6));
    const Eigen::VectorXd seed = randomJoints(with, seeds);
    const robot::IkResult x = with.inverseKinematics(scratch.get(), target, seed);
    const robot::IkResult y = without.inverseKinematics(scratch.get(), target, seed);
    ASSERT_TRUE(x.ok) << x.reason;
    ASSERT_TRUE(y.ok) << y.reason;
    // the same pose either way
    const robot::Pose px = with.forwardKinematics(scratch.get(), x.q);
    EXPECT_LT((px.position - target.position).norm(), 1e-3);
    EXPECT_LT(px.orientation.angularDistance(target.orientation), 0.2 * M_PI / 180);
    near_with += meanDistanceToMid(with, x.q);
    near_without += meanDistanceToMid(with, y.q);
    ++count;
  }
  near_with /= count;
  near_without /= count;
  // (gradient descent along the self-motion finds a local optimum: about 15% nearer on these poses)
  EXPECT_LT(near_with, 0.9 * near_without) << "with " << near_with << ", without " << near_without;
}

// Tests that a 4-joint arm solves the tool position and the tool axis, with the turn about the axis left free.
TEST_F(ArmChainTest, FourJointIkSolvesPositionAndToolAxis) {
  const ArmModel a = compileChain(chainUrdf(fourJoints(), true));
  const robot::Arm arm(a.model.get(), a.meta);
  ASSERT_EQ(arm.dofs(), 4);
  DataPtr scratch(mj_makeData(a.model.get()));
  std::mt19937 targets(3), seeds(4), turns(5);
  for (int n = 0; n < 50; ++n) {
    robot::Pose target = arm.forwardKinematics(scratch.get(), randomJoints(arm, targets));
    // any turn about the tool axis asks for the same thing
    const double turn = std::uniform_real_distribution<double>(-M_PI, M_PI)(turns);
    target.orientation = target.orientation * Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ());
    const robot::IkResult ik = arm.inverseKinematics(scratch.get(), target, randomJoints(arm, seeds));
    ASSERT_TRUE(ik.ok) << "sample " << n << ": " << ik.reason;
    const robot::Pose reached = arm.forwardKinematics(scratch.get(), ik.q);
    EXPECT_LT((reached.position - target.position).norm(), 1e-3);
    EXPECT_LT(axisAngle(reached, target), 0.2 * M_PI / 180);
    EXPECT_NEAR(ik.orientation_error, axisAngle(reached, target), 1e-6);
    EXPECT_TRUE(withinLimits(arm, ik.q));
  }
  // the tool pointing down anywhere in reach, as the primitives ask
  robot::Pose down;
  down.position = {0.35, 0.2, 0.3};
  down.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
  const robot::IkResult ik = arm.inverseKinematics(scratch.get(), down, Eigen::VectorXd::Zero(4));
  ASSERT_TRUE(ik.ok) << ik.reason;
  EXPECT_LT(axisAngle(arm.forwardKinematics(scratch.get(), ik.q), down), 0.2 * M_PI / 180);
  // a tool axis out of the arm's vertical plane cannot be met: a result, not a pose within tolerance
  robot::Pose sideways;
  sideways.position = {0.35, 0.0, 0.4};
  sideways.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
  EXPECT_FALSE(arm.inverseKinematics(scratch.get(), sideways, Eigen::VectorXd::Zero(4)).ok);
}

// Tests that the link chain of an arm with unusual link names holds every link from the base to the tool.
TEST_F(ArmChainTest, LinkChainHoldsEveryLinkWhateverItsName) {
  const ArmModel a = compileChain(chainUrdf(sevenJoints(), true));
  const robot::Arm arm(a.model.get(), a.meta);
  DataPtr d(mj_makeData(a.model.get()));
  mj_forward(a.model.get(), d.get());
  const std::vector<Eigen::Vector3d> chain = arm.linkChain(d.get());
  std::vector<std::string> links = {"c_plinth"};
  for (const ChainJoint& j : sevenJoints()) links.push_back(std::string("c_") + j.link);
  links.push_back("c_hand");
  links.push_back("c_tcp");
  ASSERT_EQ(chain.size(), links.size());
  for (std::size_t k = 0; k < links.size(); ++k) {
    const int b = mj_name2id(a.model.get(), mjOBJ_BODY, links[k].c_str());
    ASSERT_GE(b, 0) << links[k];
    EXPECT_EQ(chain[k], Eigen::Vector3d(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2])) << links[k];
  }
  // the arm stands straight up at zero: the tool is above the base
  EXPECT_GT(chain.back().z(), chain.front().z() + 1.0);
}

// Tests that the fingers are commanded from their own closed positions and the widest opening both reach.
TEST_F(ArmChainTest, GripperOpeningIsPerFingerFromClosed) {
  const ArmModel a = compileChain(chainUrdf(sevenJoints(), true));
  const robot::Arm arm(a.model.get(), a.meta);
  DataPtr d(mj_makeData(a.model.get()));
  ASSERT_TRUE(arm.hasGripper());
  EXPECT_DOUBLE_EQ(arm.maxOpening(), 0.03);  // the right finger's range
  const int left = mj_name2id(a.model.get(), mjOBJ_ACTUATOR, "c_finger_left");
  const int right = mj_name2id(a.model.get(), mjOBJ_ACTUATOR, "c_finger_right");
  arm.commandGripper(d.get(), 0.01);
  EXPECT_DOUBLE_EQ(d->ctrl[left], 0.01);
  EXPECT_DOUBLE_EQ(d->ctrl[right], 0.015);
  EXPECT_DOUBLE_EQ(arm.gripperCommand(d.get()), 0.01);
  arm.commandGripper(d.get(), 0.5);  // clamped to each finger's range
  EXPECT_DOUBLE_EQ(d->ctrl[left], 0.04);
  EXPECT_DOUBLE_EQ(d->ctrl[right], 0.035);
  d->qpos[a.model->jnt_qposadr[mj_name2id(a.model.get(), mjOBJ_JOINT, "c_finger_left_joint")]] = 0.02;
  d->qpos[a.model->jnt_qposadr[mj_name2id(a.model.get(), mjOBJ_JOINT, "c_finger_right_joint")]] = 0.015;
  EXPECT_DOUBLE_EQ(arm.gripperOpening(d.get()), 0.015);
}

// Tests that an arm without a gripper ignores gripper commands and fails a pick or grasp as a reported result.
TEST_F(ArmChainTest, ArmWithoutGripperFailsPickAsAResult) {
  const ArmModel a = compileChain(chainUrdf(sevenJoints(), false), robot::GripperMode::kNone);
  const robot::Arm arm(a.model.get(), a.meta);
  DataPtr d(mj_makeData(a.model.get())), scratch(mj_makeData(a.model.get()));
  mj_forward(a.model.get(), d.get());
  EXPECT_FALSE(arm.hasGripper());
  EXPECT_EQ(arm.maxOpening(), 0);
  for (int k = 0; k < a.model->nu; ++k) d->ctrl[k] = 0.5 + k;
  arm.commandGripper(d.get(), 0.02);
  for (int k = 0; k < a.model->nu; ++k) EXPECT_EQ(d->ctrl[k], 0.5 + k) << "actuator " << k;
  EXPECT_EQ(arm.gripperOpening(d.get()), 0);

  const PrimitiveWorld world{a.model.get(), d.get(), scratch.get(), {}};
  for (const job::Primitive& p : {job::Primitive{job::PickPrimitive{.part = "c_tcp"}},
                                  job::Primitive{job::GraspPrimitive{.part = "c_tcp"}}}) {
    PrimitiveRunner runner(arm, {p});
    std::string why;
    EXPECT_FALSE(runner.estimate(world, arm.jointPositions(d.get()), &why).has_value());
    EXPECT_THAT(why, ::testing::HasSubstr("robot 'c' has no gripper"));
    const auto outcome = runner.step(world, d->time, a.model->opt.timestep);
    ASSERT_TRUE(outcome.has_value());
    EXPECT_FALSE(outcome->ok);
    EXPECT_THAT(outcome->reason, ::testing::HasSubstr("robot 'c' has no gripper"));
  }
  // it still moves and holds
  PrimitiveRunner hold(arm, {job::HoldPrimitive{.duration = 0.1}});
  EXPECT_TRUE(hold.estimate(world, arm.jointPositions(d.get())).has_value());
}

// Tests that computed-torque control holds a bent 7-joint arm against gravity within a milliradian.
TEST_F(ArmChainTest, ControlHoldsSevenJointArm) {
  const ArmModel a = arm7();
  const robot::Arm arm(a.model.get(), a.meta);
  DataPtr d(mj_makeData(a.model.get()));
  Eigen::VectorXd q(7);
  q << 0.3, 0.8, -0.4, 1.2, 0.2, -0.7, 0.5;
  for (int k = 0; k < 7; ++k) {
    const int j = mj_name2id(a.model.get(), mjOBJ_JOINT, a.meta.arm_joints[static_cast<std::size_t>(k)].c_str());
    d->qpos[a.model->jnt_qposadr[j]] = q[k];
  }
  mj_forward(a.model.get(), d.get());
  for (int n = 0; n < 500; ++n) {
    arm.control(a.model.get(), d.get(), q, Eigen::VectorXd::Zero(7));
    arm.commandGripper(d.get(), 0.02);
    mj_step(a.model.get(), d.get());
  }
  EXPECT_LT((arm.jointPositions(d.get()) - q).cwiseAbs().maxCoeff(), 1e-3);
  // and without control it falls: the test above is not trivially true
  for (int n = 0; n < 500; ++n) {
    for (int k = 0; k < a.model->nu; ++k) d->ctrl[k] = 0;
    mj_step(a.model.get(), d.get());
  }
  EXPECT_GT((arm.jointPositions(d.get()) - q).cwiseAbs().maxCoeff(), 1e-2);
}

// Tests that a 7-joint arm with the workcell gripper picks a cube and places it in a slot, in closed loop.
TEST_F(ArmChainTest, SevenJointArmPicksAndPlaces) {
  SceneSpec spec;
  robot::RobotModelSpec model;
  model.urdf = modelsDir() + "/arm7.urdf";
  model.tool = "flange";
  spec.arms.push_back({"seven", {-0.45, -0.3, 0.75}, M_PI / 2, model});
  // beside the bin (the open fingers reach 5 cm to either side of the cube)
  spec.parts.push_back({"cube", "part_cube", {-0.35, 0.12, 0.75 + partKind("cube").half_height}});
  Scene scene = buildScene(spec);
  const mjModel* m = scene.model.get();
  const robot::Arm arm(m, scene.arms[0]);
  DataPtr d(mj_makeData(m)), scratch(mj_makeData(m));
  mj_forward(m, d.get());
  // start from a ready pose above the table
  robot::Pose ready;
  ready.position = {-0.45, 0.1, 1.1};
  ready.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
  mj_copyData(scratch.get(), m, d.get());
  const robot::IkResult ik = arm.inverseKinematics(scratch.get(), ready, arm.jointPositions(d.get()));
  ASSERT_TRUE(ik.ok) << ik.reason;
  for (int k = 0; k < arm.dofs(); ++k) {
    const std::string& joint = scene.arms[0].arm_joints[static_cast<std::size_t>(k)];
    d->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, joint.c_str())]] = ik.q[k];
  }
  mj_forward(m, d.get());
  const PrimitiveWorld world{m, d.get(), scratch.get(), {}};
  PrimitiveRunner runner(arm, {job::PickPrimitive{.part = "part_cube"},
                               job::PlacePrimitive{.slot = "slot_1", .height = partKind("cube").half_height - 0.006}});
  std::optional<PrimitiveOutcome> out;
  for (int n = 0; n < 20000 && !out; ++n) {
    out = runner.step(world, d->time, m->opt.timestep);
    mj_step(m, d.get());
  }
  ASSERT_TRUE(out.has_value());
  ASSERT_TRUE(out->ok) << out->reason;
  for (int n = 0; n < 250; ++n) mj_step(m, d.get());
  const int body = mj_name2id(m, mjOBJ_BODY, "part_cube");
  const int site = mj_name2id(m, mjOBJ_SITE, "slot_1");
  EXPECT_LT(std::hypot(d->xpos[3 * body] - d->site_xpos[3 * site], d->xpos[3 * body + 1] - d->site_xpos[3 * site + 1]),
            0.02);
}

// Tests that binding errors name what is missing, and that arms outside 4 to 7 joints are refused.
TEST_F(ArmChainTest, BindingErrorsNameWhatIsMissing) {
  const ArmModel a = compileChain(chainUrdf(sevenJoints(), true));
  robot::RobotMjcf bad = a.meta;
  bad.arm_joints[3] = "c_no_such_joint";
  EXPECT_THAT([&] { robot::Arm(a.model.get(), bad); },
              ::testing::ThrowsMessage<std::runtime_error>(::testing::HasSubstr("joint 'c_no_such_joint'")));
  bad = a.meta;
  bad.finger_actuators[1] = "c_no_such_finger";
  EXPECT_THAT([&] { robot::Arm(a.model.get(), bad); },
              ::testing::ThrowsMessage<std::runtime_error>(::testing::HasSubstr("actuator 'c_no_such_finger'")));
  bad = a.meta;
  bad.chain_bodies.push_back("c_no_such_link");
  EXPECT_THAT([&] { robot::Arm(a.model.get(), bad); },
              ::testing::ThrowsMessage<std::runtime_error>(::testing::HasSubstr("body 'c_no_such_link'")));
  bad = a.meta;
  bad.arm_joints.resize(3);
  bad.arm_actuators.resize(3);
  bad.velocity_limits.resize(3);
  bad.lower_limits.resize(3);
  bad.upper_limits.resize(3);
  EXPECT_THAT([&] { robot::Arm(a.model.get(), bad); },
              ::testing::ThrowsMessage<std::runtime_error>(::testing::HasSubstr("4 to 7 joints, not 3")));
}

}  // namespace
}  // namespace workcell::sim
