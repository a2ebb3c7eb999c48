// The reach envelope (targets refused before solving) and the IK cache (solves answered from memory).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <optional>
#include <random>

#include "../support/mujoco_test.hpp"
#include "arm_models.hpp"
#include "workcell/robot/arm.hpp"
#include "workcell/sim/primitives.hpp"

namespace workcell::sim {
namespace {

using namespace test_arms;
using ::testing::HasSubstr;

// a 5-joint arm: base yaw, shoulder and elbow pitch, forearm roll, wrist pitch
std::vector<ChainJoint> fiveJoints() {
  return {{"0 0 1", "turret", 0.12},
          {"0 1 0", "boom", 0.35},
          {"0 1 0", "stick", 0.3},
          {"0 0 1", "roll", 0.06},
          {"0 1 0", "wrist", 0.06}};
}

// a chain whose tool point sits off the last joint's axis, so that the wrist anchor is off the tool axis
std::string offsetToolUrdf(const std::vector<ChainJoint>& joints) {
  std::string urdf = chainUrdf(joints, true);
  const std::string tcp = "<origin xyz=\"0 0 0.10\"/></joint>";
  urdf.replace(urdf.find(tcp), tcp.size(), "<origin xyz=\"0.05 0.02 0.10\"/></joint>");
  return urdf;
}

// every kind of chain the envelope handles: 4 to 7 joints, tools on and off the last axis
std::vector<std::pair<std::string, ArmModel>> allArms() {
  std::vector<std::pair<std::string, ArmModel>> out;
  out.emplace_back("shipped 6-joint", shippedArm());
  out.emplace_back("7-joint", arm7());
  out.emplace_back("4-joint", compileChain(chainUrdf(fourJoints(), true)));
  out.emplace_back("5-joint, offset tool", compileChain(offsetToolUrdf(fiveJoints())));
  out.emplace_back("4-joint, offset tool", compileChain(offsetToolUrdf(fourJoints())));
  out.emplace_back("7-joint, offset tool", compileChain(offsetToolUrdf(sevenJoints())));
  return out;
}

Eigen::Vector3d randomUnit(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  return Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
}

// the anchor of an arm's joint in the data's current kinematics
Eigen::Vector3d anchorOf(const mjModel* m, const mjData* d, const std::string& joint) {
  const int j = mj_name2id(m, mjOBJ_JOINT, joint.c_str());
  return {d->xanchor[3 * j], d->xanchor[3 * j + 1], d->xanchor[3 * j + 2]};
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// the whole result, bit for bit
void expectSameResult(const robot::IkResult& a, const robot::IkResult& b) {
  EXPECT_EQ(a.ok, b.ok);
  EXPECT_EQ(a.reason, b.reason);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_TRUE(sameBits(a.position_error, b.position_error));
  EXPECT_TRUE(sameBits(a.orientation_error, b.orientation_error));
  ASSERT_EQ(a.q.size(), b.q.size());
  for (Eigen::Index k = 0; k < a.q.size(); ++k) EXPECT_TRUE(sameBits(a.q[k], b.q[k])) << "joint " << k;
}

class ArmReachTest : public workcell::testing::MujocoTest {};

// Tests that the envelope accepts the tool pose of every sampled joint configuration of every kind of arm,
// and every target the solver would count as reached from it (within 0.2 mm and 1 mrad; about the tool
// axis anyhow for arms of fewer than 6 joints), with and without the orientation.
TEST_F(ArmReachTest, EnvelopeAcceptsEveryReachablePose) {
  for (const auto& [what, a] : allArms()) {
    const robot::Arm arm(a.model.get(), a.meta);
    DataPtr scratch(mj_makeData(a.model.get()));
    std::mt19937 rng(17);
    for (int n = 0; n < 400; ++n) {
      const robot::Pose reached = arm.forwardKinematics(scratch.get(), randomJoints(arm, rng));
      EXPECT_EQ(arm.outOfReach(reached), std::nullopt) << what << ", sample " << n;
      EXPECT_EQ(arm.outOfReach(reached, true), std::nullopt) << what << ", sample " << n;
      // a target just within the solver's tolerances of that pose
      robot::Pose near = reached;
      near.position += 1.9e-4 * randomUnit(rng);
      near.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.95e-3, randomUnit(rng))) * reached.orientation;
      if (arm.dofs() < 6) {
        // only the tool axis counts: any turn about it
        const double spin = std::uniform_real_distribution<double>(-M_PI, M_PI)(rng);
        near.orientation = near.orientation * Eigen::Quaterniond(Eigen::AngleAxisd(spin, Eigen::Vector3d::UnitZ()));
      }
      EXPECT_EQ(arm.outOfReach(near), std::nullopt) << what << ", sample " << n;
    }
    // at full stretch (every chain here is straight at zero) the pose is on the envelope's edge: pushed
    // outward by less than the solver's tolerance it is still accepted
    mj_kinematics(a.model.get(), scratch.get());
    const Eigen::Vector3d shoulder = anchorOf(a.model.get(), scratch.get(), a.meta.arm_joints[1]);
    const robot::Pose stretched = arm.forwardKinematics(scratch.get(), Eigen::VectorXd::Zero(arm.dofs()));
    robot::Pose pushed = stretched;
    pushed.position += 1.9e-4 * (stretched.position - shoulder).normalized();
    EXPECT_EQ(arm.outOfReach(pushed), std::nullopt) << what;
    // and it is no empty test: of targets drawn within the reach bound, the envelope refuses some
    mj_kinematics(a.model.get(), scratch.get());
    const Eigen::Vector3d first = anchorOf(a.model.get(), scratch.get(), a.meta.arm_joints[0]);
    int refused = 0;
    for (int n = 0; n < 200; ++n) {
      const robot::Pose target{first + std::uniform_real_distribution<double>(0, arm.reachBound())(rng) * randomUnit(rng),
                        Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, randomUnit(rng)))};
      refused += arm.outOfReach(target) ? 1 : 0;
    }
    EXPECT_GT(refused, 0) << what;
  }
}

// Tests that the envelope refuses, with the distances, a target beyond the tool's reach from the shoulder
// (inside the reach bound from the first joint) and a tool-down target whose wrist would be out of reach,
// which the solver cannot reach either, while the same point with the tool pointing away is solved.
TEST_F(ArmReachTest, EnvelopeRefusesTargetsTheWristCannotReach) {
  const ArmModel a = shippedArm();
  robot::Arm arm(a.model.get(), a.meta);
  DataPtr scratch(mj_makeData(a.model.get()));
  mj_kinematics(a.model.get(), scratch.get());
  const Eigen::Vector3d first = anchorOf(a.model.get(), scratch.get(), a.meta.arm_joints[0]);
  const Eigen::Vector3d shoulder = anchorOf(a.model.get(), scratch.get(), a.meta.arm_joints[1]);
  const Eigen::VectorXd seed = Eigen::VectorXd::Zero(arm.dofs());
  const Eigen::Quaterniond down(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));

  // straight down through the table: within the reach bound of the first joint, not of the shoulder above it
  robot::Pose below{first - Eigen::Vector3d(0, 0, arm.reachBound() - 0.03), down};
  auto why = arm.outOfReach(below);
  ASSERT_TRUE(why.has_value());
  EXPECT_THAT(*why, HasSubstr("beyond the arm's reach"));
  EXPECT_THAT(*why, HasSubstr("from joint '" + a.meta.arm_joints[1] + "'"));

  // 0.8 m out at shoulder height, the tool pointing down: the wrist would be 0.21 m above it
  const Eigen::Vector3d out = shoulder + Eigen::Vector3d(0.8, 0, 0);
  robot::Pose tool_down{out, down};
  why = arm.outOfReach(tool_down);
  ASSERT_TRUE(why.has_value());
  EXPECT_THAT(*why,
              HasSubstr("no IK solution: with the tool so oriented, joint '" + a.meta.arm_joints[4] + "' would be"));
  const robot::IkResult refused = arm.inverseKinematics(scratch.get(), tool_down, seed);
  EXPECT_FALSE(refused.ok);
  EXPECT_EQ(refused.iterations, 0);
  EXPECT_EQ(refused.reason, *why);
  arm.setReachEnvelope(false);
  const robot::IkResult solved = arm.inverseKinematics(scratch.get(), tool_down, seed);
  EXPECT_FALSE(solved.ok);
  EXPECT_GT(solved.iterations, 0);
  EXPECT_THAT(solved.reason, HasSubstr("no IK solution within joint limits"));
  arm.setReachEnvelope(true);

  // the tool pointing straight out instead: the wrist is nearer the shoulder, and the pose is solved
  robot::Pose tool_out{out, Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX())};
  EXPECT_EQ(arm.outOfReach(tool_out), std::nullopt);
  EXPECT_TRUE(arm.inverseKinematics(scratch.get(), tool_out, seed).ok);
}

// Tests that targets the envelope refuses, drawn anywhere within the reach bound, are ones the solver
// cannot reach either (the first few of each arm; a failed solve is slow).
TEST_F(ArmReachTest, RefusedTargetsAreUnreachableForTheSolver) {
  for (const auto& [what, a] : allArms()) {
    if (what.find("offset") == std::string::npos && what != "shipped 6-joint") continue;
    robot::Arm arm(a.model.get(), a.meta);
    arm.setReachEnvelope(false);
    DataPtr scratch(mj_makeData(a.model.get()));
    mj_kinematics(a.model.get(), scratch.get());
    const Eigen::Vector3d first = anchorOf(a.model.get(), scratch.get(), a.meta.arm_joints[0]);
    std::mt19937 rng(5);
    int refused = 0;
    for (int n = 0; n < 2000 && refused < 3; ++n) {
      robot::Pose target;
      target.position = first + std::uniform_real_distribution<double>(0, arm.reachBound())(rng) * randomUnit(rng);
      target.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, randomUnit(rng)));
      arm.setReachEnvelope(true);
      const auto why = arm.outOfReach(target);
      arm.setReachEnvelope(false);
      if (!why || arm.outOfReach(target)) continue;  // accepted, or refused by the reach bound alone
      ++refused;
      const robot::IkResult ik = arm.inverseKinematics(scratch.get(), target, Eigen::VectorXd::Zero(arm.dofs()));
      EXPECT_FALSE(ik.ok) << what << ": " << *why;
    }
    EXPECT_EQ(refused, 3) << what;
  }
}

// Tests that a plan through a pose out of reach fails before any solve, with the step and the reason, and
// that the estimate of a reachable task is the same with the envelope on and off.
TEST_F(ArmReachTest, PlanOutOfReachFailsBeforeSolving) {
  SceneSpec spec;
  spec.arms.push_back({"left", {-0.45, -0.3, 0.75}, M_PI / 2});
  spec.parts.push_back({"cube", "near", {-0.45, 0.1, 0.75 + partKind("cube").half_height}});
  spec.parts.push_back({"cube", "far", {0.45, 0.4, 0.75 + partKind("cube").half_height}});
  Scene scene = buildScene(spec);
  DataPtr data(mj_makeData(scene.model.get())), scratch(mj_makeData(scene.model.get()));
  mj_forward(scene.model.get(), data.get());
  robot::Arm arm(scene.model.get(), scene.arms[0]);
  robot::IkCache cache;
  arm.setIkCache(&cache);
  const PrimitiveWorld world{scene.model.get(), data.get(), scratch.get(), {}};
  const Eigen::VectorXd q0 = arm.jointPositions(data.get());

  // the far part: 1.1 m from the base, tool down
  PrimitiveRunner far(arm, {job::PickPrimitive{.part = "far"}});
  std::string why;
  EXPECT_FALSE(far.estimate(world, q0, &why).has_value());
  EXPECT_THAT(why, HasSubstr("pick: approach far: no IK solution"));
  EXPECT_EQ(cache.counts().requests, 0);

  // a task that can be done plans the same with the envelope off
  PrimitiveRunner near(arm, {job::PickPrimitive{.part = "near"},
                             job::PlacePrimitive{.position = job::Vec3{-0.3, 0.1, 0.75}, .height = 0.025}});
  const auto with = near.estimate(world, q0, &why);
  ASSERT_TRUE(with.has_value()) << why;
  arm.setReachEnvelope(false);
  const auto without = near.estimate(world, q0);
  ASSERT_TRUE(without.has_value());
  EXPECT_TRUE(sameBits(*with, *without));
}

// Tests that solves through the cache, the first and the repeated, give exactly what solving without it
// gives, for reached, unreached and refused targets, and that a repeat is a hit.
TEST_F(ArmReachTest, CacheAnswersAsSolvingDoes) {
  for (const auto& [what, a] : allArms()) {
    if (what != "shipped 6-joint" && what != "7-joint" && what != "4-joint") continue;
    robot::Arm arm(a.model.get(), a.meta);
    DataPtr scratch(mj_makeData(a.model.get()));
    std::mt19937 rng(23);
    std::vector<std::pair<robot::Pose, Eigen::VectorXd>> problems;
    for (int n = 0; n < 12; ++n)
      problems.emplace_back(arm.forwardKinematics(scratch.get(), randomJoints(arm, rng)), randomJoints(arm, rng));
    // beyond the reach bound, and (with the posture flipped) one the solver works on and may miss
    problems.emplace_back(robot::Pose{Eigen::Vector3d(5, 0, 0), Eigen::Quaterniond::Identity()}, randomJoints(arm, rng));
    const robot::Pose reached = arm.forwardKinematics(scratch.get(), randomJoints(arm, rng));
    problems.emplace_back(robot::Pose{reached.position, reached.orientation * Eigen::Quaterniond(Eigen::AngleAxisd(
                                                                           M_PI, Eigen::Vector3d::UnitX()))},
                          randomJoints(arm, rng));
    robot::IkCache cache;
    for (const auto& [target, seed] : problems) {
      arm.setIkCache(nullptr);
      const robot::IkResult direct = arm.inverseKinematics(scratch.get(), target, seed);
      arm.setIkCache(&cache);
      const robot::IkResult first = arm.inverseKinematics(scratch.get(), target, seed);
      const robot::IkResult again = arm.inverseKinematics(scratch.get(), target, seed);
      SCOPED_TRACE(what);
      expectSameResult(first, direct);
      expectSameResult(again, direct);
    }
    EXPECT_EQ(cache.counts().requests, 2 * static_cast<long>(problems.size())) << what;
    EXPECT_EQ(cache.counts().hits, static_cast<long>(problems.size())) << what;
    EXPECT_GE(cache.counts().refused, 1) << what;
  }
}

// Tests that the cache tells apart solves that differ only in the seed, the attempts, position_only or the
// fingers (which move the tree's centre of mass the Jacobian is taken about): each is solved afresh, and
// answers as solving does.
TEST_F(ArmReachTest, CacheKeysOnEverythingASolveReads) {
  const ArmModel a = shippedArm();
  robot::Arm arm(a.model.get(), a.meta);
  DataPtr scratch(mj_makeData(a.model.get()));
  std::mt19937 rng(31);
  const robot::Pose target = arm.forwardKinematics(scratch.get(), randomJoints(arm, rng, 0.5));
  const Eigen::VectorXd seed = randomJoints(arm, rng, 0.5);
  Eigen::VectorXd other_seed = seed;
  other_seed[0] = std::nextafter(seed[0], 10.0);
  robot::IkCache cache;
  arm.setIkCache(&cache);
  const int finger = a.model->jnt_qposadr[mj_name2id(a.model.get(), mjOBJ_JOINT, a.meta.finger_joints[0].c_str())];
  struct Variant {
    Eigen::VectorXd seed;
    bool position_only;
    int attempts;
    double finger;
  };
  const std::vector<Variant> variants{{seed, false, robot::Arm::kIkAttempts, 0.0},
                                      {other_seed, false, robot::Arm::kIkAttempts, 0.0},
                                      {seed, true, robot::Arm::kIkAttempts, 0.0},
                                      {seed, false, 8, 0.0},
                                      {seed, false, robot::Arm::kIkAttempts, 0.02}};
  long expected_requests = 0;
  for (const Variant& v : variants) {
    scratch->qpos[finger] = v.finger;
    const robot::IkResult cached = arm.inverseKinematics(scratch.get(), target, v.seed, v.position_only, v.attempts);
    ++expected_requests;
    EXPECT_EQ(cache.counts().hits, 0);
    arm.setIkCache(nullptr);
    expectSameResult(cached, arm.inverseKinematics(scratch.get(), target, v.seed, v.position_only, v.attempts));
    arm.setIkCache(&cache);
  }
  EXPECT_EQ(cache.counts().requests, expected_requests);
  // the last one again: a hit
  arm.inverseKinematics(scratch.get(), target, seed, false, robot::Arm::kIkAttempts);
  EXPECT_EQ(cache.counts().hits, 1);
}

// Tests that a cache that only counts never answers from memory, and that clear() forgets.
TEST_F(ArmReachTest, CountingCacheSolvesEveryTime) {
  const ArmModel a = shippedArm();
  robot::Arm arm(a.model.get(), a.meta);
  DataPtr scratch(mj_makeData(a.model.get()));
  std::mt19937 rng(37);
  const robot::Pose target = arm.forwardKinematics(scratch.get(), randomJoints(arm, rng, 0.5));
  const Eigen::VectorXd seed = randomJoints(arm, rng, 0.5);
  robot::IkCache counting(false);
  arm.setIkCache(&counting);
  arm.inverseKinematics(scratch.get(), target, seed);
  arm.inverseKinematics(scratch.get(), target, seed);
  EXPECT_EQ(counting.counts().requests, 2);
  EXPECT_EQ(counting.counts().hits, 0);
  EXPECT_GT(counting.counts().iterations, 0);
  robot::IkCache remembering;
  arm.setIkCache(&remembering);
  arm.inverseKinematics(scratch.get(), target, seed);
  EXPECT_EQ(remembering.size(), 1u);
  remembering.clear();
  arm.inverseKinematics(scratch.get(), target, seed);
  EXPECT_EQ(remembering.counts().hits, 0);
}

// Tests the restart budget: a target that no restart reached is solved from a new seed by that seed's own
// attempt alone (a few hundred iterations at most, not thousands), and still fails, as a full solve from
// that seed does; whether a solve succeeds never depends on the budget.
TEST_F(ArmReachTest, RestartsArePaidOncePerMissedTarget) {
  // a 4-joint arm points its tool only along the axes its structure allows: a reached position with a
  // random tool axis is inside the reach envelope, and most such targets no attempt reaches
  const ArmModel a = compileChain(chainUrdf(fourJoints(), true));
  robot::Arm arm(a.model.get(), a.meta);
  DataPtr scratch(mj_makeData(a.model.get()));
  std::mt19937 rng(41);
  std::optional<robot::Pose> missed;
  for (int n = 0; n < 40 && !missed; ++n) {
    const robot::Pose reached = arm.forwardKinematics(scratch.get(), randomJoints(arm, rng));
    const robot::Pose turned{reached.position, Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), randomUnit(rng))};
    const robot::IkResult direct = arm.inverseKinematics(scratch.get(), turned, randomJoints(arm, rng));
    if (!direct.ok && direct.iterations > 0) missed = turned;
  }
  ASSERT_TRUE(missed.has_value()) << "no target among 40 that the restarts miss";
  robot::IkCache cache;
  arm.setIkCache(&cache);
  const robot::IkResult first = arm.inverseKinematics(scratch.get(), *missed, randomJoints(arm, rng));
  EXPECT_FALSE(first.ok);
  EXPECT_GT(first.iterations, 300);  // the restarts ran
  EXPECT_EQ(cache.counts().restarts_skipped, 0);
  for (int n = 0; n < 5; ++n) {
    const Eigen::VectorXd seed = randomJoints(arm, rng);
    const robot::IkResult budgeted = arm.inverseKinematics(scratch.get(), *missed, seed);
    arm.setIkCache(nullptr);
    const robot::IkResult full = arm.inverseKinematics(scratch.get(), *missed, seed);
    const robot::IkResult own = arm.inverseKinematics(scratch.get(), *missed, seed, false, 1);  // the seed's attempt
    arm.setIkCache(&cache);
    EXPECT_EQ(budgeted.ok, full.ok);
    EXPECT_FALSE(budgeted.ok);
    EXPECT_GT(full.iterations, 300);
    EXPECT_EQ(budgeted.iterations, own.iterations);  // the seed's own attempt only
    EXPECT_THAT(budgeted.reason, HasSubstr("no IK solution within joint limits (closest: "));
    // the closer of that attempt and the restarts, by the solver's rule: that attempt's, or one it prefers
    const bool kept = budgeted.position_error == own.position_error && budgeted.orientation_error == own.orientation_error;
    const bool closer = budgeted.position_error < own.position_error ||
                        (budgeted.position_error < 1e-3 && budgeted.orientation_error < own.orientation_error);
    EXPECT_TRUE(kept || closer);
    EXPECT_EQ(budgeted.q.size(), arm.dofs());
  }
  EXPECT_EQ(cache.counts().restarts_skipped, 5);
}

// Tests that with the budget, targets that can be reached are reached from every seed, and those that
// cannot fail from every seed, exactly as full solves decide, over many targets and seeds on three
// arms (one redundant): it fails if restarts come to depend on the seed.
TEST_F(ArmReachTest, BudgetNeverChangesWhetherASolveSucceeds) {
  for (const auto& [what, a] : allArms()) {
    if (what != "shipped 6-joint" && what != "7-joint" && what != "4-joint") continue;
    robot::Arm arm(a.model.get(), a.meta);
    DataPtr scratch(mj_makeData(a.model.get()));
    std::mt19937 rng(43);
    robot::IkCache cache;
    for (int n = 0; n < 12; ++n) {
      const robot::Pose reached = arm.forwardKinematics(scratch.get(), randomJoints(arm, rng));
      const robot::Pose target{reached.position, n % 2 == 0 ? reached.orientation
                                                     : reached.orientation * Eigen::Quaterniond(Eigen::AngleAxisd(
                                                                                 M_PI, Eigen::Vector3d::UnitX()))};
      for (int s = 0; s < 3; ++s) {
        const Eigen::VectorXd seed = randomJoints(arm, rng);
        arm.setIkCache(&cache);
        const robot::IkResult budgeted = arm.inverseKinematics(scratch.get(), target, seed);
        arm.setIkCache(nullptr);
        const robot::IkResult full = arm.inverseKinematics(scratch.get(), target, seed);
        SCOPED_TRACE(what + " target " + std::to_string(n) + " seed " + std::to_string(s));
        ASSERT_EQ(budgeted.ok, full.ok);
        // a success is the full solve's, bit for bit
        if (full.ok) expectSameResult(budgeted, full);
      }
    }
  }
}

}  // namespace
}  // namespace workcell::sim
