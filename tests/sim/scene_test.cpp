#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "../support/mujoco_test.hpp"
#include "workcell/mujoco/compile.hpp"
#include "workcell/mujoco/faults.hpp"
#include "workcell/sim/scene.hpp"

namespace ws = workcell::sim;

namespace {

using MujocoTest = workcell::testing::MujocoTest;

constexpr double kYaw90 = std::numbers::pi / 2;
constexpr double kTableTop = 0.75;

ws::SceneSpec twoArmSpec() {
  ws::SceneSpec spec;
  spec.models_dir = ws::modelsDir();
  spec.arms = {{"left", {-0.45, -0.3, kTableTop}, kYaw90}, {"right", {0.45, -0.3, kTableTop}, kYaw90}};
  return spec;
}

int id(const mjModel* m, mjtObj type, const std::string& name) {
  return mj_name2id(m, type, name.c_str());
}

double partZ(const mjModel* m, const mjData* d, const std::string& name) {
  return d->xpos[3 * id(m, mjOBJ_BODY, name) + 2];
}

// the shipped kitting job's scene: two arms, five parts, one person
ws::SceneSpec kittingSpec() {
  ws::SceneSpec spec = twoArmSpec();
  spec.parts = {{"small_box", "box", {-0.6, 0.10, 0.79}},     {"cube", "cube", {0.6, 0.10, 0.785}},
                {"slim_cylinder", "pin", {-0.6, 0.20, 0.80}}, {"heavy_cylinder", "weight", {0.6, 0.20, 0.79}},
                {"cube", "cap", {0.0, 0.30, 0.775}}};
  spec.humans = {{"ana", {0.0, 1.4, 0.0}, -kYaw90}};
  return spec;
}

// four arms (two on each long edge), 18 parts of all kinds (4 in each bin, 10 in a row on the
// table) and one person
ws::SceneSpec fourArmSpec() {
  ws::SceneSpec spec = twoArmSpec();
  spec.arms.push_back({"far_left", {-0.2, 0.35, kTableTop}, -kYaw90});
  spec.arms.push_back({"far_right", {0.2, 0.35, kTableTop}, -kYaw90});
  const auto kinds = ws::partKinds();
  std::size_t n = 0;
  for (const double bin_x : {-0.6, 0.6}) {
    for (const double dx : {-0.05, 0.05}) {
      for (const double dy : {-0.05, 0.05}) {
        const std::string& kind = kinds[n++ % kinds.size()];
        spec.parts.push_back({kind, "", {bin_x + dx, 0.15 + dy, kTableTop + 0.01 + ws::partKind(kind).half_height + 0.001}});
      }
    }
  }
  for (int i = 0; i < 10; ++i) {
    const std::string& kind = kinds[n++ % kinds.size()];
    spec.parts.push_back({kind, "", {-0.45 + 0.1 * i, -0.12, kTableTop + ws::partKind(kind).half_height + 0.001}});
  }
  spec.humans = {{"ana", {0.0, 1.4, 0.0}, -kYaw90}};
  return spec;
}

// steps the scene with every arm held in a pose leaning over the table by gravity compensation, or
// limp; returns the first fault checkData() reports, if any
std::optional<workcell::mujoco::SimFault> stepScene(const ws::Scene& scene, mjData* d, int steps, bool held) {
  const mjModel* m = scene.model.get();
  const std::vector<double> pose = {0.3, 0.7, 1.0, 0.2, 0.8, 0.0};
  std::vector<int> dadr;
  std::vector<int> act;
  for (const auto& arm : scene.arms) {
    for (std::size_t i = 0; i < arm.arm_joints.size(); ++i) {
      const int j = id(m, mjOBJ_JOINT, arm.arm_joints[i]);
      d->qpos[m->jnt_qposadr[j]] = pose[i];
      dadr.push_back(m->jnt_dofadr[j]);
      act.push_back(id(m, mjOBJ_ACTUATOR, arm.arm_actuators[i]));
    }
  }
  workcell::mujoco::WarningCounts seen = workcell::mujoco::snapshot(d);
  for (int step = 0; step < steps; ++step) {
    if (held) {
      mj_forward(m, d);
      for (std::size_t k = 0; k < act.size(); ++k) d->ctrl[act[k]] = d->qfrc_bias[dadr[k]];
    }
    mj_step(m, d);
    if (auto fault = workcell::mujoco::checkData(m, d, seen)) return fault;
  }
  return std::nullopt;
}

// bytes of one mjData of the model: its buffer and its stack
double dataMegabytes(const mjData* d) { return (d->nbuffer + 8.0 * d->nstack) / 1e6; }

}  // namespace

using SceneTest = MujocoTest;

// Tests that the template alone compiles with its sites, cameras and timestep.
TEST_F(SceneTest, TemplateCompilesWithoutArms) {
  ws::SceneSpec spec;
  spec.models_dir = ws::modelsDir();
  const ws::Scene scene = ws::buildScene(spec);
  ASSERT_NE(scene.model, nullptr);
  for (const char* s : {"slot_1", "slot_2", "slot_3", "slot_4", "station_human", "bin_left", "bin_right"}) {
    EXPECT_GE(id(scene.model.get(), mjOBJ_SITE, s), 0) << s;
  }
  for (const char* c : {"overview", "cam_left", "cam_right", "cam_human"}) {
    EXPECT_GE(id(scene.model.get(), mjOBJ_CAMERA, c), 0) << c;
  }
  EXPECT_DOUBLE_EQ(scene.model->opt.timestep, 0.002);
}

// Tests that a two-arm scene has every joint, actuator, sensor, site and body of each arm.
TEST_F(SceneTest, TwoArmSceneHasAllNames) {
  const ws::Scene scene = ws::buildScene(twoArmSpec());
  const mjModel* m = scene.model.get();
  ASSERT_EQ(scene.arms.size(), 2u);
  for (const std::string p : {"left_", "right_"}) {
    for (int i = 1; i <= 6; ++i) {
      const std::string j = p + "joint" + std::to_string(i);
      EXPECT_GE(id(m, mjOBJ_JOINT, j), 0) << j;
      EXPECT_GE(id(m, mjOBJ_ACTUATOR, j), 0) << j;
      EXPECT_GE(id(m, mjOBJ_SENSOR, j + "_pos"), 0) << j;
      EXPECT_GE(id(m, mjOBJ_SENSOR, j + "_vel"), 0) << j;
    }
    for (const std::string f : {"finger_left", "finger_right"}) {
      EXPECT_GE(id(m, mjOBJ_JOINT, p + f + "_joint"), 0) << f;
      EXPECT_GE(id(m, mjOBJ_ACTUATOR, p + f), 0) << f;
      EXPECT_GE(id(m, mjOBJ_SITE, p + f + "_touch"), 0) << f;
      EXPECT_GE(id(m, mjOBJ_SENSOR, p + f + "_touch"), 0) << f;
    }
    EXPECT_GE(id(m, mjOBJ_SITE, p + "tcp"), 0);
    EXPECT_GE(id(m, mjOBJ_BODY, p + "tcp"), 0);
    EXPECT_GE(id(m, mjOBJ_BODY, p + "base_link"), 0);
    EXPECT_GE(id(m, mjOBJ_BODY, p + "gripper_base"), 0);
  }
  EXPECT_EQ(scene.arms[0].tcp_site, "left_tcp");
  EXPECT_EQ(scene.arms[1].arm_joints.front(), "right_joint1");
}

// Tests that each arm has six limited hinges, two finger slides and the URDF limits.
TEST_F(SceneTest, ArmHasSixHingesAndTwoSlides) {
  const ws::Scene scene = ws::buildScene(twoArmSpec());
  const mjModel* m = scene.model.get();
  for (const auto& arm : scene.arms) {
    ASSERT_EQ(arm.arm_joints.size(), 6u);
    ASSERT_EQ(arm.finger_joints.size(), 2u);
    for (const auto& j : arm.arm_joints) {
      EXPECT_EQ(m->jnt_type[id(m, mjOBJ_JOINT, j)], mjJNT_HINGE) << j;
      EXPECT_EQ(m->jnt_limited[id(m, mjOBJ_JOINT, j)], 1) << j;
    }
    for (const auto& j : arm.finger_joints) {
      const int jid = id(m, mjOBJ_JOINT, j);
      EXPECT_EQ(m->jnt_type[jid], mjJNT_SLIDE) << j;
      EXPECT_DOUBLE_EQ(m->jnt_range[2 * jid + 1], 0.04);
    }
    ASSERT_EQ(arm.velocity_limits.size(), 6u);
    ASSERT_EQ(arm.effort_limits.size(), 6u);
    for (double v : arm.velocity_limits) EXPECT_TRUE(v >= 2.0 && v <= 3.0) << v;
    EXPECT_DOUBLE_EQ(arm.effort_limits[0], 150.0);
    const int a1 = id(m, mjOBJ_ACTUATOR, arm.arm_actuators[0]);
    EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * a1 + 1], 150.0);
    EXPECT_EQ(arm.finger_effort_limits, (std::vector<double>{40.0, 40.0}));
    EXPECT_EQ(arm.finger_velocity_limits, (std::vector<double>{0.2, 0.2}));
  }
}

// Tests that gravity compensation holds a bent pose for 2 s without warnings.
TEST_F(SceneTest, GravityCompensationHoldsPose) {
  ws::SceneSpec spec = twoArmSpec();
  spec.parts = {{"cube", "", {0.0, 0.25, kTableTop + 0.025}}};
  const ws::Scene scene = ws::buildScene(spec);
  const mjModel* m = scene.model.get();
  ws::DataPtr d = ws::makeData(m);

  // a bent pose leaning over the table so that gravity loads every joint
  const std::vector<double> pose = {0.3, 0.7, 1.0, 0.2, 0.8, 0.0};
  std::vector<int> qadr;
  std::vector<int> dadr;
  std::vector<int> act;
  for (const auto& arm : scene.arms) {
    for (std::size_t i = 0; i < arm.arm_joints.size(); ++i) {
      const int j = id(m, mjOBJ_JOINT, arm.arm_joints[i]);
      qadr.push_back(m->jnt_qposadr[j]);
      dadr.push_back(m->jnt_dofadr[j]);
      act.push_back(id(m, mjOBJ_ACTUATOR, arm.arm_actuators[i]));
      d->qpos[qadr.back()] = pose[i];
    }
    for (const auto& f : arm.finger_actuators) d->ctrl[id(m, mjOBJ_ACTUATOR, f)] = 0.02;
  }
  const std::vector<double> q0(pose.begin(), pose.end());

  double max_dev = 0.0;
  for (int step = 0; step < 1000; ++step) {
    mj_forward(m, d.get());
    for (std::size_t k = 0; k < act.size(); ++k) d->ctrl[act[k]] = d->qfrc_bias[dadr[k]];
    mj_step(m, d.get());
    for (std::size_t k = 0; k < qadr.size(); ++k) {
      max_dev = std::max(max_dev, std::abs(d->qpos[qadr[k]] - pose[k % pose.size()]));
    }
  }
  EXPECT_LT(max_dev, 0.02);
  EXPECT_NEAR(d->time, 2.0, 1e-9);
  expectNoSimWarnings(d.get());
}

// Tests that parts of every kind settle on the table and in a bin at their half height.
TEST_F(SceneTest, PartsRestOnTableAndInBins) {
  ws::SceneSpec spec;
  spec.models_dir = ws::modelsDir();
  double x = -0.3;
  for (const auto& kind : ws::partKinds()) {
    const double hh = ws::partKind(kind).half_height;
    spec.parts.push_back({kind, "", {x, 0.25, kTableTop + hh + 0.002}});
    spec.parts.push_back({kind, "", {-0.6, 0.15, kTableTop + 0.01 + hh + 0.002}});  // left bin
    x += 0.15;
  }
  const ws::Scene scene = ws::buildScene(spec);
  const mjModel* m = scene.model.get();
  ws::DataPtr d = ws::makeData(m);
  // bin parts are stacked sideways so they do not start overlapping
  for (std::size_t i = 1; i < spec.parts.size(); i += 2) {
    const int b = id(m, mjOBJ_BODY, scene.parts[i]);
    const int q = m->jnt_qposadr[m->body_jntadr[b]];
    d->qpos[q] += -0.06 + 0.04 * static_cast<double>(i / 2);
  }
  for (int step = 0; step < 1000; ++step) mj_step(m, d.get());
  for (std::size_t i = 0; i < spec.parts.size(); ++i) {
    const double hh = ws::partKind(spec.parts[i].kind).half_height;
    const double floor_z = (i % 2 == 0) ? kTableTop : kTableTop + 0.01;
    EXPECT_NEAR(partZ(m, d.get(), scene.parts[i]), floor_z + hh, 0.003) << scene.parts[i];
  }
  EXPECT_EQ(scene.parts[0], "part_small_box_1");
  expectNoSimWarnings(d.get());
}

// Tests that closed fingers hold a heavy cylinder against gravity by friction.
TEST_F(SceneTest, FingersHoldPartByFriction) {
  // arm straight up, a part between the open pads; closing must hold it against gravity
  ws::SceneSpec spec;
  spec.models_dir = ws::modelsDir();
  spec.arms = {{"left", {-0.45, -0.3, kTableTop}, kYaw90}};
  ws::Scene probe = ws::buildScene(spec);
  ws::DataPtr pd = ws::makeData(probe.model.get());
  mj_forward(probe.model.get(), pd.get());
  const int tcp = id(probe.model.get(), mjOBJ_SITE, "left_tcp");
  const double* tp = pd->site_xpos + 3 * tcp;

  spec.parts = {{"heavy_cylinder", "held", {tp[0], tp[1], tp[2] - 0.03}}};
  const ws::Scene scene = ws::buildScene(spec);
  const mjModel* m = scene.model.get();
  ws::DataPtr d = ws::makeData(m);
  const auto& arm = scene.arms[0];
  for (const auto& f : arm.finger_joints) d->qpos[m->jnt_qposadr[id(m, mjOBJ_JOINT, f)]] = 0.04;
  std::vector<int> dadr;
  std::vector<int> act;
  for (std::size_t i = 0; i < arm.arm_joints.size(); ++i) {
    dadr.push_back(m->jnt_dofadr[id(m, mjOBJ_JOINT, arm.arm_joints[i])]);
    act.push_back(id(m, mjOBJ_ACTUATOR, arm.arm_actuators[i]));
  }
  const double z0 = tp[2] - 0.03;
  for (int step = 0; step < 1000; ++step) {
    mj_forward(m, d.get());
    for (std::size_t k = 0; k < act.size(); ++k) d->ctrl[act[k]] = d->qfrc_bias[dadr[k]];
    // close only after the part is settled between the pads
    for (const auto& f : arm.finger_actuators) d->ctrl[id(m, mjOBJ_ACTUATOR, f)] = 0.0;
    mj_step(m, d.get());
  }
  EXPECT_NEAR(partZ(m, d.get(), "held"), z0, 0.01);
  for (const auto& t : arm.touch_sensors) {
    const int s = id(m, mjOBJ_SENSOR, t);
    EXPECT_GT(d->sensordata[m->sensor_adr[s]], 5.0) << t;
  }
  expectNoSimWarnings(d.get());
}

// Tests that a missing models folder gives an error naming the template path.
TEST_F(SceneTest, MissingModelsDirGivesClearError) {
  ws::SceneSpec spec = twoArmSpec();
  spec.models_dir = "/nonexistent/models";
  try {
    ws::buildScene(spec);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/models/workcell.xml"), std::string::npos)
        << e.what();
  }
}

// Tests that a missing or malformed arm URDF gives an error naming the file.
TEST_F(SceneTest, BadUrdfGivesClearError) {
  const auto dir = std::filesystem::temp_directory_path() / "workcell_scene_test_bad_urdf";
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(ws::modelsDir() + "/workcell.xml", dir / "workcell.xml",
                             std::filesystem::copy_options::overwrite_existing);
  ws::SceneSpec spec = twoArmSpec();
  spec.models_dir = dir.string();

  // missing urdf file
  std::filesystem::remove(dir / "arm6.urdf");
  try {
    ws::buildScene(spec);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("arm6.urdf"), std::string::npos) << e.what();
  }

  // malformed urdf text
  std::ofstream(dir / "arm6.urdf") << "<robot name=\"broken\"><link name=\"a\"></robot>";
  try {
    ws::buildScene(spec);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("arm6.urdf"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

// Tests that an unknown part kind is refused with a message listing the known kinds.
TEST_F(SceneTest, UnknownPartKindThrows) {
  ws::SceneSpec spec;
  spec.models_dir = ws::modelsDir();
  spec.parts = {{"anvil", "", {0, 0, 1}}};
  try {
    ws::buildScene(spec);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "unknown part kind 'anvil' (known: small_box, cube, slim_cylinder, heavy_cylinder)");
  }
}

// Tests that the buffers follow the scene: a bigger scene gets bigger ones, and the generated
// text's <size> element says what the model holds, so that it compiles to the same sizes.
TEST_F(SceneTest, BufferSizesFollowTheScene) {
  const ws::Scene small = ws::buildScene(kittingSpec());
  const ws::Scene big = ws::buildScene(fourArmSpec());
  const ws::BufferSizes s = ws::sceneBufferSizes(small.model.get());
  const ws::BufferSizes b = ws::sceneBufferSizes(big.model.get());
  EXPECT_EQ(small.model->nconmax, s.nconmax);
  EXPECT_EQ(small.model->njmax, s.njmax);
  EXPECT_EQ(small.model->nstack, s.nstack);
  EXPECT_GT(b.nconmax, s.nconmax);
  EXPECT_GT(b.njmax, s.njmax);
  EXPECT_GT(b.nstack, s.nstack);
  const std::string size = "<size njmax=\"" + std::to_string(b.njmax) + "\" nconmax=\"" + std::to_string(b.nconmax) +
                           "\" nstack=\"" + std::to_string(b.nstack) + "\"/>";
  EXPECT_NE(big.xml.find(size), std::string::npos) << size;
  const auto again = workcell::mujoco::compileModel(big.xml, "four_arms.xml");
  EXPECT_EQ(again->nconmax, b.nconmax);
  EXPECT_EQ(again->njmax, b.njmax);
  EXPECT_EQ(again->nstack, b.nstack);
}

// Tests that the shipped kitting scene steps held and limp without a buffer fault, using well
// under its buffers, in a few MB per mjData.
TEST_F(SceneTest, KittingSceneNeverOverflows) {
  const ws::Scene scene = ws::buildScene(kittingSpec());
  for (const bool held : {true, false}) {
    ws::DataPtr d = ws::makeData(scene.model.get());
    const auto fault = stepScene(scene, d.get(), 500, held);
    EXPECT_FALSE(fault.has_value()) << fault->message;
    EXPECT_LT(2 * d->maxuse_con, scene.model->nconmax) << "held " << held;
    EXPECT_LT(2 * d->maxuse_efc, scene.model->njmax) << "held " << held;
    EXPECT_LT(d->maxuse_stack + d->maxuse_stack / 2, scene.model->nstack) << "held " << held;
    EXPECT_LT(dataMegabytes(d.get()), 4.0);
    expectNoSimWarnings(d.get());
  }
}

// Tests that four arms and 18 parts step held and limp without a buffer fault, with margin, in
// modest memory (the fixed template sizes overflowed the contact buffer on the first step).
TEST_F(SceneTest, FourArmEighteenPartSceneNeverOverflows) {
  const ws::Scene scene = ws::buildScene(fourArmSpec());
  ASSERT_EQ(scene.parts.size(), 18u);
  for (const bool held : {true, false}) {
    ws::DataPtr d = ws::makeData(scene.model.get());
    const auto fault = stepScene(scene, d.get(), 500, held);
    EXPECT_FALSE(fault.has_value()) << fault->message;
    EXPECT_GT(d->maxuse_con, 100) << "the scene no longer needs more than the old fixed nconmax";
    EXPECT_LT(2 * d->maxuse_con, scene.model->nconmax) << "held " << held;
    EXPECT_LT(d->maxuse_efc + d->maxuse_efc / 2, scene.model->njmax) << "held " << held;
    EXPECT_LT(d->maxuse_stack + d->maxuse_stack / 2, scene.model->nstack) << "held " << held;
    EXPECT_LT(dataMegabytes(d.get()), 16.0);
    expectNoSimWarnings(d.get());
  }
}

// Tests that the old fixed buffer (nconmax = 100) overflows in the four-arm scene and that the
// fault names the buffer, so that such a failure is no longer blamed on a grasp.
TEST_F(SceneTest, FixedContactBufferOverflowsInTheFourArmScene) {
  expectWarning("Pre-allocated contact buffer is full. Increase nconmax above 100.");
  ws::Scene scene = ws::buildScene(fourArmSpec());
  scene.model->nconmax = 100;
  ws::DataPtr d = ws::makeData(scene.model.get());
  const auto fault = stepScene(scene, d.get(), 50, true);
  ASSERT_TRUE(fault.has_value());
  EXPECT_EQ(fault->kind, workcell::mujoco::FaultKind::contact_buffer);
  EXPECT_NE(fault->message.find("the contact buffer overflowed at t = "), std::string::npos) << fault->message;
  EXPECT_NE(fault->message.find("(nconmax = 100 contacts; the scene needs more)"), std::string::npos) << fault->message;
}

namespace {

// a folder of scene files for one test, removed at the end
class SceneFiles {
 public:
  explicit SceneFiles(const std::string& name)
      : dir_(std::filesystem::temp_directory_path() / ("workcell_scene_files_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_ / "meshes");
  }
  ~SceneFiles() { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return (dir_ / name).string();
  }
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
};

// a binary STL of a tetrahedron scaled by s
std::string tetrahedronStl(float s) {
  std::string out(80, '\0');
  auto put = [&](const void* p, std::size_t n) { out.append(static_cast<const char*>(p), n); };
  const std::uint32_t count = 4;
  put(&count, 4);
  const float v[4][3] = {{0, 0, 0}, {s, 0, 0}, {0, s, 0}, {0, 0, s}};
  const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  for (const auto& f : faces) {
    const float normal[3] = {0, 0, 0};
    put(normal, sizeof normal);
    for (int k = 0; k < 3; ++k) put(v[f[k]], 3 * sizeof(float));
    const std::uint16_t attr = 0;
    put(&attr, 2);
  }
  return out;
}

const char* kSecondTable = R"(<mujoco>
  <compiler angle="radian" meshdir="meshes"/>
  <asset>
    <mesh name="wedge" file="wedge.stl"/>
    <material name="second_mat" rgba="0.2 0.6 0.3 1"/>
  </asset>
  <default>
    <default class="second">
      <geom contype="1" conaffinity="0" material="second_mat"/>
    </default>
  </default>
  <worldbody>
    <body name="second_table" pos="0 2 0">
      <geom name="second_top" class="second" type="box" size="0.4 0.3 0.02" pos="0 0 0.73"/>
      <geom name="second_wedge" class="second" type="mesh" mesh="wedge" pos="0 0 0.75"/>
      <site name="second_slot" pos="0 0 0.75" size="0.01"/>
    </body>
  </worldbody>
</mujoco>
)";

}  // namespace

// Tests that the scene files of a job are merged in order: the shipped workcell first, then a second table
// with its own mesh, material and default class, and that arms and parts still go in.
TEST_F(MujocoTest, SceneFragmentsMergeInOrder) {
  const SceneFiles files("merge");
  files.write("meshes/wedge.stl", tetrahedronStl(0.1f));
  ws::SceneSpec spec = twoArmSpec();
  spec.fragments = {ws::modelsDir() + "/workcell.xml", files.write("second.xml", kSecondTable)};
  spec.parts = {{"cube", "c1", {0.0, 2.0, 0.78}}};
  const ws::Scene scene = ws::buildScene(spec);
  const mjModel* m = scene.model.get();
  EXPECT_GE(id(m, mjOBJ_GEOM, "table_top"), 0);
  EXPECT_GE(id(m, mjOBJ_BODY, "second_table"), 0);
  EXPECT_GE(id(m, mjOBJ_SITE, "second_slot"), 0);
  EXPECT_GE(id(m, mjOBJ_BODY, "left_base_link"), 0);
  EXPECT_GE(id(m, mjOBJ_BODY, "c1"), 0);
  EXPECT_EQ(m->nmesh, 1);
  const int wedge = id(m, mjOBJ_GEOM, "second_wedge");
  ASSERT_GE(wedge, 0);
  EXPECT_EQ(m->geom_type[wedge], mjGEOM_MESH);
  // the default class of the second file applies to its geoms
  EXPECT_EQ(m->geom_contype[id(m, mjOBJ_GEOM, "second_top")], 1);
  // the mesh is named by a hash of its bytes, so a changed mesh changes the scene text (the cache key)
  const std::string before = ws::generateScene(spec).xml;
  files.write("meshes/wedge.stl", tetrahedronStl(0.2f));
  EXPECT_NE(ws::generateScene(spec).xml, before);
}

// Tests that a scene file of the user's own can stand alone, without the markers of the shipped one.
TEST_F(MujocoTest, SceneOfOneFileWithoutMarkers) {
  const SceneFiles files("alone");
  const std::string cell = files.write("cell.xml", R"(<mujoco model="cell">
  <compiler angle="radian"/>
  <option timestep="0.002" integrator="implicit" cone="elliptic" impratio="10"/>
  <worldbody>
    <geom name="floor" type="plane" size="3 3 0.1" contype="1" conaffinity="0"/>
    <body name="bench" pos="0 0 0">
      <geom name="bench_top" type="box" size="0.6 0.4 0.02" pos="0 0 0.73" contype="1" conaffinity="0"/>
    </body>
  </worldbody>
</mujoco>
)");
  ws::SceneSpec spec = twoArmSpec();
  spec.fragments = {cell};
  spec.parts = {{"cube", "c1", {0.0, 0.2, 0.78}}};
  const ws::Scene scene = ws::buildScene(spec);
  EXPECT_GE(id(scene.model.get(), mjOBJ_BODY, "right_base_link"), 0);
  EXPECT_GE(id(scene.model.get(), mjOBJ_BODY, "c1"), 0);
  EXPECT_GE(id(scene.model.get(), mjOBJ_ACTUATOR, "left_joint1"), 0);
}

// Tests that what a later scene file may not do is refused with its file and line.
TEST_F(MujocoTest, SceneFragmentErrorsNameFileAndLine) {
  const SceneFiles files("errors");
  auto errorOf = [&](const std::string& text) {
    ws::SceneSpec spec;
    spec.fragments = {ws::modelsDir() + "/workcell.xml", files.write("extra.xml", text)};
    try {
      (void)ws::generateScene(spec);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string extra = (files.dir() / "extra.xml").string();
  EXPECT_NE(errorOf("<mujoco>\n  <option timestep=\"0.01\"/>\n</mujoco>").find(extra + ":2: <option> may only be set by the first"),
            std::string::npos);
  EXPECT_NE(errorOf("<mujoco>\n<compiler angle=\"degree\"/>\n</mujoco>").find("angle"), std::string::npos);
  EXPECT_NE(errorOf("<mujoco>\n<include file=\"x.xml\"/>\n</mujoco>").find(":2: <include> is not supported"), std::string::npos);
  EXPECT_NE(errorOf("<mujoco>\n<worldbody>\n<body>\n</mujoco>").find(extra + ":"), std::string::npos);
  EXPECT_NE(errorOf("<robot/>").find("the root element is not <mujoco>"), std::string::npos);
  EXPECT_NE(errorOf("<mujoco><asset><mesh name=\"m\" file=\"gone.stl\"/></asset></mujoco>").find("is not a file"),
            std::string::npos);
  // an OBJ whose face names a vertex it does not have never reaches MuJoCo (2.2.2 reads past its vertices)
  files.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 99\n");
  EXPECT_NE(errorOf("<mujoco><asset><mesh name=\"m\" file=\"bad.obj\"/></asset></mujoco>").find("line 6: face index 99 names no vertex"),
            std::string::npos);
  // the arms are written in radians, so the base document must read radians
  ws::SceneSpec degrees;
  degrees.fragments = {files.write("degrees.xml", "<mujoco>\n  <compiler angle=\"degree\"/>\n</mujoco>")};
  try {
    (void)ws::generateScene(degrees);
    ADD_FAILURE() << "a base document in degrees was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("degrees.xml:2: the first scene file reads angles in degrees"), std::string::npos) << e.what();
  }
}

// Tests that a comment in a scene file that mentions a closing tag does not capture what is generated.
TEST_F(MujocoTest, SceneCommentsCannotSwallowGeneratedContent) {
  const SceneFiles files("comments");
  std::string cell = ws::generateScene(ws::SceneSpec{}).xml;  // the shipped template, markers replaced
  const std::string text = "<mujoco model=\"c\">\n  <!-- bodies go before </worldbody>, meshes before </asset> -->\n" +
                           cell.substr(cell.find('>', cell.find("<mujoco")) + 1);
  ws::SceneSpec spec = twoArmSpec();
  spec.fragments = {files.write("cell.xml", text)};
  spec.parts = {{"cube", "c1", {0.0, 0.25, 0.78}}};
  const ws::Scene scene = ws::buildScene(spec);
  EXPECT_GE(id(scene.model.get(), mjOBJ_BODY, "left_base_link"), 0);
  EXPECT_GE(id(scene.model.get(), mjOBJ_BODY, "c1"), 0);
}
