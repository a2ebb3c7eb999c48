// Robots that are not ours and a cell of our own: third-party-style URDF arms picking and placing in the
// shipped workcell, jobs/mixed-arms on its own two-table scene, and robot check on every model.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "workcell/report/event_json.hpp"
#include "workcell/episode/run.hpp"
#include "workcell/sim/physics_executor.hpp"
#include "../support/physics_registry.hpp"
#include "workcell/sim/registration.hpp"
#include "workcell/robot/report.hpp"

namespace workcell::sim {
namespace {

const exec::ExecutorRegistry& registry() { return workcell::testing::physicsRegistry(); }

episode::RunResult runJob(const job::Job& job) {
  episode::RunSpec spec;
  spec.job = &job;
  spec.executor = "physics";
  return episode::run(spec, registry());
}

std::string eventsOf(const episode::RunResult& r) {
  std::ostringstream out;
  report::writeEventsJsonl(r.events, out);
  return out.str();
}

// who did each task
std::map<std::string, std::string> workersOf(const episode::RunResult& r) {
  std::map<std::string, std::string> out;
  for (const auto& t : r.tasks) out[t.task] = t.worker;
  return out;
}

// Tests that a UR5-style URDF with package:// STL meshes and the workcell gripper, and a Panda-style URDF
// with its own mimic-finger hand, load into the shipped cell and each pick a part and place it in its
// slot, the same way twice.
TEST(OwnRobotsTest, ThirdPartyStyleArmsEachPickAndPlace) {
  const job::Job job = job::loadJob(WORKCELL_FIXTURES_DIR "/robots/byo-job");
  const auto first = runJob(job);
  ASSERT_TRUE(first.success) << first.failure();
  EXPECT_EQ(physicsFigures(first.figures).parts_expected, 2);
  EXPECT_EQ(physicsFigures(first.figures).parts_placed, 2);
  EXPECT_EQ(physicsFigures(first.figures).parts_lost, 0);
  EXPECT_EQ(workersOf(first), (std::map<std::string, std::string>{{"kit_box", "left"}, {"kit_cube", "right"}}));
  EXPECT_EQ(eventsOf(first), eventsOf(runJob(job)));

  // the Panda's second finger follows the first through an equality, not an actuator of its own
  PhysicsExecutor executor(job);
  const mjModel* m = executor.model();
  const int leader = mj_name2id(m, mjOBJ_JOINT, "right_panda_finger_joint1");
  const int follower = mj_name2id(m, mjOBJ_JOINT, "right_panda_finger_joint2");
  ASSERT_GE(leader, 0);
  ASSERT_GE(follower, 0);
  bool coupled = false;
  for (int e = 0; e < m->neq; ++e) {
    coupled = coupled || (m->eq_type[e] == mjEQ_JOINT && m->eq_obj1id[e] == follower && m->eq_obj2id[e] == leader);
  }
  EXPECT_TRUE(coupled);
  EXPECT_LT(mj_name2id(m, mjOBJ_ACTUATOR, "right_panda_finger_joint2"), 0);
  // the UR5's meshes came in through the VFS
  EXPECT_GT(m->nmesh, 5);
}

// the fixture UR5 with a hinged two-finger hand of its own on tool0: a palm, and two revolute fingers whose
// pads, 8 cm below their axes, meet at the tool axis when closed; finger b mimics finger a (as ROS writes a
// linkage hand)
std::string ur5WithHingedHand() {
  std::ifstream in(WORKCELL_FIXTURES_DIR "/robots/ur_description/urdf/ur5.urdf");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string urdf = ss.str();
  const std::string hand = R"(
  <link name="palm">
    <inertial><origin xyz="0 0 0.015"/><mass value="0.3"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial>
    <collision><origin xyz="0 0 0.015"/><geometry><box size="0.04 0.06 0.03"/></geometry></collision>
  </link>
  <joint name="tool0-palm" type="fixed"><parent link="tool0"/><child link="palm"/></joint>
  <link name="finger_a">
    <inertial><origin xyz="0 0 0.05"/><mass value="0.03"/><inertia ixx="2e-5" ixy="0" ixz="0" iyy="2e-5" iyz="0" izz="2e-6"/></inertial>
    <collision><origin xyz="0.005 0 0.08"/><geometry><box size="0.01 0.03 0.03"/></geometry></collision>
  </link>
  <joint name="finger_a_joint" type="revolute"><parent link="palm"/><child link="finger_a"/>
    <origin xyz="0 0 0.03"/><axis xyz="0 1 0"/><limit lower="0" upper="0.5" effort="5" velocity="2"/></joint>
  <link name="finger_b">
    <inertial><origin xyz="0 0 0.05"/><mass value="0.03"/><inertia ixx="2e-5" ixy="0" ixz="0" iyy="2e-5" iyz="0" izz="2e-6"/></inertial>
    <collision><origin xyz="-0.005 0 0.08"/><geometry><box size="0.01 0.03 0.03"/></geometry></collision>
  </link>
  <joint name="finger_b_joint" type="revolute"><parent link="palm"/><child link="finger_b"/>
    <origin xyz="0 0 0.03"/><axis xyz="0 -1 0"/><limit lower="0" upper="0.5" effort="5" velocity="2"/>
    <mimic joint="finger_a_joint"/></joint>
</robot>)";
  urdf.replace(urdf.rfind("</robot>"), 8, hand);
  return urdf;
}

// Tests that a URDF arm with a hinged hand of its own picks and places its part: the fingers are driven in
// radians, opened and closed by their pads' arc, the second through its mimic.
TEST(OwnRobotsTest, HingedUrdfHandPicksAndPlaces) {
  std::random_device rd;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("workcell_hinged_" + std::to_string(rd()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "ur5_hinged.urdf") << ur5WithHingedHand();
  std::filesystem::copy_file(WORKCELL_FIXTURES_DIR "/robots/byo-job/tree.xml", dir / "tree.xml");
  std::ofstream(dir / "job.yaml") << "job: hinged\ncosts: estimate\n"
                                     "packages: {ur_description: " WORKCELL_FIXTURES_DIR "/robots/ur_description}\n"
                                     "workers:\n"
                                     "  - name: left\n    kind: robot\n    mount: [-0.45, -0.3, 0.75, 90]\n"
                                     "    model: {urdf: ur5_hinged.urdf, tool: palm, tcp_offset: [0, 0, 0.11], gripper: own,"
                                     " fingers: [finger_a_joint, finger_b_joint]}\n"
                                     "  - {name: right, kind: robot, mount: [0.45, -0.3, 0.75, 90]}\n"
                                     "parts:\n  - {name: box, kind: small_box, at: [-0.6, 0.10, 0.79], slot: slot_1}\n"
                                     "  - {name: cube, kind: cube, at: [0.6, 0.15, 0.785], slot: slot_4}\n"
                                     "tasks:\n"
                                     "  - name: kit_box\n    duration: {left: 8}\n    primitives:\n"
                                     "      - {type: pick, part: box}\n      - {type: place, slot: slot_1, height: 0.03}\n"
                                     "  - name: kit_cube\n    duration: {right: 8}\n    primitives:\n"
                                     "      - {type: pick, part: cube}\n      - {type: place, slot: slot_4, height: 0.025}\n"
                                     "groups:\n  - [kit_box, kit_cube]\n";
  const job::Job job = job::loadJob(dir.string());
  const auto r = runJob(job);
  std::filesystem::remove_all(dir);
  ASSERT_TRUE(r.success) << r.failure();
  EXPECT_EQ(physicsFigures(r.figures).parts_placed, 2);
  EXPECT_EQ(physicsFigures(r.figures).parts_lost, 0);
  EXPECT_EQ(workersOf(r), (std::map<std::string, std::string>{{"kit_box", "left"}, {"kit_cube", "right"}}));
}

// Tests that an arm given as a MuJoCo model file (our 7-DoF arm, converted by robot check --mjcf) loads
// with the workcell gripper and picks and places its part beside the shipped arm.
TEST(OwnRobotsTest, MjcfArmPicksAndPlaces) {
  const job::Job job = job::loadJob(WORKCELL_FIXTURES_DIR "/robots/mjcf-job");
  const auto r = runJob(job);
  ASSERT_TRUE(r.success) << r.failure();
  EXPECT_EQ(physicsFigures(r.figures).parts_placed, 2);
  EXPECT_EQ(workersOf(r), (std::map<std::string, std::string>{{"kit_box", "left"}, {"kit_cube", "right"}}));
  PhysicsExecutor executor(job);
  EXPECT_GE(mj_name2id(executor.model(), mjOBJ_JOINT, "left_joint7"), 0);
  EXPECT_GE(mj_name2id(executor.model(), mjOBJ_SITE, "left_tcp"), 0);
}

// Tests that jobs/mixed-arms, the shipped 6-DoF arm and our 7-DoF arm on a two-table layout of its own
// with a person walking between the tables, places every part and uses every worker.
TEST(OwnRobotsTest, MixedArmsPlacesEveryPart) {
  const job::Job job = job::loadJob(WORKCELL_JOBS_DIR "/mixed-arms");
  ASSERT_FALSE(job.scene.empty());
  const auto r = runJob(job);
  ASSERT_TRUE(r.success) << r.failure();
  EXPECT_GT(physicsFigures(r.figures).parts_expected, 0);
  EXPECT_EQ(physicsFigures(r.figures).parts_placed, physicsFigures(r.figures).parts_expected);
  EXPECT_EQ(physicsFigures(r.figures).parts_lost, 0);
  std::set<std::string> workers;
  for (const auto& t : r.tasks) workers.insert(t.worker);
  EXPECT_EQ(workers.size(), job.workers.size());
}

struct ModelCase {
  const char* name;
  robot::RobotModelSpec spec;
  int dofs;
  double reach_lo, reach_hi;  // plausible farthest tcp from the first joint [m]
};

// Tests that robot check imports, compiles and samples every model we ship or test with.
TEST(OwnRobotsTest, RobotCheckOnEveryModel) {
  const std::string models = WORKCELL_MODELS_DIR_FOR_OWN_ROBOTS;
  const std::string fixtures = WORKCELL_FIXTURES_DIR "/robots";
  robot::RobotModelSpec arm6;
  arm6.urdf = models + "/arm6.urdf";
  arm6.tool = "tcp";
  arm6.gripper = robot::GripperMode::kOwn;
  arm6.fingers = {"finger_left_joint", "finger_right_joint"};
  robot::RobotModelSpec arm7;
  arm7.urdf = models + "/arm7.urdf";
  arm7.tool = "flange";
  robot::RobotModelSpec ur5;
  ur5.urdf = fixtures + "/ur_description/urdf/ur5.urdf";
  ur5.tool = "tool0";
  ur5.packages = {{"ur_description", fixtures + "/ur_description"}};
  robot::RobotModelSpec panda;
  panda.urdf = fixtures + "/franka_description/robots/panda.urdf";
  panda.tool = "panda_hand";
  panda.tcp_offset = {0, 0, 0.1034};
  panda.gripper = robot::GripperMode::kOwn;
  panda.fingers = {"panda_finger_joint1", "panda_finger_joint2"};
  panda.packages = {{"franka_description", fixtures + "/franka_description"}};
  for (const ModelCase& c : {ModelCase{"arm6", arm6, 6, 0.8, 1.2}, ModelCase{"arm7", arm7, 7, 0.7, 1.3},
                             ModelCase{"ur5", ur5, 6, 0.8, 1.2}, ModelCase{"panda", panda, 7, 0.8, 1.2}}) {
    SCOPED_TRACE(c.name);
    const robot::RobotReport r = robot::checkRobot(c.spec, models, 2000);
    EXPECT_EQ(static_cast<int>(r.robot.arm_joints.size()), c.dofs);
    EXPECT_GT(r.mass, 1.0);
    EXPECT_GT(r.reach_max, c.reach_lo);
    EXPECT_LT(r.reach_max, c.reach_hi);
    EXPECT_EQ(r.samples, 2000);
    EXPECT_FALSE(r.robot.finger_joints.empty());
    const std::string text = robot::formatRobotReport(r);
    EXPECT_THAT(text, ::testing::HasSubstr("degrees of freedom: " + std::to_string(c.dofs)));
    // the same model and seed give the same figures
    EXPECT_EQ(robot::formatRobotReport(robot::checkRobot(c.spec, models, 2000)), text);
  }
  // the Panda's links without inertials are reported as repaired
  const robot::RobotReport p = robot::checkRobot(panda, models, 10);
  EXPECT_THAT(p.robot.warnings, ::testing::Contains(::testing::HasSubstr("no mass")));
}

}  // namespace
}  // namespace workcell::sim

namespace workcell::sim {
namespace {

namespace fs = std::filesystem;

// a copy of the mjcf-job fixture in a fresh folder, with `model_extra` added to the MJCF arm's model
fs::path mjcfJobWith(const std::string& model_extra) {
  const fs::path dir = fs::temp_directory_path() / ("workcell_ready_" + std::to_string(std::random_device{}()));
  fs::create_directories(dir);
  for (const char* f : {"arm7.xml", "tree.xml"}) fs::copy_file(WORKCELL_FIXTURES_DIR "/robots/mjcf-job/" + std::string(f), dir / f);
  std::ifstream in(WORKCELL_FIXTURES_DIR "/robots/mjcf-job/job.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::string model = "model: {mjcf: arm7.xml, tool: flange_link, gripper: workcell";
  yaml.replace(yaml.find(model), model.size(), model + model_extra);
  std::ofstream(dir / "job.yaml") << yaml;
  return dir;
}

// the message of the job error a physics executor of the job throws, or "" when none
std::string readyError(const fs::path& dir) {
  try {
    const job::Job job = job::loadJob(dir.string());
    const PhysicsExecutor ex(job);
  } catch (const job::JobError& e) {
    fs::remove_all(dir);
    return e.what();
  }
  fs::remove_all(dir);
  return "";
}

// Tests that a job's ready pose that puts a link into the table is refused at load, with the job's line
// and the colliding pair named.
TEST(ReadyPoseTest, ReadyPoseInTheTableIsRefusedWithThePair) {
  const std::string msg = readyError(mjcfJobWith(", ready: [0, 1.6, 0, 1.6, 0, 0, 0]"));
  EXPECT_THAT(msg, ::testing::HasSubstr("job.yaml:12: workers[0].model.ready: robot 'left': its ready pose collides ("));
  EXPECT_THAT(msg, ::testing::HasSubstr(" into table_top)"));
}

// Tests that a ready pose of the wrong length, or outside the joint limits, is refused with its line.
TEST(ReadyPoseTest, ReadyPoseMustFitTheArm) {
  EXPECT_THAT(readyError(mjcfJobWith(", ready: [0, 0.3, 0, -1.2, 0, 1.2]")),
              ::testing::HasSubstr("job.yaml:12: workers[0].model.ready: robot 'left': ready has 6 angles; expected 7"));
  EXPECT_THAT(readyError(mjcfJobWith(", ready: [0, 2.2, 0, 0, 0, 0, 0]")),
              ::testing::HasSubstr("ready puts joint joint2 outside its limits"));
}

// Tests that a clear ready pose is where the arm starts and goes back to, and the job still runs.
TEST(ReadyPoseTest, GivenReadyPoseIsWhereTheArmWaits) {
  const fs::path dir = mjcfJobWith(", ready: [0, 1.5, 0, -2.0, 0, 0, 0]");
  const job::Job job = job::loadJob(dir.string());
  const PhysicsExecutor ex(job);
  const auto qpos = [&](const char* joint) { return ex.data()->qpos[ex.model()->jnt_qposadr[mj_name2id(ex.model(), mjOBJ_JOINT, joint)]]; };
  EXPECT_NEAR(qpos("left_joint2"), 1.5, 1e-9);
  EXPECT_NEAR(qpos("left_joint4"), -2.0, 1e-9);
  const episode::RunResult r = runJob(job);
  EXPECT_TRUE(r.success);
  ASSERT_TRUE(physicsFigures(r.figures).parts_placed);
  EXPECT_EQ(*physicsFigures(r.figures).parts_placed, 2);
  fs::remove_all(dir);
}

// Tests that an arm whose joints have dry friction (frictionloss 3 N m, as some Menagerie arms have)
// settles at its targets and kits its part: the controller pushes through the friction.
TEST(ReadyPoseTest, ArmWithFrictionlossSettles) {
  const fs::path dir = mjcfJobWith("");
  std::ifstream in(dir / "arm7.xml");
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  int joints = 0;
  for (std::size_t at = xml.find("<joint name=\"joint"); at != std::string::npos; at = xml.find("<joint name=\"joint", at + 30)) {
    xml.insert(at + 7, "frictionloss=\"3\" ");
    ++joints;
  }
  ASSERT_EQ(joints, 7);
  std::ofstream(dir / "arm7.xml") << xml;
  const job::Job job = job::loadJob(dir.string());
  const episode::RunResult r = runJob(job);
  fs::remove_all(dir);
  EXPECT_TRUE(r.success) << (r.failures.empty() ? "" : r.failures.front().message);
  ASSERT_TRUE(physicsFigures(r.figures).parts_placed);
  EXPECT_EQ(*physicsFigures(r.figures).parts_placed, 2);
}

}  // namespace
}  // namespace workcell::sim
