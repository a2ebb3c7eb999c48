// Physics in the loop: the arm's kinematics, planning and control on the real compiled workcell.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "../support/mujoco_test.hpp"
#include "workcell/robot/arm.hpp"
#include "workcell/robot/joint_planner.hpp"
#include "workcell/sim/primitives.hpp"
#include "workcell/sim/scene.hpp"

namespace workcell::sim {
namespace {

// fails the current test on any MuJoCo warning, as MuJoCo's own tests do
class ArmTest : public workcell::testing::MujocoTest {
 protected:
  void SetUp() override {
    MujocoTest::SetUp();
    SceneSpec spec;
    spec.arms.push_back({"left", {-0.45, -0.3, 0.75}, M_PI / 2});
    for (const auto& kind : partKinds()) spec.parts.push_back({kind, "part_" + kind, {0, 0, 0}});
    // the parts in a row on the table, in front of the arm, clear of the bin and the tray (the open
    // fingers reach 5 cm to either side of a part)
    for (std::size_t k = 0; k < spec.parts.size(); ++k) {
      spec.parts[k].pos = {-0.42 + 0.1 * static_cast<double>(k), 0.15, 0.75 + partKind(spec.parts[k].kind).half_height};
    }
    scene_ = buildScene(spec);
    data_.reset(mj_makeData(scene_.model.get()));
    scratch_.reset(mj_makeData(scene_.model.get()));
    mj_forward(scene_.model.get(), data_.get());
    arm_ = std::make_unique<robot::Arm>(scene_.model.get(), scene_.arms[0]);
    // start from a ready pose, the tool pointing down 0.35 m above the table in front of the base
    robot::Pose ready;
    ready.position = {-0.45, 0.1, 1.1};
    ready.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
    mj_copyData(scratch_.get(), scene_.model.get(), data_.get());
    const robot::IkResult ik = arm_->inverseKinematics(scratch_.get(), ready, arm_->jointPositions(data_.get()));
    ASSERT_TRUE(ik.ok) << ik.reason;
    for (int k = 0; k < arm_->dofs(); ++k) {
      const std::string& joint = scene_.arms[0].arm_joints[static_cast<std::size_t>(k)];
      data_->qpos[scene_.model->jnt_qposadr[mj_name2id(scene_.model.get(), mjOBJ_JOINT, joint.c_str())]] = ik.q[k];
    }
    mj_forward(scene_.model.get(), data_.get());
  }

  PrimitiveWorld world() { return {scene_.model.get(), data_.get(), scratch_.get(), {}}; }

  // runs a primitive sequence to its end; the outcome and the simulated time it took
  std::pair<PrimitiveOutcome, double> run(PrimitiveRunner& runner, double limit = 30) {
    const mjModel* m = scene_.model.get();
    const double t0 = data_->time;
    while (data_->time - t0 < limit) {
      if (auto out = runner.step(world(), data_->time, m->opt.timestep)) return {*out, data_->time - t0};
      mj_step(m, data_.get());
    }
    return {PrimitiveOutcome{false, "test limit"}, limit};
  }

  Scene scene_;
  DataPtr data_, scratch_;
  std::unique_ptr<robot::Arm> arm_;
};

// Tests that IK reaches 20 random reachable poses within 2 mm and 1 degree, from the starting pose.
TEST_F(ArmTest, IkReachesRandomReachablePoses) {
  std::mt19937 rng(7);
  const Eigen::VectorXd lo = arm_->lowerLimits(), hi = arm_->upperLimits();
  const Eigen::VectorXd seed = arm_->jointPositions(data_.get());
  for (int n = 0; n < 20; ++n) {
    Eigen::VectorXd q(arm_->dofs());
    for (int k = 0; k < arm_->dofs(); ++k) q[k] = std::uniform_real_distribution<double>(0.6 * lo[k], 0.6 * hi[k])(rng);
    const robot::Pose target = arm_->forwardKinematics(scratch_.get(), q);
    const robot::IkResult ik = arm_->inverseKinematics(scratch_.get(), target, seed);
    ASSERT_TRUE(ik.ok) << ik.reason;
    const robot::Pose reached = arm_->forwardKinematics(scratch_.get(), ik.q);
    EXPECT_LT((reached.position - target.position).norm(), 2e-3);
    EXPECT_LT(reached.orientation.angularDistance(target.orientation), M_PI / 180);
    EXPECT_TRUE((ik.q.array() >= lo.array() - 1e-9).all() && (ik.q.array() <= hi.array() + 1e-9).all());
  }
}

// Tests that a pose far out of reach is a result value with a reason, not an exception.
TEST_F(ArmTest, UnreachableTargetIsAResult) {
  robot::Pose far;
  far.position = {3.0, 3.0, 3.0};
  const robot::IkResult ik = arm_->inverseKinematics(scratch_.get(), far, arm_->jointPositions(data_.get()));
  EXPECT_FALSE(ik.ok);
  EXPECT_THAT(ik.reason, ::testing::HasSubstr("no IK solution"));
  PrimitiveRunner runner(*arm_, {job::MovePrimitive{.position = job::Vec3{3, 3, 3}}});
  std::string why;
  EXPECT_FALSE(runner.estimate(world(), arm_->jointPositions(data_.get()), &why).has_value());
  EXPECT_THAT(why, ::testing::HasSubstr("no IK solution"));
  auto [outcome, t] = run(runner);
  EXPECT_FALSE(outcome.ok);
}

// Tests that planned joint moves and straight lines never exceed the URDF velocity limits.
TEST_F(ArmTest, TrajectoriesRespectVelocityLimits) {
  std::mt19937 rng(3);
  const Eigen::VectorXd lo = arm_->lowerLimits(), hi = arm_->upperLimits();
  for (int n = 0; n < 10; ++n) {
    Eigen::VectorXd a(arm_->dofs()), b(arm_->dofs());
    for (int k = 0; k < arm_->dofs(); ++k) {
      a[k] = std::uniform_real_distribution<double>(0.5 * lo[k], 0.5 * hi[k])(rng);
      b[k] = std::uniform_real_distribution<double>(0.5 * lo[k], 0.5 * hi[k])(rng);
    }
    const robot::JointPath path = arm_->planJointMove(a, b);
    EXPECT_LE(path.velocityRatio(arm_->velocityLimits()), 1.0 + 1e-6);
    EXPECT_LT((path.points.back() - b).norm(), 1e-9) << path.points.back().transpose() << " vs " << b.transpose();
  }
  const Eigen::VectorXd q0 = arm_->jointPositions(data_.get());
  robot::Pose target = arm_->forwardKinematics(scratch_.get(), q0);
  target.position += Eigen::Vector3d(0.1, 0.15, -0.1);
  auto line = arm_->planLinearMove(scratch_.get(), q0, target, 0.5);
  ASSERT_TRUE(line.has_value());
  EXPECT_LE(line->velocityRatio(arm_->velocityLimits()), 1.0 + 1e-6);
}

// Tests that a move ends within 5 mm of its target in closed loop, in about the estimated time.
TEST_F(ArmTest, MoveEndsAtTargetInEstimatedTime) {
  PrimitiveRunner runner(*arm_, {job::MovePrimitive{.position = job::Vec3{-0.3, 0.0, 0.95}}});
  const auto estimate = runner.estimate(world(), arm_->jointPositions(data_.get()));
  ASSERT_TRUE(estimate.has_value());
  auto [outcome, took] = run(runner);
  ASSERT_TRUE(outcome.ok) << outcome.reason;
  const int site = arm_->tcpSite();
  const Eigen::Vector3d tcp(data_->site_xpos[3 * site], data_->site_xpos[3 * site + 1], data_->site_xpos[3 * site + 2]);
  EXPECT_LT((tcp - Eigen::Vector3d(-0.3, 0.0, 0.95)).norm(), 5e-3);
  EXPECT_NEAR(took, *estimate, 0.2 * *estimate);
}

}  // namespace
}  // namespace workcell::sim

namespace workcell::sim {
namespace {

class GraspTest : public ArmTest, public ::testing::WithParamInterface<int> {
 protected:
  Eigen::Vector3d partInTool(const std::string& part) {
    const int body = mj_name2id(scene_.model.get(), mjOBJ_BODY, part.c_str());
    const int site = arm_->tcpSite();
    Eigen::Map<const Eigen::Vector3d> tcp(data_->site_xpos + 3 * site);
    Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rot(data_->site_xmat + 9 * site);
    return rot.transpose() * (Eigen::Vector3d(data_->xpos + 3 * body) - tcp);
  }
};

// Tests that each part kind is grasped by friction, stays within 1 cm of its grasp pose while carried
// 0.5 m (0.25 m along the table and back), and lies in the slot after release.
TEST_P(GraspTest, PickCarryPlace) {
  const std::string kind = partKinds()[static_cast<std::size_t>(GetParam())];
  const std::string part = "part_" + kind;
  PrimitiveRunner pick(*arm_, {job::PickPrimitive{.part = part}});
  auto [picked, t1] = run(pick);
  ASSERT_TRUE(picked.ok) << picked.reason;
  const Eigen::Vector3d grasp = partInTool(part);

  // carry it 0.5 m: 0.25 m along the table and back, watching the part in the tool frame
  const int tcp = arm_->tcpSite();
  const Eigen::Vector3d start(data_->site_xpos[3 * tcp], data_->site_xpos[3 * tcp + 1], data_->site_xpos[3 * tcp + 2]);
  double worst = 0, travelled = 0;
  Eigen::Vector3d last = start;
  const mjModel* m = scene_.model.get();
  // (towards the middle of the arm's reach)
  const double along = start.x() < -0.3 ? 0.25 : -0.25;
  for (const Eigen::Vector3d& to : {Eigen::Vector3d(start + Eigen::Vector3d(along, 0, 0)), start}) {
    PrimitiveRunner carry(*arm_, {job::MovePrimitive{.position = job::Vec3{to.x(), to.y(), to.z()}}});
    std::optional<PrimitiveOutcome> out;
    for (int n = 0; n < 20000 && !out; ++n) {
      out = carry.step(world(), data_->time, m->opt.timestep);
      mj_step(m, data_.get());
      worst = std::max(worst, (partInTool(part) - grasp).norm());
      const Eigen::Vector3d now(data_->site_xpos[3 * tcp], data_->site_xpos[3 * tcp + 1], data_->site_xpos[3 * tcp + 2]);
      travelled += (now - last).norm();
      last = now;
    }
    ASSERT_TRUE(out.has_value() && out->ok) << (out ? out->reason : "did not end");
  }
  EXPECT_GE(travelled, 0.5);
  EXPECT_LT(worst, 0.01) << kind;

  const std::string slot = "slot_" + std::to_string(GetParam() % 2 + 1);  // the slots on this arm's side
  PrimitiveRunner place(*arm_, {job::PlacePrimitive{.slot = slot, .height = partKind(kind).half_height - 0.006}});
  auto [placed, t2] = run(place);
  ASSERT_TRUE(placed.ok) << placed.reason;
  for (int n = 0; n < 250; ++n) mj_step(m, data_.get());  // let it settle
  const int body = mj_name2id(m, mjOBJ_BODY, part.c_str());
  const int site = mj_name2id(m, mjOBJ_SITE, slot.c_str());
  EXPECT_LT(std::hypot(data_->xpos[3 * body] - data_->site_xpos[3 * site],
                       data_->xpos[3 * body + 1] - data_->site_xpos[3 * site + 1]),
            0.02)
      << kind;
  EXPECT_NEAR(data_->xpos[3 * body + 2], data_->site_xpos[3 * site + 2] + partKind(kind).half_height, 0.01) << kind;
}

INSTANTIATE_TEST_SUITE_P(EachKind, GraspTest, ::testing::Range(0, 4));

// Tests that closing on nothing fails the grasp as a result value.
TEST_F(ArmTest, GraspOnNothingFails) {
  PrimitiveRunner runner(*arm_, {job::ReleasePrimitive{}, job::GraspPrimitive{.part = "part_cube"}});
  auto [outcome, t] = run(runner);
  EXPECT_FALSE(outcome.ok);
  EXPECT_THAT(outcome.reason, ::testing::HasSubstr("closed on nothing"));
}

}  // namespace
}  // namespace workcell::sim

namespace workcell::sim {
namespace {

// Tests that a part taken out of the closed gripper while carried fails the task as "lost".
TEST_F(ArmTest, PartLostWhileCarryingFails) {
  PrimitiveRunner runner(*arm_, {job::PickPrimitive{.part = "part_cube"}, job::MovePrimitive{.position = job::Vec3{-0.1, 0.0, 1.0}}});
  const mjModel* m = scene_.model.get();
  const int body = mj_name2id(m, mjOBJ_BODY, "part_cube");
  const int qadr = m->jnt_qposadr[m->body_jntadr[body]];
  std::optional<PrimitiveOutcome> out;
  double held_since = -1;
  bool pulled = false;
  for (int n = 0; n < 20000 && !out; ++n) {
    out = runner.step(world(), data_->time, m->opt.timestep);
    // once the cube is up in the air, take it out of the fingers, as a bad slip would
    if (held_since < 0 && data_->xpos[3 * body + 2] > 0.82) held_since = data_->time;
    if (held_since > 0 && data_->time > held_since + 0.1 && !pulled) {
      data_->qpos[qadr] += 0.06;
      pulled = true;
    }
    mj_step(m, data_.get());
  }
  ASSERT_TRUE(out.has_value());
  EXPECT_FALSE(out->ok);
  EXPECT_THAT(out->reason, ::testing::HasSubstr("lost from the gripper"));
}

// Tests that press keeps the tool in place while pushing, then succeeds after its duration.
TEST_F(ArmTest, HoldAndPressLastTheirDuration) {
  PrimitiveRunner runner(*arm_, {job::HoldPrimitive{.duration = 0.5}, job::PressPrimitive{.force = 15, .duration = 0.5}});
  const auto estimate = runner.estimate(world(), arm_->jointPositions(data_.get()));
  ASSERT_TRUE(estimate.has_value());
  EXPECT_DOUBLE_EQ(*estimate, 1.0);
  auto [outcome, took] = run(runner);
  ASSERT_TRUE(outcome.ok) << outcome.reason;
  EXPECT_NEAR(took, 1.0, 0.01);
}

}  // namespace
}  // namespace workcell::sim

namespace workcell::sim {
namespace {

// Tests that the joint-space planner finds a way round the fixtures where the direct joint path goes into
// one: among clear configurations drawn by a fixed generator, the first pair whose straight path collides
// gets a path whose every leg is clear, ending where asked, and the same path when asked again.
TEST_F(ArmTest, PlannerFindsAWayRoundWhereTheDirectPathCollides) {
  std::mt19937 rng(7);
  const Eigen::VectorXd lo = arm_->lowerLimits(), hi = arm_->upperLimits();
  auto draw = [&] {
    Eigen::VectorXd q(arm_->dofs());
    for (int k = 0; k < arm_->dofs(); ++k) q[k] = std::uniform_real_distribution<double>(lo[k], hi[k])(rng);
    return q;
  };
  const Eigen::VectorXd q0 = arm_->jointPositions(data_.get());
  ASSERT_FALSE(arm_->collisionAt(scratch_.get(), q0));
  Eigen::VectorXd q1;
  for (int tries = 0; tries < 2000; ++tries) {
    const Eigen::VectorXd q = draw();
    if (arm_->collisionAt(scratch_.get(), q)) continue;
    if (arm_->pathCollision(scratch_.get(), arm_->planJointMove(q0, q))) {
      q1 = q;
      break;
    }
  }
  ASSERT_EQ(q1.size(), arm_->dofs()) << "no blocked pair found";
  const robot::JointPlan plan = robot::planCollisionFree(*arm_, scratch_.get(), q0, q1);
  ASSERT_TRUE(plan.ok()) << plan.reason;
  ASSERT_GE(plan.waypoints.size(), 3u);  // a way round, not the straight path
  EXPECT_TRUE(plan.waypoints.front().isApprox(q0));
  EXPECT_TRUE(plan.waypoints.back().isApprox(q1));
  for (std::size_t k = 1; k < plan.waypoints.size(); ++k) {
    const auto hit = arm_->pathCollision(scratch_.get(), arm_->planJointMove(plan.waypoints[k - 1], plan.waypoints[k]));
    EXPECT_FALSE(hit) << "leg " << k << ": " << *hit;
  }
  const robot::JointPlan again = robot::planCollisionFree(*arm_, scratch_.get(), q0, q1);
  ASSERT_EQ(again.waypoints.size(), plan.waypoints.size());
  for (std::size_t k = 0; k < plan.waypoints.size(); ++k) EXPECT_EQ(again.waypoints[k], plan.waypoints[k]);
}

// Tests that a goal inside a fixture is refused at once with the pair named.
TEST_F(ArmTest, PlannerNamesACollidingGoal) {
  robot::Pose into;
  into.position = {-0.45, 0.1, 0.70};  // below the table top
  into.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
  const robot::IkResult ik = arm_->inverseKinematics(scratch_.get(), into, arm_->jointPositions(data_.get()), true);
  ASSERT_TRUE(ik.ok) << ik.reason;
  const robot::JointPlan plan = robot::planCollisionFree(*arm_, scratch_.get(), arm_->jointPositions(data_.get()), ik.q);
  EXPECT_THAT(plan.reason, ::testing::HasSubstr("the goal collides ("));
  EXPECT_THAT(plan.reason, ::testing::HasSubstr("table_top"));
}

}  // namespace
}  // namespace workcell::sim
