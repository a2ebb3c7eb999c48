// Contacts and physics settings: the contact report's classes, a job's `physics:` settings, and the
// exported model.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "workcell/mujoco/compile.hpp"
#include "../support/parsed_events.hpp"
#include "workcell/sim/contact_monitor.hpp"
#include "workcell/sim/physics_executor.hpp"
#include "workcell/sim/primitives.hpp"
#include "workcell/sim/scene.hpp"

namespace workcell::sim {
namespace {

// the shipped kitting job without its physics settings
std::string kittingText() {
  std::ifstream in(WORKCELL_JOBS_DIR "/kitting/job.yaml");
  std::string text, line;
  while (std::getline(in, line)) {
    if (line.rfind("physics:", 0) != 0) text += line + "\n";
  }
  return text;
}

job::Job kittingWith(const std::string& extra) {
  return job::parseJob(kittingText() + extra, WORKCELL_JOBS_DIR "/kitting/job.yaml");
}

// A fixture box, a "robot" (a hinged body) whose link sinks 1 cm into it, a part 2 mm into the floor,
// and a mocap "person" 5 mm into the robot's link.
const char* kContactScene = R"(
<mujoco>
  <worldbody>
    <geom name="floor" type="plane" size="2 2 0.1"/>
    <body name="fixture" pos="0 0 0.1"><geom name="block" type="box" size="0.1 0.1 0.1"/></body>
    <body name="robot" pos="0 0 0.5">
      <joint name="hinge" type="hinge" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.1" diaginertia="0.01 0.01 0.01"/>
      <body name="link" pos="0 0 0">
        <joint name="slide" type="slide" axis="1 0 0"/>
        <geom name="link_geom" type="capsule" size="0.05 0.25" pos="0 0 -0.01"/>
      </body>
    </body>
    <body name="part" pos="1 0 0.048"><freejoint/><geom name="part_geom" type="box" size="0.05 0.05 0.05"/></body>
    <body name="person" mocap="true" pos="0.145 0 0.5"><geom name="person_geom" type="sphere" size="0.1"/></body>
  </worldbody>
</mujoco>)";

// Tests that each contact is counted in its class with its depth: the robot's link 1 cm into the
// fixture, the part 2 mm into the floor (a fixture), the person 5 mm into the link, and that
// robot-human steps while the robot moves are counted only when it does.
TEST(ContactMonitorTest, ClassifiesPairsAndKeepsTheDeepest) {
  const ModelPtr m = mujoco::compileModel(kContactScene, "contacts.xml");
  DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  const int robot = mj_name2id(m.get(), mjOBJ_BODY, "robot");
  const int person = mj_name2id(m.get(), mjOBJ_BODY, "person");
  const int part = mj_name2id(m.get(), mjOBJ_BODY, "part");
  ContactMonitor monitor(m.get(), {robot}, {person}, {part});
  EXPECT_EQ(monitor.role(mj_name2id(m.get(), mjOBJ_GEOM, "link_geom")), ContactMonitor::Role::kRobot);
  EXPECT_EQ(monitor.role(mj_name2id(m.get(), mjOBJ_GEOM, "block")), ContactMonitor::Role::kFixture);
  EXPECT_EQ(monitor.role(mj_name2id(m.get(), mjOBJ_GEOM, "person_geom")), ContactMonitor::Role::kHuman);
  EXPECT_EQ(monitor.role(mj_name2id(m.get(), mjOBJ_GEOM, "part_geom")), ContactMonitor::Role::kPart);
  EXPECT_EQ(monitor.armOf(mj_name2id(m.get(), mjOBJ_GEOM, "link_geom")), 0);
  monitor.observe(d.get(), {false});
  monitor.observe(d.get(), {true});
  EXPECT_NEAR(monitor.figure(ContactClass::kRobotFixture).max_penetration, 0.01, 1e-9);
  EXPECT_EQ(monitor.figure(ContactClass::kRobotFixture).steps, 2);
  EXPECT_NEAR(monitor.figure(ContactClass::kPartFixture).max_penetration, 0.002, 1e-9);
  EXPECT_NEAR(monitor.figure(ContactClass::kRobotHuman).max_penetration, 0.005, 1e-9);
  EXPECT_EQ(monitor.figure(ContactClass::kRobotHuman).steps, 2);
  EXPECT_EQ(monitor.figure(ContactClass::kRobotHuman).steps_while_moving, 1);
  EXPECT_EQ(monitor.figure(ContactClass::kRobotRobot).steps, 0);
  EXPECT_EQ(monitor.figure(ContactClass::kHumanHuman).steps, 0);
  monitor.addHumanHuman(0.03);
  monitor.observe(d.get(), {false});
  EXPECT_EQ(monitor.figure(ContactClass::kHumanHuman).steps, 1);
  EXPECT_DOUBLE_EQ(monitor.figure(ContactClass::kHumanHuman).max_penetration, 0.03);
  EXPECT_EQ(toString(ContactClass::kPartFixture), "part_fixture");
}

// Tests that two links of one arm touching are counted as robot_self, and two arms touching as
// robot_robot.
TEST(ContactMonitorTest, SelfContactsHaveTheirOwnClass) {
  const ModelPtr m = mujoco::compileModel(R"(
<mujoco>
  <worldbody>
    <body name="arm_a" pos="0 0 1">
      <geom name="a0" type="sphere" size="0.05"/>
      <body name="a1" pos="0 0 0.08"><joint type="hinge" axis="1 0 0"/><geom name="a1g" type="sphere" size="0.05"/></body>
    </body>
    <body name="arm_b" pos="1 0 1">
      <geom name="b0" type="sphere" size="0.05"/>
      <body name="b1" pos="-0.91 0 0"><joint type="hinge" axis="1 0 0"/><geom name="b1g" type="sphere" size="0.05"/></body>
    </body>
  </worldbody>
</mujoco>)", "self.xml");
  DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  ContactMonitor monitor(m.get(), {mj_name2id(m.get(), mjOBJ_BODY, "arm_a"), mj_name2id(m.get(), mjOBJ_BODY, "arm_b")},
                         {}, {});
  monitor.observe(d.get(), {false, false});
  // a0 and a1g overlap by 2 cm (their parent-child pair is not filtered: arm_a is fixed to the world);
  // and arm b's b1g reaches 1 cm into a0
  EXPECT_EQ(monitor.figure(ContactClass::kRobotSelf).steps, 1);
  EXPECT_NEAR(monitor.figure(ContactClass::kRobotSelf).max_penetration, 0.02, 1e-9);
  EXPECT_EQ(monitor.figure(ContactClass::kRobotRobot).steps, 1);
  EXPECT_EQ(toString(ContactClass::kRobotSelf), "robot_self");
}

// Tests that a job's physics settings reach the model an episode simulates, and that a job without
// them keeps the scene's own (implicit, 2 ms in the shipped workcell).
TEST(PhysicsSettingsTest, TheJobsIntegratorAndTimestepAreSimulated) {
  const job::Job euler = kittingWith("physics: {integrator: euler, timestep: 0.001}\n");
  EXPECT_EQ(euler.physics.integrator, job::Integrator::kEuler);
  const PhysicsExecutor a(euler);
  EXPECT_EQ(a.model()->opt.integrator, mjINT_EULER);
  EXPECT_DOUBLE_EQ(a.model()->opt.timestep, 0.001);
  const PhysicsExecutor b(kittingWith("physics: {integrator: rk4}\n"));
  EXPECT_EQ(b.model()->opt.integrator, mjINT_RK4);
  EXPECT_DOUBLE_EQ(b.model()->opt.timestep, 0.002);
  const job::Job none = job::parseJob(kittingText(), WORKCELL_JOBS_DIR "/kitting/job.yaml");
  EXPECT_FALSE(none.physics.integrator.has_value());
  EXPECT_FALSE(none.physics.timestep);
  const PhysicsExecutor c(none);
  EXPECT_EQ(c.model()->opt.integrator, mjINT_IMPLICIT);
  EXPECT_DOUBLE_EQ(c.model()->opt.timestep, 0.002);
}

// Tests that the exported model is what an episode simulates: MuJoCo compiles it back to the same
// bodies, geoms, joints and contact bits, with the job's physics settings.
TEST(SceneExportTest, TheExportedModelCompilesToTheEpisodesModel) {
  const job::Job job = kittingWith("physics: {integrator: euler, timestep: 0.0015}\n");
  const ExportedScene exported = exportScene(job);
  EXPECT_TRUE(exported.files.empty());  // the shipped arms are primitives only
  const ModelPtr back = mujoco::compileModel(exported.xml, "exported.xml");
  const PhysicsExecutor episode(job);
  const mjModel* m = episode.model();
  EXPECT_EQ(back->nbody, m->nbody);
  EXPECT_EQ(back->ngeom, m->ngeom);
  EXPECT_EQ(back->njnt, m->njnt);
  EXPECT_EQ(back->nu, m->nu);
  EXPECT_EQ(back->opt.integrator, mjINT_EULER);
  EXPECT_DOUBLE_EQ(back->opt.timestep, 0.0015);
  EXPECT_EQ(back->nconmax, m->nconmax);
  EXPECT_EQ(back->njmax, m->njmax);
  for (int g = 0; g < m->ngeom; ++g) {
    EXPECT_EQ(back->geom_contype[g], m->geom_contype[g]) << mj_id2name(m, mjOBJ_GEOM, g);
    EXPECT_EQ(back->geom_conaffinity[g], m->geom_conaffinity[g]) << mj_id2name(m, mjOBJ_GEOM, g);
  }
}

// Two shipped arms on the -y edge of the table, each in its ready pose, for planning tests.
class TwoArmsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    SceneSpec spec;
    spec.arms.push_back({"left", {-0.45, -0.3, 0.75}, M_PI / 2});
    spec.arms.push_back({"right", {0.45, -0.3, 0.75}, M_PI / 2});
    scene_ = buildScene(spec);
    data_.reset(mj_makeData(scene_.model.get()));
    scratch_.reset(mj_makeData(scene_.model.get()));
    mj_forward(scene_.model.get(), data_.get());
    left_ = std::make_unique<robot::Arm>(scene_.model.get(), scene_.arms[0]);
    right_ = std::make_unique<robot::Arm>(scene_.model.get(), scene_.arms[1]);
    pose(*left_, 0, {-0.45, 0.1, 1.1});
    pose(*right_, 1, {0.45, 0.1, 1.1});
  }

  // puts an arm's tool at `at`, pointing down
  void pose(const robot::Arm& arm, std::size_t index, const Eigen::Vector3d& at) {
    robot::Pose p;
    p.position = at;
    p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
    mj_copyData(scratch_.get(), scene_.model.get(), data_.get());
    const robot::IkResult ik = arm.inverseKinematics(scratch_.get(), p, arm.jointPositions(data_.get()));
    ASSERT_TRUE(ik.ok) << ik.reason;
    for (int k = 0; k < arm.dofs(); ++k) {
      const std::string& joint = scene_.arms[index].arm_joints[static_cast<std::size_t>(k)];
      data_->qpos[scene_.model->jnt_qposadr[mj_name2id(scene_.model.get(), mjOBJ_JOINT, joint.c_str())]] = ik.q[k];
    }
    mj_forward(scene_.model.get(), data_.get());
  }

  // plans a move of the left tool to `to`: its motions, or the reason it cannot be planned
  std::optional<std::vector<PlannedStep>> planMove(const Eigen::Vector3d& to, std::string& reason) {
    PrimitiveRunner runner(*left_, {job::MovePrimitive{.position = job::Vec3{to.x(), to.y(), to.z()}}});
    std::vector<PlannedStep> schedule;
    const PrimitiveWorld world{scene_.model.get(), data_.get(), scratch_.get(), {}};
    if (!runner.estimate(world, left_->jointPositions(data_.get()), &reason, &schedule)) return std::nullopt;
    return schedule;
  }

  Scene scene_;
  DataPtr data_, scratch_;
  std::unique_ptr<robot::Arm> left_, right_;
};

// Tests that a move that would take the tool into the table fails before it runs, with a reason that
// names the table, and that a move above it is one straight motion.
TEST_F(TwoArmsTest, AMoveThroughTheTableFailsWithAReason) {
  std::string reason;
  EXPECT_FALSE(planMove({-0.3, 0.1, 0.7}, reason).has_value());
  EXPECT_THAT(reason, ::testing::HasSubstr("the path collides"));
  EXPECT_THAT(reason, ::testing::HasSubstr("into table_top"));
  const auto clear = planMove({-0.3, 0.1, 0.9}, reason);
  ASSERT_TRUE(clear.has_value()) << reason;
  EXPECT_EQ(clear->size(), 1u);
}

// Tests that a move whose direct path goes through the other arm goes round above it: over to above
// the target, then down, while the direct path does collide with the other arm.
TEST_F(TwoArmsTest, AMoveThroughTheOtherArmGoesRoundIt) {
  // the right arm reaches across, its gripper low over the middle of the table
  pose(*right_, 1, {-0.1, 0.0, 0.86});
  std::string reason;
  // the left tool from its ready pose to just past the right gripper, nearer the arms' edge
  const auto plan = planMove({-0.1, -0.15, 0.9}, reason);
  ASSERT_TRUE(plan.has_value()) << reason;
  ASSERT_EQ(plan->size(), 2u) << "expected the move to be re-planned through a waypoint above";
  EXPECT_GT((*plan)[0].target.z(), 1.1 + 0.1);  // above the higher end (the ready pose, 1.1 m)
  // the direct joint path does collide with the right arm
  robot::Pose target;
  target.position = {-0.1, -0.15, 0.9};
  target.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
  mj_copyData(scratch_.get(), scene_.model.get(), data_.get());
  const Eigen::VectorXd q0 = left_->jointPositions(data_.get());
  const robot::IkResult ik = left_->inverseKinematics(scratch_.get(), target, q0);
  ASSERT_TRUE(ik.ok);
  const auto hit = left_->pathCollision(scratch_.get(), left_->planJointMove(q0, ik.q));
  ASSERT_TRUE(hit.has_value());
  EXPECT_THAT(*hit, ::testing::HasSubstr("into right_"));
}

// Tests that the exported model shows the arms colliding with the table: a link geom's contact bits
// meet the table top's.
TEST(SceneExportTest, TheExportedArmsCollideWithTheTable) {
  const ModelPtr m = mujoco::compileModel(exportScene(job::loadJob(WORKCELL_JOBS_DIR "/kitting")).xml, "exported.xml");
  const int table = mj_name2id(m.get(), mjOBJ_GEOM, "table_top");
  ASSERT_GE(table, 0);
  int colliding = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    const char* name = mj_id2name(m.get(), mjOBJ_GEOM, g);
    if (name == nullptr || std::string_view(name).rfind("left_", 0) != 0) continue;
    const bool meets = (m->geom_contype[g] & m->geom_conaffinity[table]) != 0 ||
                       (m->geom_contype[table] & m->geom_conaffinity[g]) != 0;
    colliding += meets ? 1 : 0;
  }
  EXPECT_GE(colliding, 9);  // every link, the gripper body and both pads of the left arm
}

// Tests that two arms sent into one shared zone at once take turns: one waits (wait_zone, naming the
// holder), enters only after the other has left, and the arms never touch.
TEST(ZonesTest, TwoArmsReachingIntoOneZoneTakeTurns) {
  const std::string yaml = R"(job: turns
costs: estimate
workers:
  - {name: left, kind: robot, mount: [-0.45, -0.3, 0.75, 90]}
  - {name: right, kind: robot, mount: [0.45, -0.3, 0.75, 90]}
parts:
  - {name: cube, kind: cube, at: [0.6, 0.2, 0.785]}
tasks:
  - name: reach_left
    duration: {left: 5}
    primitives:
      - {type: move, position: "-0.03 0.0 0.86"}
  - name: reach_right
    duration: {right: 5}
    primitives:
      - {type: move, position: "0.03 0.0 0.86"}
groups:
  - [reach_left, reach_right]
)";
  const job::Job job = job::parseJob(yaml, WORKCELL_JOBS_DIR "/kitting/turns.yaml");
  PhysicsExecutor ex(job);
  ASSERT_FALSE(ex.start("reach_left", "left").has_value());
  ASSERT_FALSE(ex.start("reach_right", "right").has_value());
  for (int k = 0; k < 2000 && (ex.progress("reach_left").state == exec::TaskState::kRunning ||
                               ex.progress("reach_right").state == exec::TaskState::kRunning);
       ++k) {
    ex.advanceTo(ex.nextEventTime());
  }
  EXPECT_EQ(ex.progress("reach_left").state, exec::TaskState::kSucceeded) << ex.progress("reach_left").reason;
  EXPECT_EQ(ex.progress("reach_right").state, exec::TaskState::kSucceeded) << ex.progress("reach_right").reason;
  ex.advanceTo(ex.clock().now() + 3);  // both back home, out of the zone
  exec::EventLog log;
  ex.takeEvents(log);
  std::vector<std::string> zone_events;
  for (const auto& e : test::parsedEvents(log)) {
    if (!e.contains("zone")) continue;
    EXPECT_EQ(e["zone"], "tray");
    zone_events.push_back(e["type"].get<std::string>() + " " + e["worker"].get<std::string>());
  }
  // who came first may differ; the order of what follows may not
  ASSERT_EQ(zone_events.size(), 5u) << ::testing::PrintToString(zone_events);
  const std::string first = zone_events[0].substr(zone_events[0].find(' ') + 1);
  const std::string second = first == "left" ? "right" : "left";
  EXPECT_EQ(zone_events, (std::vector<std::string>{"enter_zone " + first, "wait_zone " + second, "leave_zone " + first,
                                                   "enter_zone " + second, "leave_zone " + second}));
  const exec::ExecutorFigures f = ex.figures();
  for (const auto& c : physicsFigures(f).contacts) {
    if (c.pair_class == "robot_robot") {
      EXPECT_EQ(c.steps, 0);
    }
  }
}

}  // namespace
}  // namespace workcell::sim

namespace workcell::sim {
namespace {

// Tests the distances separation monitoring uses against hand-computed cases: segments crossing,
// parallel, skew and end to end; a capsule, sphere and box geom as MuJoCo poses them; the closest
// pair's gap between surfaces.
TEST(SeparationGeometryTest, DistancesMatchHandComputedCases) {
  using V = Eigen::Vector3d;
  // crossing at right angles, 0.3 apart in z
  EXPECT_NEAR(segmentDistance(V(-1, 0, 0), V(1, 0, 0), V(0, -1, 0.3), V(0, 1, 0.3)), 0.3, 1e-12);
  // parallel, offset 0.5 in y and overlapping in x
  EXPECT_NEAR(segmentDistance(V(0, 0, 0), V(2, 0, 0), V(1, 0.5, 0), V(3, 0.5, 0)), 0.5, 1e-12);
  // end to end along x, a gap of 1
  EXPECT_NEAR(segmentDistance(V(0, 0, 0), V(1, 0, 0), V(2, 0, 0), V(3, 0, 0)), 1.0, 1e-12);
  // skew: the closest points are an end of one and the inside of the other: (1,0,0) to (1,1,1)-(1,1,-1)
  EXPECT_NEAR(segmentDistance(V(0, 0, 0), V(1, 0, 0), V(1, 1, 1), V(1, 1, -1)), 1.0, 1e-12);
  // a point and a segment
  EXPECT_NEAR(segmentDistance(V(0.5, 2, 0), V(0.5, 2, 0), V(0, 0, 0), V(1, 0, 0)), 2.0, 1e-12);

  const ModelPtr m = mujoco::compileModel(R"(
<mujoco>
  <worldbody>
    <geom name="arm" type="capsule" fromto="0 0 1 0 0 1.4" size="0.05"/>
    <geom name="hand" type="sphere" pos="0.3 0 1.2" size="0.04"/>
    <geom name="gripper" type="box" pos="0 0.5 1" size="0.06 0.02 0.03"/>
  </worldbody>
</mujoco>)", "geoms.xml");
  DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  const Capsule arm = boundingCapsule(m.get(), d.get(), 0);
  // its axis, either way round
  EXPECT_NEAR(std::min((arm.a - V(0, 0, 1)).norm() + (arm.b - V(0, 0, 1.4)).norm(),
                       (arm.b - V(0, 0, 1)).norm() + (arm.a - V(0, 0, 1.4)).norm()),
              0.0, 1e-9)
      << arm.a.transpose() << " " << arm.b.transpose();
  EXPECT_DOUBLE_EQ(arm.radius, 0.05);
  const Capsule hand = boundingCapsule(m.get(), d.get(), 1);
  EXPECT_NEAR((hand.a - V(0.3, 0, 1.2)).norm(), 0.0, 1e-12);
  const Capsule gripper = boundingCapsule(m.get(), d.get(), 2);
  // the box's longest axis is x (0.06): the radius is its y-z corner, sqrt(0.02^2 + 0.03^2)
  EXPECT_NEAR((gripper.b - gripper.a).norm(), 0.12, 1e-9);
  EXPECT_NEAR(gripper.radius, std::hypot(0.02, 0.03), 1e-12);
  // hand to arm: 0.3 between axis and centre, less both radii
  const ClosestPair near = closestPair({hand}, {arm, gripper});
  EXPECT_NEAR(near.distance, 0.3 - 0.04 - 0.05, 1e-12);
  EXPECT_EQ(near.first, 0);
  EXPECT_EQ(near.second, 0);
  // overlapping surfaces are a gap of 0, not negative
  EXPECT_DOUBLE_EQ(closestPair({Capsule{V(0, 0, 1.2), V(0, 0, 1.2), 0.1, -1}}, {arm}).distance, 0.0);
  EXPECT_EQ(closestPair({}, {arm}).first, -1);
}

// Tests that a person who has finished a task walks back to their station (step_back) and that an
// arm working near where they stood then runs at full speed again.
TEST(SeparationGeometryTest, APersonWhoFinishedStepsBackAndTheArmResumes) {
  const std::string yaml = R"(job: step-back
costs: estimate
workers:
  - {name: left, kind: robot, mount: [-0.45, -0.3, 0.75, 90]}
  - {name: ana, kind: human, mount: [0.0, 1.4, 0.0, -90]}
parts:
  - {name: cube, kind: cube, at: [0.6, 0.2, 0.785]}
tasks:
  - name: lean_in
    duration: {ana: 3}
    skills:
      - {type: goto, position: "-0.3 0.6"}
      - {type: work, duration: 1}
  - name: reach
    duration: {left: 8}
    primitives:
      - {type: move, position: "-0.3 0.15 0.95"}
      - {type: hold, duration: 6}
      - {type: move, position: "-0.35 0.1 1.0"}
groups:
  - [lean_in, reach]
)";
  const job::Job job = job::parseJob(yaml, WORKCELL_JOBS_DIR "/kitting/step-back.yaml");
  PhysicsExecutor ex(job);
  ASSERT_FALSE(ex.start("lean_in", "ana").has_value());
  ASSERT_FALSE(ex.start("reach", "left").has_value());
  for (int k = 0; k < 5000 && ex.progress("reach").state == exec::TaskState::kRunning; ++k) ex.advanceTo(ex.nextEventTime());
  ASSERT_EQ(ex.progress("lean_in").state, exec::TaskState::kSucceeded) << ex.progress("lean_in").reason;
  ASSERT_EQ(ex.progress("reach").state, exec::TaskState::kSucceeded) << ex.progress("reach").reason;
  exec::EventLog log;
  ex.takeEvents(log);
  double stepped_back = -1, stopped = -1, resumed = -1;
  for (const auto& e : test::parsedEvents(log)) {
    const std::string type = e["type"];
    if (type == "step_back" && e["worker"] == "ana") stepped_back = e["t"];
    if (type == "stop" && stopped < 0) stopped = e["t"];
    if (type == "resume" && stepped_back >= 0 && resumed < 0) resumed = e["t"];
    if (type == "stop" || type == "slowdown") {
      EXPECT_EQ(e["human_geom"].get<std::string>().rfind("ana_", 0), 0u);
    }
  }
  // the person came within the minimum distance (the arm stopped), left when done, and it resumed
  EXPECT_GE(stopped, 0.0);
  EXPECT_GT(stepped_back, stopped);
  EXPECT_GT(resumed, stepped_back);
  // and stands at the station again
  ex.advanceTo(ex.clock().now() + 4);
  const Eigen::Vector3d at(ex.data()->mocap_pos[0], ex.data()->mocap_pos[1], 0);
  EXPECT_NEAR(std::hypot(at.x(), at.y() - 1.4), 0.0, 0.05);
}

}  // namespace
}  // namespace workcell::sim

namespace workcell::sim {
namespace {

// Tests that a person walks round another who stands in the way: the straight line from ana's station
// to her goal passes 0.2 m from ben, her walk keeps 0.6 m from him (his square on the floor map and its
// clearance), and their bodies never overlap.
TEST(PeopleTest, APersonWalksRoundAnotherInTheWay) {
  const std::string yaml = R"(job: two-people
costs: estimate
workers:
  - {name: left, kind: robot, mount: [-0.45, -0.3, 0.75, 90]}
  - {name: ana, kind: human, mount: [-0.6, 1.4, 0.0, -90]}
  - {name: ben, kind: human, mount: [0.0, 1.0, 0.0, -90]}
parts:
  - {name: cube, kind: cube, at: [0.6, 0.2, 0.785]}
tasks:
  - name: cross
    duration: {ana: 3}
    skills:
      - {type: goto, position: "0.6 0.6"}
  - name: park
    duration: {left: 1}
    primitives:
      - {type: hold, duration: 1}
groups:
  - [cross, park]
)";
  const job::Job job = job::parseJob(yaml, WORKCELL_JOBS_DIR "/kitting/two-people.yaml");
  PhysicsExecutor ex(job);
  const mjModel* m = ex.model();
  const int ana = m->body_mocapid[mj_name2id(m, mjOBJ_BODY, "ana")];
  const int ben = m->body_mocapid[mj_name2id(m, mjOBJ_BODY, "ben")];
  ASSERT_FALSE(ex.start("cross", "ana").has_value());
  double closest = 1e9;
  for (int k = 0; k < 20000 && ex.progress("cross").state == exec::TaskState::kRunning; ++k) {
    ex.advanceTo(ex.clock().now() + 0.002);
    const mjtNum* a = ex.data()->mocap_pos + 3 * ana;
    const mjtNum* b = ex.data()->mocap_pos + 3 * ben;
    closest = std::min(closest, std::hypot(a[0] - b[0], a[1] - b[1]));
  }
  ASSERT_EQ(ex.progress("cross").state, exec::TaskState::kSucceeded) << ex.progress("cross").reason;
  EXPECT_GE(closest, 0.59);
  const exec::ExecutorFigures figures = ex.figures();
  for (const auto& c : physicsFigures(figures).contacts) {
    if (c.pair_class == "human_human") {
      EXPECT_EQ(c.steps, 0);
    }
  }
}

}  // namespace
}  // namespace workcell::sim
