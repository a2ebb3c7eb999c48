// Contacts and physics settings: the contact report's classes, a job's `physics:` settings, and the
// exported model.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "workcell/mujoco/compile.hpp"
#include "workcell/sim/contact_monitor.hpp"
#include "workcell/sim/physics_executor.hpp"

namespace workcell::sim {
namespace {

std::string kittingText() {
  std::ifstream in(WORKCELL_JOBS_DIR "/kitting/job.yaml");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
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

// Tests that a job's physics settings reach the model an episode simulates, and that a job without
// them keeps the scene's own (implicit, 2 ms in the shipped workcell).
TEST(PhysicsSettingsTest, TheJobsIntegratorAndTimestepAreSimulated) {
  const job::Job euler = kittingWith("physics: {integrator: euler, timestep: 0.001}\n");
  EXPECT_EQ(euler.physics.integrator, "euler");
  const PhysicsExecutor a(euler);
  EXPECT_EQ(a.model()->opt.integrator, mjINT_EULER);
  EXPECT_DOUBLE_EQ(a.model()->opt.timestep, 0.001);
  const PhysicsExecutor b(kittingWith("physics: {integrator: rk4}\n"));
  EXPECT_EQ(b.model()->opt.integrator, mjINT_RK4);
  EXPECT_DOUBLE_EQ(b.model()->opt.timestep, 0.002);
  std::string plain = kittingText();
  plain = plain.substr(0, plain.find("\nphysics:"));
  const job::Job none = job::parseJob(plain + "\n", WORKCELL_JOBS_DIR "/kitting/job.yaml");
  EXPECT_TRUE(none.physics.integrator.empty());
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

}  // namespace
}  // namespace workcell::sim
