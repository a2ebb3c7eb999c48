// Robot import: the shipped arm byte for byte, and synthetic URDF arms (meshes, merged links, mimic
// joints, grippers, limits) that must each compile and step in MuJoCo.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Dense>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "workcell/mujoco/compile.hpp"
#include "workcell/mujoco/messages.hpp"
#include "workcell/robot/arm.hpp"
#include "workcell/robot/report.hpp"
#include "workcell/robot/import.hpp"

namespace workcell::robot {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void writeText(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

// the 12 outward-facing triangles of a box centred at the origin
std::vector<float> boxTriangles(float hx, float hy, float hz) {
  const float c[8][3] = {{-hx, -hy, -hz}, {hx, -hy, -hz}, {hx, hy, -hz}, {-hx, hy, -hz},
                         {-hx, -hy, hz},  {hx, -hy, hz},  {hx, hy, hz},  {-hx, hy, hz}};
  const int faces[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                            {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  std::vector<float> v;
  for (const auto& f : faces) {
    for (int k : f) v.insert(v.end(), {c[k][0], c[k][1], c[k][2]});
  }
  return v;
}

void writeBinaryStl(const fs::path& path, float hx, float hy, float hz) {
  const std::vector<float> v = boxTriangles(hx, hy, hz);
  const auto n = static_cast<std::uint32_t>(v.size() / 9);
  std::string bytes(84 + 50 * static_cast<std::size_t>(n), '\0');
  std::memcpy(bytes.data() + 80, &n, 4);
  for (std::uint32_t t = 0; t < n; ++t) std::memcpy(bytes.data() + 84 + 50 * t + 12, v.data() + 9 * t, 36);
  writeText(path, bytes);
}

void writeAsciiStl(const fs::path& path, float h) {
  const std::vector<float> v = boxTriangles(h, h, h);
  std::ostringstream os;
  os << "solid box\n";
  for (std::size_t t = 0; t < v.size() / 9; ++t) {
    os << " facet normal 0 0 0\n  outer loop\n";
    for (std::size_t k = 0; k < 3; ++k) {
      os << "   vertex " << v[9 * t + 3 * k] << " " << v[9 * t + 3 * k + 1] << " " << v[9 * t + 3 * k + 2] << "\n";
    }
    os << "  endloop\n endfacet\n";
  }
  os << "endsolid box\n";
  writeText(path, os.str());
}

std::string inertial(double mass, double i = 0.01, const std::string& xyz = "0 0 0.05") {
  const std::string is = std::to_string(i);
  return "<inertial><origin xyz=\"" + xyz + "\"/><mass value=\"" + std::to_string(mass) + "\"/><inertia ixx=\"" + is +
         "\" ixy=\"0\" ixz=\"0\" iyy=\"" + is + "\" iyz=\"0\" izz=\"" + is + "\"/></inertial>";
}

std::string boxGeoms(const std::string& size = "0.05 0.05 0.1") {
  return "<visual><origin xyz=\"0 0 0.05\"/><geometry><box size=\"" + size +
         "\"/></geometry></visual><collision><origin xyz=\"0 0 0.05\"/><geometry><box size=\"" + size +
         "\"/></geometry></collision>";
}

std::string revolute(const std::string& name, const std::string& parent, const std::string& child, const char* axis,
                     const std::string& limit = "<limit lower=\"-2\" upper=\"2\" effort=\"50\" velocity=\"1.5\"/>") {
  return "<joint name=\"" + name + "\" type=\"revolute\"><parent link=\"" + parent + "\"/><child link=\"" + child +
         "\"/><origin xyz=\"0 0 0.1\"/><axis xyz=\"" + axis + "\"/>" + limit + "</joint>";
}

// a serial arm link0 .. linkN with joints j1 .. jN and a massless flange fixed to linkN; `tail` adds
// elements inside <robot>, `link_extra` replaces the geometry of chosen links
std::string serialArm(int n, const std::string& tail = "", const std::map<int, std::string>& link_body = {}) {
  std::string s = "<?xml version=\"1.0\"?>\n<robot name=\"synthetic\">\n";
  for (int k = 0; k <= n; ++k) {
    const auto it = link_body.find(k);
    s += "<link name=\"link" + std::to_string(k) + "\">" +
         (it != link_body.end() ? it->second : inertial(1.0) + boxGeoms()) + "</link>\n";
    if (k > 0) {
      s += revolute("j" + std::to_string(k), "link" + std::to_string(k - 1), "link" + std::to_string(k),
                    k % 2 == 1 ? "0 0 1" : "0 1 0") +
           "\n";
    }
  }
  s += "<link name=\"flange\"/>\n<joint name=\"flange_joint\" type=\"fixed\"><parent link=\"link" +
       std::to_string(n) + "\"/><child link=\"flange\"/><origin xyz=\"0 0 0.1\"/></joint>\n";
  return s + tail + "</robot>\n";
}

// two sliding fingers on the flange; finger_b mimics finger_a when `mimic`
std::string slideFingers(bool mimic, const char* type = "prismatic") {
  std::string s;
  for (const char* f : {"a", "b"}) {
    const std::string name = std::string("finger_") + f;
    s += "<link name=\"" + name + "_link\">" + inertial(0.05, 1e-5, "0 0 0.02") + boxGeoms("0.01 0.02 0.04") +
         "</link>\n<joint name=\"" + name + "_joint\" type=\"" + type +
         "\"><parent link=\"flange\"/><child link=\"" + name + "_link\"/><origin xyz=\"0 0 0.01\"/><axis xyz=\"" +
         (f[0] == 'a' ? "1 0 0" : "-1 0 0") +
         "\"/><limit lower=\"0\" upper=\"0.04\" effort=\"20\" velocity=\"0.1\"/>" +
         (mimic && f[0] == 'b' ? "<mimic joint=\"finger_a_joint\" multiplier=\"1\" offset=\"0.005\"/>" : "") +
         "</joint>\n";
  }
  return s;
}

class RobotImportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device rd;
    dir_ = fs::temp_directory_path() / ("workcell_import_" + std::to_string(rd()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // writes the URDF and returns a spec for it with tool "flange"
  RobotModelSpec spec(const std::string& urdf_text, GripperMode gripper = GripperMode::kNone,
                      const std::string& file = "robot.urdf") {
    writeText(dir_ / file, urdf_text);
    RobotModelSpec s;
    s.urdf = (dir_ / file).string();
    s.tool = "flange";
    s.gripper = gripper;
    return s;
  }

  static RobotMjcf import(const RobotModelSpec& s) {
    return importRobot(s, "p_", MountPose{{0.1, 0.2, 0.75}, 0.3}, WORKCELL_MODELS_DIR_FOR_TESTS);
  }

  // wraps the fragments in a scene of their own, compiles it and steps it 100 times
  mujoco::ModelPtr compileAndStep(const RobotMjcf& r, int steps = 100) {
    const std::string xml =
        "<mujoco model=\"test\">\n<compiler angle=\"radian\" inertiafromgeom=\"auto\"/>\n"
        "<option timestep=\"0.002\" integrator=\"implicit\" cone=\"elliptic\"/>\n<asset>\n" +
        r.assets + "</asset>\n<worldbody>\n<geom name=\"floor\" type=\"plane\" size=\"2 2 0.1\"/>\n" + r.body +
        "</worldbody>\n<actuator>\n" + r.actuators + "</actuator>\n<sensor>\n" + r.sensors +
        "</sensor>\n<equality>\n" + r.equalities + "</equality>\n<contact>\n" + r.contacts + "</contact>\n</mujoco>\n";
    mujoco::MessageScope scope;
    mujoco::ModelPtr m = mujoco::compileModel(xml, "test.xml", r.files);
    data_ = mujoco::DataPtr(mj_makeData(m.get()));
    for (int k = 0; k < steps; ++k) mj_step(m.get(), data_.get());
    for (int k = 0; k < m->nq; ++k) EXPECT_TRUE(std::isfinite(data_->qpos[k])) << "qpos " << k;
    EXPECT_THAT(scope.warnings(), ::testing::IsEmpty());
    return m;
  }

  // a link of 1 kg whose collision geometry is the mesh at uri
  static std::string packageMeshLink(const std::string& uri) {
    return inertial(1.0) + "<collision><geometry><mesh filename=\"" + uri + "\"/></geometry></collision>";
  }

  // imports s with ROS_PACKAGE_PATH set to path for the import alone
  static RobotMjcf importWithRosPackagePath(const RobotModelSpec& s, const std::string& path) {
    ::setenv("ROS_PACKAGE_PATH", path.c_str(), 1);
    RobotMjcf r;
    EXPECT_NO_THROW(r = import(s));
    ::unsetenv("ROS_PACKAGE_PATH");
    return r;
  }

  static std::string expectThrow(const RobotModelSpec& s) {
    try {
      import(s);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    ADD_FAILURE() << "import did not throw";
    return "";
  }

  fs::path dir_;
  mujoco::DataPtr data_;
};

// Tests that the shipped arm's MJCF text is byte-identical to the recorded converter output.
TEST_F(RobotImportTest, ShippedArmMatchesGolden) {
  const MountPose mount{{-0.45, -0.3, 0.75}, std::numbers::pi / 2};
  const RobotMjcf r = importRobot(RobotModelSpec{}, "left_", mount, WORKCELL_MODELS_DIR_FOR_TESTS);
  const std::string golden = readText(std::string(WORKCELL_FIXTURES_DIR) + "/robots/arm6_left.golden.xml");
  ASSERT_FALSE(golden.empty());
  EXPECT_EQ(r.body + r.actuators + r.sensors, golden);
  const RobotMjcf direct =
      urdfToMjcf(readText(std::string(WORKCELL_MODELS_DIR_FOR_TESTS) + "/arm6.urdf"), "left_", mount);
  EXPECT_EQ(direct.body + direct.actuators + direct.sensors, golden);
}

// Tests that the shipped arm's metadata names its chain, finger range, mass and gripper.
TEST_F(RobotImportTest, ShippedArmMetadata) {
  const RobotMjcf r = importRobot(RobotModelSpec{}, "left_", MountPose{}, WORKCELL_MODELS_DIR_FOR_TESTS);
  EXPECT_THAT(r.chain_bodies,
              ::testing::ElementsAre("left_base_link", "left_shoulder_link", "left_upper_arm_link", "left_forearm_link",
                                     "left_wrist1_link", "left_wrist2_link", "left_wrist3_link", "left_gripper_base",
                                     "left_tcp"));
  EXPECT_THAT(r.finger_lower_limits, ::testing::ElementsAre(0.0, 0.0));
  EXPECT_THAT(r.finger_upper_limits, ::testing::ElementsAre(0.04, 0.04));
  EXPECT_NEAR(r.mass, 18.601, 1e-9);
  EXPECT_EQ(r.gripper, GripperMode::kOwn);
  EXPECT_EQ(r.arm_joints.size(), 6u);
}

// Tests that a massless link on a fixed joint disappears into its parent and that a massive one adds its
// mass, centre and parallel-axis tensor to the parent body.
TEST_F(RobotImportTest, FixedLinksMergeWithComposedInertial) {
  // link6 (1 kg at z 0.05 of its frame) carries a 1 kg plate fixed 0.2 above its frame origin
  const std::string plate =
      "<link name=\"plate\">" + inertial(1.0, 0.01, "0 0 0") +
      "</link><joint name=\"plate_joint\" type=\"fixed\"><parent link=\"link6\"/><child link=\"plate\"/>"
      "<origin xyz=\"0 0 0.25\"/></joint>";
  const RobotMjcf r = import(spec(serialArm(6, plate)));
  const auto m = compileAndStep(r);
  EXPECT_EQ(mj_name2id(m.get(), mjOBJ_BODY, "p_flange"), -1);
  EXPECT_EQ(mj_name2id(m.get(), mjOBJ_BODY, "p_plate"), -1);
  const int b = mj_name2id(m.get(), mjOBJ_BODY, "p_link6");
  ASSERT_GE(b, 0);
  EXPECT_NEAR(m->body_mass[b], 2.0, 1e-9);
  EXPECT_NEAR(m->body_ipos[3 * b + 2], 0.15, 1e-9);
  // about the common centre: each 1 kg sits 0.1 m away, so xx = yy = 2 (0.01 + 0.01) and zz = 0.02
  std::vector<double> moments(m->body_inertia + 3 * b, m->body_inertia + 3 * b + 3);
  std::sort(moments.begin(), moments.end());
  EXPECT_NEAR(moments[0], 0.02, 1e-9);
  EXPECT_NEAR(moments[1], 0.04, 1e-9);
  EXPECT_NEAR(moments[2], 0.04, 1e-9);
  EXPECT_NEAR(r.mass, 8.0, 1e-9);
  EXPECT_EQ(m->njnt, 6);
  // the tcp sits on the last moving body, which ends the chain
  EXPECT_EQ(r.chain_bodies.size(), 7u);
  EXPECT_EQ(r.chain_bodies.back(), "p_link6");
  EXPECT_EQ(m->site_bodyid[mj_name2id(m.get(), mjOBJ_SITE, "p_tcp")], b);
}

// Tests that a moving link without mass gets the documented tiny inertia and a warning.
TEST_F(RobotImportTest, MasslessMovingLinkGetsTinyInertia) {
  const RobotMjcf r = import(spec(serialArm(6, "", {{3, boxGeoms()}})));
  EXPECT_THAT(r.warnings, ::testing::Contains(HasSubstr("link 'link3' moves but has no mass")));
  const auto m = compileAndStep(r);
  EXPECT_NEAR(m->body_mass[mj_name2id(m.get(), mjOBJ_BODY, "p_link3")], 1e-3, 1e-12);
}

// Tests that an inertia breaking the triangle inequality is repaired with a warning and then compiles.
TEST_F(RobotImportTest, DegenerateInertiaIsRepaired) {
  const std::string bad =
      "<inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"/>"
      "</inertial>" +
      boxGeoms();
  const RobotMjcf r = import(spec(serialArm(6, "", {{2, bad}})));
  EXPECT_THAT(r.warnings, ::testing::Contains(HasSubstr("link 'link2': inertia with principal moments")));
  const auto m = compileAndStep(r);
  const int b = mj_name2id(m.get(), mjOBJ_BODY, "p_link2");
  const double* i = m->body_inertia + 3 * b;
  EXPECT_GE(i[0] + i[1], i[2]);
  EXPECT_GE(i[1] + i[2], i[0]);
}

// Tests that a mimic finger becomes a joint equality, gets no actuator and follows its leader.
TEST_F(RobotImportTest, MimicJointBecomesEquality) {
  RobotModelSpec s = spec(serialArm(6, slideFingers(true)), GripperMode::kOwn);
  s.fingers = {"finger_a_joint", "finger_b_joint"};
  const RobotMjcf r = import(s);
  EXPECT_THAT(r.equalities, HasSubstr("joint1=\"p_finger_b_joint\" joint2=\"p_finger_a_joint\" "
                                      "polycoef=\"0.005 1 0 0 0\""));
  EXPECT_THAT(r.finger_joints, ::testing::ElementsAre("p_finger_a_joint"));
  EXPECT_THAT(r.finger_actuators, ::testing::ElementsAre("p_finger_a"));
  EXPECT_THAT(r.touch_sensors, ::testing::ElementsAre("p_finger_a_touch", "p_finger_b_touch"));
  EXPECT_THAT(r.finger_lower_limits, ::testing::ElementsAre(0.0));
  EXPECT_THAT(r.finger_upper_limits, ::testing::ElementsAre(0.04));
  const auto m = compileAndStep(r, 0);
  EXPECT_EQ(m->neq, 1);
  EXPECT_EQ(m->eq_type[0], mjEQ_JOINT);
  EXPECT_EQ(m->njnt, 8);
  EXPECT_EQ(m->nu, 7);
  // open the leader and let the follower catch up
  data_->ctrl[mj_name2id(m.get(), mjOBJ_ACTUATOR, "p_finger_a")] = 0.03;
  for (int k = 0; k < 500; ++k) mj_step(m.get(), data_.get());
  const double a = data_->qpos[m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, "p_finger_a_joint")]];
  const double b = data_->qpos[m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, "p_finger_b_joint")]];
  EXPECT_GT(a, 0.01);
  EXPECT_NEAR(b, a + 0.005, 2e-3);
}

// Tests that a prismatic joint mimicking a listed finger follows it without being listed.
TEST_F(RobotImportTest, UnlistedMimicFingerFollows) {
  RobotModelSpec s = spec(serialArm(6, slideFingers(true)), GripperMode::kOwn);
  s.fingers = {"finger_a_joint"};
  const RobotMjcf r = import(s);
  EXPECT_THAT(r.finger_joints, ::testing::ElementsAre("p_finger_a_joint"));
  EXPECT_EQ(r.touch_sensors.size(), 2u);
  const auto m = compileAndStep(r);
  EXPECT_EQ(m->neq, 1);
  EXPECT_EQ(m->njnt, 8);
}

// a COLLADA file in millimetres (its <unit>), Z_UP, holding a tetrahedron per colour, each with its own
// material; a node moves the second one 100 mm along x
std::string colladaFile(const std::vector<std::string>& colours) {
  std::ostringstream x;
  x << "<?xml version=\"1.0\"?>\n<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">\n"
    << "<asset><unit name=\"millimeter\" meter=\"0.001\"/><up_axis>Z_UP</up_axis></asset>\n<library_effects>\n";
  for (std::size_t k = 0; k < colours.size(); ++k) {
    x << "<effect id=\"e" << k << "\"><profile_COMMON><technique sid=\"t\"><phong><diffuse><color>" << colours[k]
      << "</color></diffuse></phong></technique></profile_COMMON></effect>\n";
  }
  x << "</library_effects>\n<library_materials>\n";
  for (std::size_t k = 0; k < colours.size(); ++k) {
    x << "<material id=\"m" << k << "\"><instance_effect url=\"#e" << k << "\"/></material>\n";
  }
  x << "</library_materials>\n<library_geometries>\n";
  for (std::size_t k = 0; k < colours.size(); ++k) {
    x << "<geometry id=\"g" << k << "\"><mesh><source id=\"p" << k << "\"><float_array id=\"a" << k
      << "\" count=\"12\">0 0 0 50 0 0 0 50 0 0 0 50</float_array><technique_common><accessor source=\"#a" << k
      << "\" count=\"4\" stride=\"3\"><param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/>"
      << "<param name=\"Z\" type=\"float\"/></accessor></technique_common></source><vertices id=\"v" << k
      << "\"><input semantic=\"POSITION\" source=\"#p" << k << "\"/></vertices><triangles material=\"s" << k
      << "\" count=\"4\"><input semantic=\"VERTEX\" source=\"#v" << k << "\" offset=\"0\"/>"
      << "<p>0 2 1 0 1 3 0 3 2 1 2 3</p></triangles></mesh></geometry>\n";
  }
  x << "</library_geometries>\n<library_visual_scenes><visual_scene id=\"s\">\n";
  for (std::size_t k = 0; k < colours.size(); ++k) {
    x << "<node id=\"n" << k << "\"><translate>" << 100 * k << " 0 0</translate><instance_geometry url=\"#g" << k
      << "\"><bind_material><technique_common><instance_material symbol=\"s" << k << "\" target=\"#m" << k
      << "\"/></technique_common></bind_material></instance_geometry></node>\n";
  }
  x << "</visual_scene></library_visual_scenes>\n<scene><instance_visual_scene url=\"#s\"/></scene>\n</COLLADA>\n";
  return x.str();
}

// the largest x of an OBJ's vertices
double objMaxX(const std::string& obj) {
  std::istringstream in(obj);
  double best = -1e9;
  for (std::string tag; in >> tag;) {
    if (tag == "v") {
      double x = 0, y = 0, z = 0;
      in >> x >> y >> z;
      best = std::max(best, x);
    } else {
      std::string rest;
      std::getline(in, rest);
    }
  }
  return best;
}

// Tests that a COLLADA visual mesh is read through Assimp: a geom per mesh in its material's colour, in
// metres (the file's unit) and placed by its nodes, shown (group 1) and never colliding.
TEST_F(RobotImportTest, ColladaVisualsKeepTheirShapeAndColours) {
  writeText(dir_ / "meshes" / "shell.dae", colladaFile({"1 0 0 1", "0 0 1 1"}));
  const std::string meshy = inertial(1.0) +
                            "<visual><geometry><mesh filename=\"meshes/shell.dae\"/></geometry></visual>" + boxGeoms();
  const RobotMjcf r = import(spec(serialArm(6, "", {{2, meshy}})));
  for (const auto& w : r.warnings) EXPECT_THAT(w, ::testing::Not(HasSubstr("COLLADA")));
  ASSERT_EQ(r.files.size(), 2u);
  EXPECT_THAT(r.files[0].name, ::testing::EndsWith("shell_0.obj"));
  EXPECT_NEAR(objMaxX(r.files[0].content), 0.05, 1e-9);
  EXPECT_NEAR(objMaxX(r.files[1].content), 0.15, 1e-6);  // Assimp reads floats
  const auto m = compileAndStep(r);
  std::vector<std::string> colours;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_type[g] != mjGEOM_MESH) continue;
    EXPECT_EQ(m->geom_group[g], 1);
    EXPECT_EQ(m->geom_contype[g] | m->geom_conaffinity[g], 0);
    std::ostringstream c;
    c << m->geom_rgba[4 * g] << " " << m->geom_rgba[4 * g + 1] << " " << m->geom_rgba[4 * g + 2];
    colours.push_back(c.str());
  }
  EXPECT_THAT(colours, ::testing::ElementsAre("1 0 0", "0 0 1"));
}

// Tests that a COLLADA collision mesh is read as one mesh of all its parts, and collides.
TEST_F(RobotImportTest, ColladaCollisionIsOneMesh) {
  writeText(dir_ / "part.dae", colladaFile({"1 0 0 1", "0 1 0 1"}));
  const std::string body =
      inertial(1.0) + "<collision><geometry><mesh filename=\"part.dae\"/></geometry></collision>";
  const RobotMjcf r = import(spec(serialArm(6, "", {{1, body}})));
  ASSERT_EQ(r.files.size(), 1u);
  EXPECT_NEAR(objMaxX(r.files[0].content), 0.15, 1e-6);  // Assimp reads floats
  const auto m = compileAndStep(r);
  int colliding = 0;
  for (int g = 0; g < m->ngeom; ++g) colliding += m->geom_type[g] == mjGEOM_MESH && m->geom_contype[g] != 0 ? 1 : 0;
  EXPECT_EQ(colliding, 1);
}

// Tests that a COLLADA visual that cannot be read is shown with the link's collision geometry, with one
// warning per file that says why.
TEST_F(RobotImportTest, UnreadableColladaVisualFallsBackToCollision) {
  writeBinaryStl(dir_ / "meshes" / "shell.stl", 0.03f, 0.03f, 0.05f);
  writeText(dir_ / "meshes" / "shell.dae", "<COLLADA/>");
  const std::string meshy = inertial(1.0) +
                            "<visual><geometry><mesh filename=\"meshes/shell.dae\"/></geometry></visual>"
                            "<collision><geometry><mesh filename=\"meshes/shell.stl\"/></geometry></collision>";
  const RobotMjcf r = import(spec(serialArm(6, "", {{2, meshy}, {4, meshy}})));
  int warnings = 0;
  for (const auto& w : r.warnings) warnings += w.find("shell.dae") != std::string::npos ? 1 : 0;
  EXPECT_EQ(warnings, 1);
  EXPECT_THAT(r.warnings, ::testing::Contains(HasSubstr(": link 'link2': visual mesh 'meshes/shell.dae' is COLLADA that "
                                                        "Assimp could not read; shown with its collision geometry")));
  const auto m = compileAndStep(r);
  int visual_meshes = 0;
  for (int g = 0; g < m->ngeom; ++g) visual_meshes += m->geom_type[g] == mjGEOM_MESH && m->geom_group[g] == 1 ? 1 : 0;
  EXPECT_EQ(visual_meshes, 2);
}

// Tests that a COLLADA file Assimp cannot read is an error naming the URDF, the link and the file.
TEST_F(RobotImportTest, BrokenColladaIsAnError) {
  writeText(dir_ / "part.dae", "<COLLADA/>");
  const std::string body =
      inertial(1.0) + "<collision><geometry><mesh filename=\"part.dae\"/></geometry></collision>";
  const RobotModelSpec s = spec(serialArm(6, "", {{1, body}}));
  const std::string what = expectThrow(s);
  EXPECT_THAT(what, HasSubstr(s.urdf + ": link 'link1': COLLADA mesh '"));
  EXPECT_THAT(what, HasSubstr("part.dae"));
}

// Tests that ASCII STL, which MuJoCo 2.2.2 cannot read, is converted to binary STL.
TEST_F(RobotImportTest, AsciiStlIsConvertedToBinary) {
  writeAsciiStl(dir_ / "ascii.stl", 0.04f);
  const std::string body = inertial(1.0) +
                           "<visual><geometry><mesh filename=\"ascii.stl\" scale=\"2 2 2\"/></geometry></visual>"
                           "<collision><geometry><mesh filename=\"ascii.stl\"/></geometry></collision>";
  const RobotMjcf r = import(spec(serialArm(5, "", {{5, body}})));
  ASSERT_EQ(r.files.size(), 1u);
  EXPECT_EQ(r.files[0].content.size(), 84u + 50u * 12u);
  const auto m = compileAndStep(r);
  // one file, two scales: two assets
  EXPECT_EQ(m->nmesh, 2);
  EXPECT_EQ(m->njnt, 5);
}

// Tests that package:// URIs resolve through spec.packages, and that the VFS name carries the prefix, a
// hash of the bytes and the base name, so the scene text changes when the mesh does.
TEST_F(RobotImportTest, PackageUriThroughSpecPackages) {
  writeBinaryStl(dir_ / "pkgroot" / "meshes" / "link.stl", 0.02f, 0.02f, 0.04f);
  const std::string body = inertial(1.0) +
                           "<collision><geometry><mesh filename=\"package://my_robot/meshes/link.stl\"/></geometry>"
                           "</collision>";
  RobotModelSpec s = spec(serialArm(6, "", {{1, body}}));
  s.packages["my_robot"] = (dir_ / "pkgroot").string();
  const RobotMjcf r = import(s);
  ASSERT_EQ(r.files.size(), 1u);
  EXPECT_THAT(r.files[0].name, ::testing::MatchesRegex("p_[0-9a-f]{16}_link\\.stl"));
  EXPECT_THAT(r.assets, HasSubstr("file=\"" + r.files[0].name + "\""));
  compileAndStep(r);
  writeBinaryStl(dir_ / "pkgroot" / "meshes" / "link.stl", 0.02f, 0.02f, 0.05f);
  EXPECT_NE(import(s).assets, r.assets);
}

// Tests that package:// URIs fall back to the folders of ROS_PACKAGE_PATH holding the package.
TEST_F(RobotImportTest, PackageUriThroughRosPackagePath) {
  writeBinaryStl(dir_ / "ws2" / "my_robot" / "link.stl", 0.02f, 0.02f, 0.04f);
  fs::create_directories(dir_ / "ws1");
  const RobotModelSpec s = spec(serialArm(6, "", {{1, packageMeshLink("package://my_robot/link.stl")}}));
  const RobotMjcf r = importWithRosPackagePath(s, (dir_ / "ws1").string() + ":" + (dir_ / "ws2").string());
  ASSERT_EQ(r.files.size(), 1u);
  compileAndStep(r);
}

// Tests that a missing mesh names the URDF, the link, the URI and every folder searched.
TEST_F(RobotImportTest, MissingMeshNamesEverythingSearched) {
  const std::string body = inertial(1.0) +
                           "<collision><geometry><mesh filename=\"package://my_robot/gone.stl\"/></geometry>"
                           "</collision>";
  RobotModelSpec s = spec(serialArm(6, "", {{2, body}}));
  s.packages["my_robot"] = (dir_ / "root_a").string();
  const std::string path = (dir_ / "ws").string();
  ::setenv("ROS_PACKAGE_PATH", path.c_str(), 1);
  const std::string what = expectThrow(s);
  ::unsetenv("ROS_PACKAGE_PATH");
  EXPECT_THAT(what, HasSubstr(s.urdf + ": link 'link2': mesh 'package://my_robot/gone.stl' not found"));
  EXPECT_THAT(what, HasSubstr((dir_ / "root_a").string()));
  EXPECT_THAT(what, HasSubstr((dir_ / "ws" / "my_robot").string()));
}

// Tests that missing and zero velocity and effort limits get the documented defaults with a warning each.
TEST_F(RobotImportTest, MissingLimitsGetDefaults) {
  // serialArm writes each joint after its child link: j1 missing both limits, j2 both zero
  std::string urdf = serialArm(6);
  const std::string limit = "<limit lower=\"-2\" upper=\"2\" effort=\"50\" velocity=\"1.5\"/>";
  const auto j1 = urdf.find(limit);
  urdf.replace(j1, limit.size(), "<limit lower=\"-2\" upper=\"2\"/>");
  const auto j2 = urdf.find(limit);
  urdf.replace(j2, limit.size(), "<limit lower=\"-2\" upper=\"2\" effort=\"0\" velocity=\"0\"/>");
  const RobotMjcf r = import(spec(urdf));
  for (const char* j : {"j1", "j2"}) {
    EXPECT_THAT(r.warnings,
                ::testing::Contains(HasSubstr("joint '" + std::string(j) + "' has no velocity limit; using 2 rad/s")));
    EXPECT_THAT(r.warnings,
                ::testing::Contains(HasSubstr("joint '" + std::string(j) + "' has no effort limit; using 100 N m")));
  }
  EXPECT_EQ(r.warnings.size(), 4u);
  EXPECT_THAT(r.velocity_limits, ::testing::ElementsAre(2.0, 2.0, 1.5, 1.5, 1.5, 1.5));
  EXPECT_THAT(r.effort_limits, ::testing::ElementsAre(100.0, 100.0, 50.0, 50.0, 50.0, 50.0));
  EXPECT_THAT(r.actuators, HasSubstr("<motor name=\"p_j1\" joint=\"p_j1\" gear=\"1\" ctrllimited=\"true\" "
                                     "ctrlrange=\"-100 100\"/>"));
  compileAndStep(r);
}

// Tests that a continuous joint stays unlimited, as in the shipped converter.
TEST_F(RobotImportTest, ContinuousJointIsUnlimited) {
  std::string urdf = serialArm(6);
  const std::string j6 = "<joint name=\"j6\" type=\"revolute\">";
  urdf.replace(urdf.find(j6), j6.size(), "<joint name=\"j6\" type=\"continuous\">");
  const RobotMjcf r = import(spec(urdf));
  EXPECT_DOUBLE_EQ(r.lower_limits[5], -std::numbers::pi);
  EXPECT_DOUBLE_EQ(r.upper_limits[5], std::numbers::pi);
  const auto m = compileAndStep(r);
  EXPECT_EQ(m->jnt_limited[mj_name2id(m.get(), mjOBJ_JOINT, "p_j6")], 0);
}

// Tests that chains of 3 and 8 moving joints are rejected, naming the count and the links.
TEST_F(RobotImportTest, ChainsOutsideFourToSevenJointsAreRejected) {
  for (int n : {3, 8}) {
    const RobotModelSpec s = spec(serialArm(n), GripperMode::kNone, "arm" + std::to_string(n) + ".urdf");
    EXPECT_THAT(expectThrow(s), HasSubstr(s.urdf + ": the chain from link 'link0' to link 'flange' has " +
                                          std::to_string(n) + " revolute/continuous joints"));
  }
}

// Tests that a prismatic joint inside the chain is an error naming it.
TEST_F(RobotImportTest, PrismaticJointInChainIsRejected) {
  std::string urdf = serialArm(6);
  const std::string j3 = "<joint name=\"j3\" type=\"revolute\">";
  urdf.replace(urdf.find(j3), j3.size(), "<joint name=\"j3\" type=\"prismatic\">");
  const RobotModelSpec s = spec(urdf);
  EXPECT_THAT(expectThrow(s), HasSubstr(s.urdf + ": joint 'j3' between 'link0' and 'flange' is prismatic"));
}

// Tests that an unknown tool link is an error naming the file and the link.
TEST_F(RobotImportTest, UnknownToolLinkIsRejected) {
  RobotModelSpec s = spec(serialArm(6));
  s.tool = "hand";
  EXPECT_THAT(expectThrow(s), HasSubstr(s.urdf + ": no link 'hand' (the tool); links: flange, link0"));
}

// two hinged fingers on the flange, each a link whose pad hangs 5 cm below its axis; finger b turns the other
// way round (axis -y) so that both open outwards; `b_mimic` makes b follow a through a mimic, and `tips`
// hangs a tip link below each on a revolute joint that mimics its finger (a linkage as ROS writes one)
std::string hingeFingers(bool b_mimic, bool tips = false) {
  std::string s;
  for (const char* f : {"a", "b"}) {
    const bool a = f[0] == 'a';
    const std::string name = std::string("finger_") + f;
    const std::string pad = "<collision><origin xyz=\"0 0 0.05\"/><geometry><box size=\"0.01 0.02 0.02\"/></geometry></collision>";
    s += "<link name=\"" + name + "_link\">" + inertial(0.02, 1e-5, "0 0 0.03") + (tips ? "" : pad) + "</link>\n" +
         "<joint name=\"" + name + "_joint\" type=\"revolute\"><parent link=\"flange\"/><child link=\"" + name +
         "_link\"/><origin xyz=\"" + (a ? "0.02" : "-0.02") + " 0 0.01\"/><axis xyz=\"" + (a ? "0 1 0" : "0 -1 0") +
         "\"/><limit lower=\"0\" upper=\"0.785398\" effort=\"2\" velocity=\"2\"/>" +
         (b_mimic && !a ? "<mimic joint=\"finger_a_joint\"/>" : "") + "</joint>\n";
    if (tips) {
      s += "<link name=\"" + name + "_tip\">" + inertial(0.01, 1e-6, "0 0 0.05") + pad + "</link>\n" +
           "<joint name=\"" + name + "_tip_joint\" type=\"revolute\"><parent link=\"" + name + "_link\"/><child link=\"" +
           name + "_tip\"/><axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"2\" velocity=\"2\"/>"
           "<mimic joint=\"" + name + "_joint\" multiplier=\"0\"/></joint>\n";
    }
  }
  return s;
}

// Tests that hinged URDF fingers are driven: a servo in radians per finger, pads on the finger links, and an
// arm that opens them by the pads' arc, their closed end the one that brings the pads to the tool axis.
TEST_F(RobotImportTest, HingedFingersAreDriven) {
  RobotModelSpec s = spec(serialArm(6, hingeFingers(false)), GripperMode::kOwn);
  s.fingers = {"finger_a_joint", "finger_b_joint"};
  const RobotMjcf r = import(s);
  EXPECT_THAT(r.finger_joints, ::testing::ElementsAre("p_finger_a_joint", "p_finger_b_joint"));
  EXPECT_EQ(r.touch_sensors.size(), 2u);
  EXPECT_NEAR(r.finger_upper_limits[0], std::numbers::pi / 4, 1e-6);
  const auto m = compileAndStep(r, 0);
  const int ja = mj_name2id(m.get(), mjOBJ_JOINT, "p_finger_a_joint");
  ASSERT_GE(ja, 0);
  EXPECT_EQ(m->jnt_type[ja], mjJNT_HINGE);
  // kp is the 2 N m effort at 0.6 rad; a finger's armature is light
  const int act = mj_name2id(m.get(), mjOBJ_ACTUATOR, r.finger_actuators[0].c_str());
  EXPECT_NEAR(m->actuator_gainprm[act * mjNGAIN], 2.0 / 0.6, 1e-6);
  EXPECT_LT(m->dof_armature[m->jnt_dofadr[ja]], 1e-3);
  const Arm arm(m.get(), r);
  // 45 degrees at 5 cm: the pads' arc
  EXPECT_NEAR(arm.maxOpening(), 0.05 * std::numbers::pi / 4, 1e-6);
  for (const double target : {0.03, 0.01}) {
    for (int k = 0; k < 1500; ++k) {
      arm.control(m.get(), data_.get(), arm.jointPositions(data_.get()), Eigen::VectorXd::Zero(arm.dofs()));
      arm.commandGripper(data_.get(), target);
      mj_step(m.get(), data_.get());
    }
    EXPECT_NEAR(arm.gripperOpening(data_.get()), target, 2e-3) << target;
  }
}

// Tests that a linkage written as ROS writes one is driven through its mimics: finger b and both tips follow
// finger a, which alone has a servo, and the pads sit on the tips.
TEST_F(RobotImportTest, HingedLinkageFollowsItsMimics) {
  RobotModelSpec s = spec(serialArm(6, hingeFingers(true, true)), GripperMode::kOwn);
  s.fingers = {"finger_a_joint", "finger_b_joint"};
  const RobotMjcf r = import(s);
  EXPECT_THAT(r.finger_joints, ::testing::ElementsAre("p_finger_a_joint"));
  EXPECT_THAT(r.equalities, HasSubstr("joint1=\"p_finger_b_joint\" joint2=\"p_finger_a_joint\""));
  EXPECT_THAT(r.equalities, HasSubstr("joint1=\"p_finger_a_tip_joint\" joint2=\"p_finger_a_joint\""));
  const auto m = compileAndStep(r, 0);
  const Arm arm(m.get(), r);
  EXPECT_NEAR(arm.maxOpening(), 0.05 * std::numbers::pi / 4, 2e-3);
  for (int k = 0; k < 1500; ++k) {
    arm.control(m.get(), data_.get(), arm.jointPositions(data_.get()), Eigen::VectorXd::Zero(arm.dofs()));
    arm.commandGripper(data_.get(), 0.02);
    mj_step(m.get(), data_.get());
  }
  EXPECT_NEAR(arm.gripperOpening(data_.get()), 0.02, 2e-3);
  const int qa = m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, "p_finger_a_joint")];
  const int qb = m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, "p_finger_b_joint")];
  // the mimic is a (soft) equality: b follows a to within a fifth of a degree
  EXPECT_NEAR(data_->qpos[qb], data_->qpos[qa], 3e-3);
}

// Tests that a continuous joint named as a finger is refused: a hinged finger needs its limits.
TEST_F(RobotImportTest, ContinuousFingerIsRejected) {
  std::string fingers = slideFingers(false, "continuous");
  RobotModelSpec s = spec(serialArm(6, fingers), GripperMode::kOwn);
  s.fingers = {"finger_a_joint", "finger_b_joint"};
  EXPECT_THAT(expectThrow(s), HasSubstr(s.urdf + ": finger joint 'finger_a_joint' is continuous; a hinged finger must "
                                                 "be revolute, with the limits it opens and closes between"));
}

// Tests that an unknown finger name lists the joints a finger could be: those off the arm's chain.
TEST_F(RobotImportTest, UnknownFingerListsPrismaticJoints) {
  RobotModelSpec s = spec(serialArm(6, slideFingers(false)), GripperMode::kOwn);
  s.fingers = {"thumb"};
  EXPECT_THAT(expectThrow(s), HasSubstr(s.urdf + ": no joint 'thumb' (a finger); joints off the arm's chain: finger_a_joint, "
                                                 "finger_b_joint"));
}

// Tests that own sliding fingers become force-limited servos with pads and touch sensors.
TEST_F(RobotImportTest, OwnFingersBecomeServosWithPads) {
  RobotModelSpec s = spec(serialArm(6, slideFingers(false)), GripperMode::kOwn);
  s.fingers = {"finger_a_joint", "finger_b_joint"};
  const RobotMjcf r = import(s);
  EXPECT_THAT(r.finger_actuators, ::testing::ElementsAre("p_finger_a", "p_finger_b"));
  // kp: the 20 N effort at 5 cm of error
  EXPECT_THAT(r.actuators, HasSubstr("<position name=\"p_finger_a\" joint=\"p_finger_a_joint\" kp=\"400\" "
                                     "ctrllimited=\"true\" ctrlrange=\"0 0.04\" forcelimited=\"true\" "
                                     "forcerange=\"-20 20\"/>"));
  const auto m = compileAndStep(r);
  int pads = 0;
  for (int g = 0; g < m->ngeom; ++g) pads += m->geom_contype[g] == contact_bits::kPad ? 1 : 0;
  EXPECT_EQ(pads, 2);
  EXPECT_EQ(m->nsensor, 6 * 2 + 2);
}

// Tests that gripper "none" locks the model's fingers with a warning each.
TEST_F(RobotImportTest, GripperNoneLocksFingers) {
  const RobotMjcf r = import(spec(serialArm(6, slideFingers(true)), GripperMode::kNone));
  EXPECT_THAT(r.warnings,
              ::testing::Contains(HasSubstr("joint 'finger_a_joint' (prismatic) is neither in the chain nor a finger; "
                                            "locked at 0")));
  EXPECT_THAT(r.warnings, ::testing::Contains(HasSubstr("joint 'finger_b_joint' (prismatic)")));
  EXPECT_TRUE(r.finger_joints.empty());
  EXPECT_TRUE(r.equalities.empty());
  const auto m = compileAndStep(r);
  EXPECT_EQ(m->njnt, 6);
  EXPECT_EQ(m->nu, 6);
  // the locked finger links still weigh on the last body
  EXPECT_NEAR(m->body_mass[mj_name2id(m.get(), mjOBJ_BODY, "p_link6")], 1.1, 1e-9);
}

// Tests that the workcell gripper attaches at the tool frame moved by the tcp offset, with its fingers,
// servos, pads and touch sensors named as the shipped arm's.
TEST_F(RobotImportTest, WorkcellGripperOnSyntheticArm) {
  RobotModelSpec s = spec(serialArm(6), GripperMode::kWorkcell);
  s.tcp_offset = {0, 0, 0.01};
  const RobotMjcf r = import(s);
  EXPECT_THAT(r.finger_joints, ::testing::ElementsAre("p_finger_left_joint", "p_finger_right_joint"));
  EXPECT_THAT(r.finger_actuators, ::testing::ElementsAre("p_finger_left", "p_finger_right"));
  EXPECT_THAT(r.touch_sensors, ::testing::ElementsAre("p_finger_left_touch", "p_finger_right_touch"));
  EXPECT_THAT(r.finger_upper_limits, ::testing::ElementsAre(0.04, 0.04));
  EXPECT_THAT(r.actuators, HasSubstr("kp=\"800\""));
  EXPECT_NEAR(r.mass, 7.0 + 1.2 + 0.001, 1e-9);
  const auto m = compileAndStep(r, 0);
  mj_forward(m.get(), data_.get());
  // tcp: flange (0.1 above link6) + offset 0.01 + the gripper's 0.10, all along link6's z
  const int site = mj_name2id(m.get(), mjOBJ_SITE, "p_tcp");
  const int b6 = mj_name2id(m.get(), mjOBJ_BODY, "p_link6");
  EXPECT_EQ(m->site_bodyid[site], b6);
  EXPECT_EQ(r.chain_bodies.back(), "p_link6");
  const double* sp = data_->site_xpos + 3 * site;
  const double* bp = data_->xpos + 3 * b6;
  const double* bz = data_->xmat + 9 * b6;
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(sp[k] - bp[k], 0.21 * bz[3 * k + 2], 1e-9);
  for (int k = 0; k < 100; ++k) mj_step(m.get(), data_.get());
  EXPECT_TRUE(std::isfinite(data_->qpos[0]));
  EXPECT_EQ(m->njnt, 8);
}

// Tests that hinge armature and default damping grow with the inertia a joint carries, with the
// documented floor on the wrist.
TEST_F(RobotImportTest, JointTuningScalesWithCarriedInertia) {
  const RobotMjcf r = import(spec(serialArm(6)));
  const auto m = compileAndStep(r);
  for (int k = 1; k < 6; ++k) {
    EXPECT_LE(m->dof_armature[k], m->dof_armature[k - 1]) << "joint " << k + 1;
    EXPECT_LE(m->dof_damping[k], m->dof_damping[k - 1]) << "joint " << k + 1;
  }
  EXPECT_GT(m->dof_armature[0], 0.05);
  EXPECT_DOUBLE_EQ(m->dof_armature[5], 0.01);
  // damping 2/s times (carried inertia + armature), the carried inertia being 10 armatures above the floor
  EXPECT_NEAR(m->dof_damping[0], 2.0 * (m->dof_armature[0] * 10 + m->dof_armature[0]), 1e-9);
}

// a Menagerie-style MJCF arm: defaults in an included file (class hierarchy, childclass), a binary STL
// mesh under meshdir, links link1 .. link7 with hinges j1 .. j7, a hand with two slide fingers coupled by
// a joint equality, model actuators (a motor with gear on j1, a position servo with forcerange on
// finger_a), a floor plane and a light. Angles in degrees or radians; `link0_extra` goes into link0.
struct MjcfArm {
  bool degrees = true;
  std::string link0_extra;
  std::string hand_extra;  // inside the hand body (link7's child)
  std::string j2_attrs;    // on joint j2
  std::string link3_attrs;  // on body link3
  std::string link5_geom_attrs;  // on link5's collision geom
  std::string defaults_text;  // replaces the defaults file when not empty
};

std::string angle(bool degrees, double deg) {
  std::ostringstream os;
  os << std::setprecision(17) << (degrees ? deg : deg * std::numbers::pi / 180.0);
  return os.str();
}

void writeMjcfArm(const fs::path& dir, const MjcfArm& a) {
  const bool d = a.degrees;
  const std::string r170 = angle(d, -170) + " " + angle(d, 170);
  writeText(dir / "parts" / "defaults.xml",
            !a.defaults_text.empty()
                ? a.defaults_text
                : "<mujoco>\n<default>\n  <geom condim=\"3\"/>\n  <default class=\"arm\">\n"
                  "    <joint " + std::string(d ? "" : "limited=\"true\" ") + "range=\"" + r170 +
                      "\" damping=\"2\" armature=\"0.1\"/>\n"
                  "    <geom rgba=\"0.2 0.3 0.4 1\"/>\n"
                  "    <default class=\"visual\"><geom contype=\"0\" conaffinity=\"0\" group=\"2\" density=\"0\" "
                  "material=\"grey\"/></default>\n"
                  "    <default class=\"collision\"><geom group=\"3\" type=\"capsule\" size=\"0.03 0.04\"/></default>\n"
                  "    <default class=\"finger\">\n      <joint type=\"slide\" " + std::string(d ? "" : "limited=\"true\" ") +
                      "range=\"0 0.04\" damping=\"10\" armature=\"0.01\"/>\n"
                  "      <default class=\"pad\"><geom type=\"box\" size=\"0.005 0.01 0.02\" rgba=\"0.9 0.1 0.1 1\" "
                  "mass=\"0.05\"/></default>\n    </default>\n  </default>\n</default>\n</mujoco>\n");
  writeBinaryStl(dir / "assets" / "link.stl", 0.03f, 0.03f, 0.05f);
  std::ostringstream x;
  x << "<mujoco model=\"menagerie_style\">\n  <compiler angle=\"" << (d ? "degree" : "radian") << "\" meshdir=\"assets\""
    << (d ? " autolimits=\"true\"" : "") << "/>\n  <option timestep=\"0.002\"/>\n"
    << "  <include file=\"parts/defaults.xml\"/>\n"
    << "  <asset>\n    <mesh file=\"link.stl\"/>\n    <material name=\"grey\" rgba=\"0.5 0.5 0.5 1\"/>\n"
    << "    <texture name=\"unused\" type=\"2d\" file=\"missing.png\"/>\n  </asset>\n"
    << "  <worldbody>\n    <light name=\"top\" pos=\"0 0 2\"/>\n"
    << "    <geom name=\"floor\" type=\"plane\" size=\"1 1 0.1\"/>\n"
    << "    <body name=\"link0\" childclass=\"arm\">\n" << a.link0_extra
    << "      <geom name=\"link0_visual\" class=\"visual\" type=\"mesh\" mesh=\"link\"/>\n"
    << "      <geom name=\"link0_collision\" class=\"collision\"/>\n";
  std::string close;
  for (int k = 1; k <= 7; ++k) {
    const std::string n = std::to_string(k);
    x << "<body name=\"link" << n << "\" pos=\"0 0 0.1\"" << (k == 2 ? " euler=\"0 0 " + angle(d, 90) + "\"" : "")
      << (k == 3 ? " " + a.link3_attrs : "") << ">\n<inertial pos=\"0 0 0.05\" mass=\"1\" diaginertia=\"0.01 0.01 0.01\"/>\n"
      << "<joint name=\"j" << n << "\" axis=\"" << (k % 2 == 1 ? "0 0 1" : "0 1 0") << "\"" << (k == 2 ? " " + a.j2_attrs : "")
      << (k == 4 ? " range=\"" + angle(d, -120) + " " + angle(d, 10) + "\"" : "") << "/>\n"
      << "<geom name=\"link" << n << "_visual\" class=\"visual\" type=\"mesh\" mesh=\"link\"/>\n"
      << "<geom name=\"link" << n << "_collision\" class=\"collision\"" << (k == 5 ? " " + a.link5_geom_attrs : "")
      << "/>\n";
    close += "</body>\n";
  }
  x << "<body name=\"hand\" pos=\"0 0 0.1\">\n<geom name=\"hand_collision\" type=\"box\" size=\"0.04 0.02 0.01\" "
       "mass=\"0.3\"/>\n" << a.hand_extra;
  for (const char* f : {"a", "b"}) {
    x << "<body name=\"finger_" << f << "\" pos=\"0 0 0.02\">\n<joint name=\"finger_" << f
      << "_joint\" class=\"finger\" axis=\"" << (f[0] == 'a' ? "1 0 0" : "-1 0 0") << "\"/>\n<geom name=\"finger_"
      << f << "_pad\" class=\"pad\" pos=\"0 0 0.02\"/>\n</body>\n";
  }
  x << "</body>\n" << close << "    </body>\n  </worldbody>\n"
    << "  <equality>\n    <joint joint1=\"finger_b_joint\" joint2=\"finger_a_joint\"/>\n  </equality>\n"
    << "  <actuator>\n    <motor name=\"m1\" joint=\"j1\" ctrlrange=\"-2 2\" gear=\"40\"/>\n"
    << "    <position name=\"fa\" joint=\"finger_a_joint\" kp=\"100\" ctrlrange=\"0 0.04\" forcerange=\"-30 30\"/>\n"
    << "  </actuator>\n  <keyframe><key name=\"home\" qpos=\"0 0 0 0 0 0 0 0 0\"/></keyframe>\n</mujoco>\n";
  writeText(dir / "arm.xml", x.str());
}

class MjcfImportTest : public RobotImportTest {
 protected:
  RobotModelSpec mjcfSpec(const MjcfArm& a = {}, GripperMode gripper = GripperMode::kOwn) {
    writeMjcfArm(dir_, a);
    RobotModelSpec s;
    s.mjcf = (dir_ / "arm.xml").string();
    s.tool = "link7";
    s.gripper = gripper;
    if (gripper == GripperMode::kOwn) s.fingers = {"finger_a_joint", "finger_b_joint"};
    s.tcp_offset = {0, 0, 0.15};
    return s;
  }

  static bool anyWarning(const RobotMjcf& r, const std::string& part) {
    for (const auto& w : r.warnings) {
      if (w.find(part) != std::string::npos) return true;
    }
    return false;
  }

  // checks the tcp site sits at tcp_offset in the tool body (FK at q = 0)
  void expectTcpAt(const mjModel* m, const char* body, double dz) {
    mj_forward(m, data_.get());
    const int site = mj_name2id(m, mjOBJ_SITE, "p_tcp");
    const int b = mj_name2id(m, mjOBJ_BODY, body);
    ASSERT_GE(site, 0);
    ASSERT_GE(b, 0);
    const double* sp = data_->site_xpos + 3 * site;
    const double* bp = data_->xpos + 3 * b;
    const double* bz = data_->xmat + 9 * b;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(sp[k] - bp[k], dz * bz[3 * k + 2], 1e-9);
  }
};

// Tests that a degree-model arm with its own fingers imports with prefixed names, radian ranges, the
// effort of its actuators, expanded default classes, coupled fingers and the tcp at the offset.
TEST_F(MjcfImportTest, OwnFingersFromDegreeModel) {
  const RobotMjcf r = import(mjcfSpec());
  EXPECT_EQ(r.base_body, "p_mount");
  EXPECT_THAT(r.arm_joints, ::testing::ElementsAre("p_j1", "p_j2", "p_j3", "p_j4", "p_j5", "p_j6", "p_j7"));
  EXPECT_NEAR(r.lower_limits[0], -170 * std::numbers::pi / 180, 1e-9);
  EXPECT_NEAR(r.upper_limits[3], 10 * std::numbers::pi / 180, 1e-9);
  EXPECT_DOUBLE_EQ(r.effort_limits[0], 80.0);
  EXPECT_DOUBLE_EQ(r.effort_limits[1], 100.0);
  EXPECT_DOUBLE_EQ(r.velocity_limits[0], 2.0);
  EXPECT_THAT(r.finger_joints, ::testing::ElementsAre("p_finger_a_joint"));  // b follows a
  EXPECT_THAT(r.finger_effort_limits, ::testing::ElementsAre(30.0));
  EXPECT_THAT(r.finger_upper_limits, ::testing::ElementsAre(0.04));
  EXPECT_THAT(r.touch_sensors, ::testing::ElementsAre("p_finger_a_touch", "p_finger_b_touch"));
  // 7 link inertials, the hand's and the pads' masses, and link0's capsule at density 1000
  const double capsule = std::numbers::pi * 0.03 * 0.03 * 0.08 + 4.0 / 3.0 * std::numbers::pi * std::pow(0.03, 3);
  EXPECT_NEAR(r.mass, 7.0 + 0.3 + 0.1 + 1000 * capsule, 1e-9);
  EXPECT_EQ(r.chain_bodies.front(), "p_mount");
  EXPECT_EQ(r.chain_bodies.back(), "p_link7");
  EXPECT_EQ(r.files.size(), 1u);
  EXPECT_THAT(r.files[0].name, ::testing::MatchesRegex("p_[0-9a-f]{16}_link\\.stl"));
  EXPECT_TRUE(anyWarning(r, "no velocity limits; the arm joints use 2 rad/s"));
  EXPECT_TRUE(anyWarning(r, "effort of joints j2, j3, j4, j5, j6, j7; using 100 N m"));
  EXPECT_TRUE(anyWarning(r, "left out: option"));
  EXPECT_THAT(r.home, ::testing::ElementsAre(0, 0, 0, 0, 0, 0, 0));
  EXPECT_THAT(r.body, ::testing::Not(HasSubstr("class=")));
  EXPECT_THAT(r.body, ::testing::Not(HasSubstr("light")));

  const auto m = compileAndStep(r);
  double compiled_mass = 0;
  for (int b = 1; b < m->nbody; ++b) compiled_mass += m->body_mass[b];
  EXPECT_NEAR(r.mass, compiled_mass, 1e-9);
  EXPECT_EQ(m->njnt, 9);
  EXPECT_EQ(m->nu, 8);
  EXPECT_EQ(m->neq, 1);
  EXPECT_EQ(m->eq_obj1id[0], mj_name2id(m.get(), mjOBJ_JOINT, "p_finger_b_joint"));
  EXPECT_EQ(m->eq_obj2id[0], mj_name2id(m.get(), mjOBJ_JOINT, "p_finger_a_joint"));
  const int j4 = mj_name2id(m.get(), mjOBJ_JOINT, "p_j4");
  EXPECT_TRUE(m->jnt_limited[j4]);
  EXPECT_NEAR(m->jnt_range[2 * j4], -120 * std::numbers::pi / 180, 1e-9);
  // the body euler in degrees became a quaternion
  const int l2 = mj_name2id(m.get(), mjOBJ_BODY, "p_link2");
  EXPECT_NEAR(m->body_quat[4 * l2], std::cos(std::numbers::pi / 4), 1e-9);
  EXPECT_NEAR(m->body_quat[4 * l2 + 3], std::sin(std::numbers::pi / 4), 1e-9);
  // default classes: rgba from "arm" through childclass, contact bits rewritten, type from "collision"
  const int vis = mj_name2id(m.get(), mjOBJ_GEOM, "p_link0_visual");
  EXPECT_FLOAT_EQ(m->geom_rgba[4 * vis + 2], 0.4f);
  EXPECT_EQ(m->geom_contype[vis], 0);
  EXPECT_EQ(m->geom_group[vis], 1);
  EXPECT_EQ(m->geom_type[vis], mjGEOM_MESH);
  const int col = mj_name2id(m.get(), mjOBJ_GEOM, "p_link3_collision");
  EXPECT_EQ(m->geom_type[col], mjGEOM_CAPSULE);
  EXPECT_EQ(m->geom_contype[col], contact_bits::kArm);
  EXPECT_EQ(m->geom_conaffinity[col], contact_bits::kArmAffinity);
  EXPECT_EQ(m->geom_group[col], 3);
  const int pad = mj_name2id(m.get(), mjOBJ_GEOM, "p_finger_b_pad");
  EXPECT_EQ(m->geom_contype[pad], contact_bits::kPad);
  EXPECT_FLOAT_EQ(m->geom_rgba[4 * pad], 0.9f);
  const int fa = mj_name2id(m.get(), mjOBJ_JOINT, "p_finger_a_joint");
  EXPECT_EQ(m->jnt_type[fa], mjJNT_SLIDE);
  EXPECT_NEAR(m->dof_damping[m->jnt_dofadr[fa]], 10.0, 1e-12);
  // the arm link inertials are kept: the mesh visuals have density 0
  EXPECT_NEAR(m->body_mass[mj_name2id(m.get(), mjOBJ_BODY, "p_link5")], 1.0, 1e-9);
  EXPECT_EQ(mj_name2id(m.get(), mjOBJ_LIGHT, "p_top"), -1);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_SENSOR, "p_j1_pos"), 0);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_SENSOR, "p_finger_a_touch"), 0);
  mj_resetData(m.get(), data_.get());
  expectTcpAt(m.get(), "p_link7", 0.15);
  // the follower tracks its leader
  data_->ctrl[mj_name2id(m.get(), mjOBJ_ACTUATOR, "p_finger_a")] = 0.03;
  for (int k = 0; k < 500; ++k) mj_step(m.get(), data_.get());
  const int fb = mj_name2id(m.get(), mjOBJ_JOINT, "p_finger_b_joint");
  EXPECT_GT(data_->qpos[m->jnt_qposadr[fa]], 0.01);
  EXPECT_NEAR(data_->qpos[m->jnt_qposadr[fb]], data_->qpos[m->jnt_qposadr[fa]], 2e-3);
}

// Tests that a radian model gives the same ranges unconverted.
TEST_F(MjcfImportTest, RadianModelKeepsRanges) {
  MjcfArm a;
  a.degrees = false;
  const RobotMjcf r = import(mjcfSpec(a, GripperMode::kNone));
  EXPECT_NEAR(r.lower_limits[0], -170 * std::numbers::pi / 180, 1e-9);
  EXPECT_NEAR(r.lower_limits[3], -120 * std::numbers::pi / 180, 1e-9);
  const auto m = compileAndStep(r);
  const int l2 = mj_name2id(m.get(), mjOBJ_BODY, "p_link2");
  EXPECT_NEAR(m->body_quat[4 * l2 + 3], std::sin(std::numbers::pi / 4), 1e-9);
}

// Tests that without a gripper the model's fingers are removed with a warning and the tcp is at the offset.
TEST_F(MjcfImportTest, GripperNoneRemovesFingers) {
  const RobotMjcf r = import(mjcfSpec({}, GripperMode::kNone));
  EXPECT_TRUE(r.finger_joints.empty());
  EXPECT_TRUE(anyWarning(r, "joint 'finger_a_joint' (slide, body 'finger_a') is neither in the chain nor a finger"));
  EXPECT_TRUE(anyWarning(r, "equality joint '(unnamed)'"));
  const auto m = compileAndStep(r);
  EXPECT_EQ(m->njnt, 7);
  EXPECT_EQ(m->neq, 0);
  mj_resetData(m.get(), data_.get());
  expectTcpAt(m.get(), "p_link7", 0.15);
}

// Tests that the workcell gripper hangs from the tool body, its tcp 0.10 beyond the offset.
TEST_F(MjcfImportTest, WorkcellGripperAttachesAtTool) {
  const RobotMjcf r = import(mjcfSpec({}, GripperMode::kWorkcell));
  EXPECT_THAT(r.finger_joints, ::testing::ElementsAre("p_finger_left_joint", "p_finger_right_joint"));
  EXPECT_THAT(r.touch_sensors, ::testing::ElementsAre("p_finger_left_touch", "p_finger_right_touch"));
  EXPECT_EQ(r.chain_bodies.back(), "p_tcp");
  const auto m = compileAndStep(r);
  double compiled_mass = 0;
  for (int b = 1; b < m->nbody; ++b) compiled_mass += m->body_mass[b];
  EXPECT_NEAR(r.mass, compiled_mass, 1e-9);
  EXPECT_EQ(m->njnt, 9);
  EXPECT_EQ(mj_name2id(m.get(), mjOBJ_JOINT, "p_finger_a_joint"), -1);
  mj_resetData(m.get(), data_.get());
  expectTcpAt(m.get(), "p_link7", 0.25);
}

// Tests that a free joint in the robot is refused naming the file and the body.
TEST_F(MjcfImportTest, FreeJointIsRejected) {
  MjcfArm a;
  a.link0_extra = "<freejoint name=\"float\"/>\n";
  const std::string msg = expectThrow(mjcfSpec(a));
  EXPECT_THAT(msg, HasSubstr("arm.xml:"));
  EXPECT_THAT(msg, HasSubstr("body 'link0' has a free joint"));
}

// Tests that a chain of 3 hinges is refused with the count.
TEST_F(MjcfImportTest, ShortChainIsRejected) {
  RobotModelSpec s = mjcfSpec();
  s.tool = "link3";
  EXPECT_THAT(expectThrow(s), HasSubstr("has 3 hinge joints (j1, j2, j3); an arm needs 4 to 7"));
}

// Tests that an unknown tool body is refused listing the bodies.
TEST_F(MjcfImportTest, UnknownToolIsRejected) {
  RobotModelSpec s = mjcfSpec();
  s.tool = "flange";
  EXPECT_THAT(expectThrow(s), HasSubstr("no body or site 'flange' (the tool) below the base 'link0'; bodies: link0, link1"));
}

// a hand with two hinged fingers, each pad in a body below its finger's (a linkage tip)
const char* kHingeHand =
    "<body name=\"hinge_a_link\" pos=\"0.02 0 0.02\"><joint name=\"hinge_a\" type=\"hinge\" axis=\"0 1 0\" "
    "range=\"0 45\"/><inertial pos=\"0 0 0.02\" mass=\"0.02\" diaginertia=\"1e-5 1e-5 1e-5\"/>"
    "<body name=\"tip_a\" pos=\"0 0 0.05\"><geom name=\"tip_a_pad\" type=\"box\" size=\"0.005 0.01 0.01\" "
    "mass=\"0.02\"/></body></body>\n"
    "<body name=\"hinge_b_link\" pos=\"-0.02 0 0.02\"><joint name=\"hinge_b\" type=\"hinge\" axis=\"0 -1 0\" "
    "range=\"0 45\"/><inertial pos=\"0 0 0.02\" mass=\"0.02\" diaginertia=\"1e-5 1e-5 1e-5\"/>"
    "<body name=\"tip_b\" pos=\"0 0 0.05\"><geom name=\"tip_b_pad\" type=\"box\" size=\"0.005 0.01 0.01\" "
    "mass=\"0.02\"/></body></body>\n";

// Tests that hinged fingers are driven: servos in radians, touch sites on pads found in child bodies, and
// an arm that opens them by the pads' arc, its closed end the one that brings the pads to the tool axis.
TEST_F(MjcfImportTest, HingedFingersWithPadsBelowThem) {
  MjcfArm a;
  a.hand_extra = kHingeHand;
  RobotModelSpec s = mjcfSpec(a);
  s.tool = "hand";
  s.fingers = {"hinge_a", "hinge_b"};
  const RobotMjcf r = import(s);
  EXPECT_THAT(r.finger_joints, ::testing::ElementsAre("p_hinge_a", "p_hinge_b"));
  EXPECT_THAT(r.touch_sensors, ::testing::ElementsAre("p_hinge_a_touch", "p_hinge_b_touch"));
  EXPECT_NEAR(r.finger_upper_limits[0], std::numbers::pi / 4, 1e-9);
  const auto m = compileAndStep(r, 0);
  // the touch site sits on the tip's pad, in the tip's body
  const int site = mj_name2id(m.get(), mjOBJ_SITE, "p_hinge_a_touch");
  ASSERT_GE(site, 0);
  EXPECT_EQ(m->site_bodyid[site], mj_name2id(m.get(), mjOBJ_BODY, "p_tip_a"));
  const Arm arm(m.get(), r);
  // 45 degrees at 5 cm: the pads' arc
  EXPECT_NEAR(arm.maxOpening(), 0.05 * std::numbers::pi / 4, 1e-6);
  arm.commandGripper(data_.get(), 0.02);
  for (int k = 0; k < 1500; ++k) {
    arm.control(m.get(), data_.get(), arm.jointPositions(data_.get()), Eigen::VectorXd::Zero(arm.dofs()));
    arm.commandGripper(data_.get(), 0.02);
    mj_step(m.get(), data_.get());
  }
  EXPECT_NEAR(arm.gripperOpening(data_.get()), 0.02, 2e-3);
  // opening moved the pads away from the tool axis
  const int tip = mj_name2id(m.get(), mjOBJ_GEOM, "p_tip_a_pad");
  const int tcp = mj_name2id(m.get(), mjOBJ_SITE, "p_tcp");
  const Eigen::Vector3d off = Eigen::Vector3d(data_->geom_xpos + 3 * tip) - Eigen::Vector3d(data_->site_xpos + 3 * tcp);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> frame(data_->site_xmat + 9 * tcp);
  EXPECT_GT((off - off.dot(frame.col(2)) * frame.col(2)).norm(), 0.02 + 0.5 * 0.02);
}

// Tests that a ball joint named as a finger is refused.
TEST_F(MjcfImportTest, BallFingerIsRejected) {
  MjcfArm a;
  a.hand_extra = "<body name=\"ball_link\"><joint name=\"ball_f\" type=\"ball\"/><geom type=\"sphere\" size=\"0.01\" "
                 "mass=\"0.01\"/></body>\n";
  RobotModelSpec s = mjcfSpec(a);
  s.tool = "hand";
  s.fingers = {"ball_f"};
  EXPECT_THAT(expectThrow(s), HasSubstr("finger joint 'ball_f' is a ball joint; fingers must be slide or hinge joints"));
}

// Tests that a missing mesh file is named.
TEST_F(MjcfImportTest, MissingMeshIsNamed) {
  const RobotModelSpec s = mjcfSpec();
  fs::remove(dir_ / "assets" / "link.stl");
  EXPECT_THAT(expectThrow(s), HasSubstr((dir_ / "assets" / "link.stl").string() + "' not found"));
}

// Tests that malformed XML in an included file names that file and the line.
TEST_F(MjcfImportTest, MalformedXmlNamesFileAndLine) {
  MjcfArm a;
  a.defaults_text = "<mujoco>\n<default>\n<geom rgba=\"1 1 1 1\">\n</default>\n</mujoco>\n";
  const std::string msg = expectThrow(mjcfSpec(a));
  EXPECT_THAT(msg, HasSubstr((dir_ / "parts" / "defaults.xml").string() + ":"));
  EXPECT_THAT(msg, HasSubstr("not valid XML"));
}

// Tests that a range without limited, in a file that relies on newer MuJoCo's autolimits, is read as a
// limited joint with one warning naming where, as MuJoCo 2.3 reads it.
TEST_F(MjcfImportTest, RangeWithoutLimitedIsLimited) {
  MjcfArm a;
  a.degrees = false;
  a.defaults_text =
      "<mujoco><default><default class=\"arm\"><joint range=\"-1 1\"/><default class=\"visual\"/>"
      "<default class=\"collision\"/><default class=\"finger\"><default class=\"pad\"/></default></default>"
      "</default></mujoco>";
  const RobotMjcf r = import(mjcfSpec(a, GripperMode::kNone));
  EXPECT_DOUBLE_EQ(r.lower_limits[0], -1.0);
  EXPECT_DOUBLE_EQ(r.upper_limits[6], 1.0);
  EXPECT_THAT(r.body, HasSubstr("limited=\"true\""));
  EXPECT_TRUE(anyWarning(r, "has range but not limited; read as limited"));
  EXPECT_TRUE(anyWarning(r, (dir_ / "arm.xml").string() + ":"));
}

// the tcp site's world frame at q = 0 in the compiled fragments
struct Frame {
  Eigen::Vector3d pos;
  Eigen::Matrix3d rot;
};
Frame tcpFrame(const mjModel* m, mjData* d, const char* site_name) {
  mj_forward(m, d);
  const int site = mj_name2id(m, mjOBJ_SITE, site_name);
  EXPECT_GE(site, 0);
  Frame f;
  f.pos = Eigen::Vector3d(d->site_xpos + 3 * site);
  f.rot = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * site);
  return f;
}

// Tests that a site names the tool frame: its body is the end of the chain and its turned axes are the
// tcp's, moved by tcp_offset along the site's own z (the approach axis).
TEST_F(MjcfImportTest, SiteToolWithTurnedAxis) {
  MjcfArm a;
  a.hand_extra = "<site name=\"attachment_site\" pos=\"0 0.1 0\" quat=\"-1 1 0 0\"/>\n";
  RobotModelSpec s = mjcfSpec(a, GripperMode::kNone);
  s.tool = "attachment_site";
  s.tcp_offset = {0, 0, 0.05};
  const RobotMjcf r = import(s);
  EXPECT_EQ(r.chain_bodies.back(), "p_hand");
  const auto m = compileAndStep(r, 0);
  const Frame tcp = tcpFrame(m.get(), data_.get(), "p_tcp");
  const Frame site = tcpFrame(m.get(), data_.get(), "p_attachment_site");
  EXPECT_TRUE(tcp.rot.isApprox(site.rot, 1e-9));
  EXPECT_TRUE(tcp.pos.isApprox(site.pos + 0.05 * site.rot.col(2), 1e-9));
  // the site's z is the hand's y: the gripper points out of its side, as the site says
  const int hand = mj_name2id(m.get(), mjOBJ_BODY, "p_hand");
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> hand_rot(data_->xmat + 9 * hand);
  EXPECT_NEAR(tcp.rot.col(2).dot(hand_rot.col(1)), 1.0, 1e-9);
}

// Tests that the workcell gripper hangs from a site tool's turned frame: its tcp has the site's axes.
TEST_F(MjcfImportTest, WorkcellGripperOnSiteTool) {
  MjcfArm a;
  a.hand_extra = "<site name=\"attachment_site\" pos=\"0 0.1 0\" quat=\"-1 1 0 0\"/>\n";
  RobotModelSpec s = mjcfSpec(a, GripperMode::kWorkcell);
  s.tool = "attachment_site";
  s.tcp_offset = {0, 0, 0};
  const RobotMjcf r = import(s);
  const auto m = compileAndStep(r, 0);
  const Frame tcp = tcpFrame(m.get(), data_.get(), "p_tcp");
  const Frame site = tcpFrame(m.get(), data_.get(), "p_attachment_site");
  EXPECT_NEAR(tcp.rot.col(2).dot(site.rot.col(2)), 1.0, 1e-9);
  // the gripper's tcp lies on the site's approach axis, beyond it
  const Eigen::Vector3d out = tcp.pos - site.pos;
  EXPECT_GT(out.dot(site.rot.col(2)), 0.05);
  EXPECT_NEAR((out - out.dot(site.rot.col(2)) * site.rot.col(2)).norm(), 0.0, 1e-9);
}

// Tests that tcp_rpy turns the tcp frame in the tool frame, roll about x, pitch about y, yaw about z.
TEST_F(MjcfImportTest, TcpRpyTurnsTheFrame) {
  RobotModelSpec s = mjcfSpec({}, GripperMode::kNone);
  s.tcp_offset = {0, 0, 0};
  const auto straight = compileAndStep(import(s), 0);
  const Frame before = tcpFrame(straight.get(), data_.get(), "p_tcp");
  s.tcp_rpy = {0, 90, 0};
  const auto turned = compileAndStep(import(s), 0);
  const Frame after = tcpFrame(turned.get(), data_.get(), "p_tcp");
  // a pitch of 90 degrees takes z to the old x
  EXPECT_NEAR(after.rot.col(2).dot(before.rot.col(0)), 1.0, 1e-9);
  EXPECT_NEAR(after.rot.col(1).dot(before.rot.col(1)), 1.0, 1e-9);
}

// Tests that a joint's actuatorfrcrange (newer MuJoCo) is its effort limit, and is not written out.
TEST_F(MjcfImportTest, ActuatorFrcRangeIsTheEffortLimit) {
  MjcfArm a;
  a.j2_attrs = "actuatorfrcrange=\"-35 35\"";
  const RobotMjcf r = import(mjcfSpec(a, GripperMode::kNone));
  EXPECT_DOUBLE_EQ(r.effort_limits[1], 35.0);
  EXPECT_THAT(r.body, ::testing::Not(HasSubstr("actuatorfrcrange")));
  compileAndStep(r);
}

// Tests that body gravcomp, which MuJoCo 2.2.2 lacks, becomes a force the arm's controller applies to exactly
// that body: the motors then supply only the rest of the gravity torque, and the arm holds its pose.
TEST_F(MjcfImportTest, GravcompIsAppliedToItsBody) {
  MjcfArm a;
  a.link3_attrs = "gravcomp=\"1\"";
  const RobotMjcf r = import(mjcfSpec(a, GripperMode::kNone));
  EXPECT_THAT(r.body, ::testing::Not(HasSubstr("gravcomp")));
  EXPECT_THAT(r.gravcomp, ::testing::ElementsAre(std::make_pair(std::string("p_link3"), 1.0)));
  const RobotMjcf plain = import(mjcfSpec(MjcfArm{}, GripperMode::kNone));
  EXPECT_TRUE(plain.gravcomp.empty());

  const auto m_plain = compileAndStep(plain, 0);
  const mujoco::DataPtr d_plain(mj_makeData(m_plain.get()));
  const auto m = compileAndStep(r, 0);
  const Arm arm(m.get(), r), arm_plain(m_plain.get(), plain);
  Eigen::VectorXd q(arm.dofs());
  for (Eigen::Index k = 0; k < q.size(); ++k) q[k] = 0.3 * static_cast<double>(k % 3) - 0.2;
  arm.setJointPositions(data_.get(), q);
  arm_plain.setJointPositions(d_plain.get(), q);
  mj_forward(m.get(), data_.get());
  mj_forward(m_plain.get(), d_plain.get());
  arm.control(m.get(), data_.get(), q, Eigen::VectorXd::Zero(arm.dofs()));
  arm_plain.control(m_plain.get(), d_plain.get(), q, Eigen::VectorXd::Zero(arm.dofs()));
  // link3 hangs below joints 1-3: they carry its weight, the joints beyond it none of it
  double lifted = 0;
  for (int k = 0; k < arm.dofs(); ++k) {
    const int dof = m->jnt_dofadr[mj_name2id(m.get(), mjOBJ_JOINT, r.arm_joints[static_cast<std::size_t>(k)].c_str())];
    const int act = mj_name2id(m.get(), mjOBJ_ACTUATOR, r.arm_actuators[static_cast<std::size_t>(k)].c_str());
    EXPECT_NEAR(data_->ctrl[act] + data_->qfrc_applied[dof], d_plain->ctrl[act], 1e-9) << k;
    if (k >= 3) {
      EXPECT_EQ(data_->qfrc_applied[dof], 0.0) << k;
    }
    lifted += std::abs(data_->qfrc_applied[dof]);
  }
  EXPECT_GT(lifted, 0.1);
  for (int k = 0; k < 500; ++k) {
    arm.control(m.get(), data_.get(), q, Eigen::VectorXd::Zero(arm.dofs()));
    mj_step(m.get(), data_.get());
  }
  EXPECT_LT((arm.jointPositions(data_.get()) - q).cwiseAbs().maxCoeff(), 1e-3);
}

// Tests that attributes MuJoCo 2.2.2 does not know (a camera's resolution and focal) are left out with
// one warning each, naming the file and line, and the model compiles.
TEST_F(MjcfImportTest, NewerAttributesAreLeftOutWithTheirLine) {
  MjcfArm a;
  a.hand_extra = "<camera name=\"wrist\" fovy=\"45\" resolution=\"640 480\" focal=\"0.002 0.002\"/>\n"
                 "<camera name=\"wrist2\" resolution=\"320 240\"/>\n";
  const RobotMjcf r = import(mjcfSpec(a, GripperMode::kNone));
  EXPECT_THAT(r.body, ::testing::Not(HasSubstr("resolution")));
  EXPECT_THAT(r.body, ::testing::Not(HasSubstr("focal")));
  EXPECT_THAT(r.body, HasSubstr("fovy=\"45\""));
  int resolution = 0;
  for (const auto& w : r.warnings) resolution += w.find("resolution=") != std::string::npos ? 1 : 0;
  EXPECT_EQ(resolution, 1);
  EXPECT_TRUE(anyWarning(r, (dir_ / "arm.xml").string() + ":"));
  EXPECT_TRUE(anyWarning(r, "camera 'wrist': focal=\"0.002 0.002\" is not a MuJoCo 2.2.2 attribute"));
  compileAndStep(r);
}

// Tests that link pairs the model's own contact bits keep apart are excluded in the scene, and only those;
// and that a body without a visual geom is drawn as its collision geometry.
TEST_F(MjcfImportTest, ModelsOwnContactBitsAreKept) {
  MjcfArm a;
  a.link5_geom_attrs = "contype=\"2\" conaffinity=\"2\"";
  a.hand_extra = "<body name=\"bare\" pos=\"0 0 0.05\"><geom name=\"bare_collision\" type=\"sphere\" size=\"0.01\" "
                 "mass=\"0.01\" group=\"3\"/></body>\n";
  const RobotMjcf r = import(mjcfSpec(a, GripperMode::kNone));
  EXPECT_THAT(r.contacts, HasSubstr("<exclude body1=\"p_link3\" body2=\"p_link5\"/>"));
  EXPECT_THAT(r.contacts, HasSubstr("<exclude body1=\"p_link5\" body2=\"p_link7\"/>"));
  EXPECT_THAT(r.contacts, ::testing::Not(HasSubstr("body1=\"p_link3\" body2=\"p_link7\"")));
  const auto m = compileAndStep(r, 0);
  EXPECT_EQ(m->geom_group[mj_name2id(m.get(), mjOBJ_GEOM, "p_bare_collision")], 2);
  EXPECT_EQ(m->geom_group[mj_name2id(m.get(), mjOBJ_GEOM, "p_link3_collision")], 3);
}

// Tests that a URDF whose root link is "world" (as ROS writes a robot fixed to its cell) imports with
// that link as the mounting frame, under any prefix, and compiles alone as robot check compiles it.
TEST_F(RobotImportTest, WorldRootIsTheMount) {
  const std::string world = "<link name=\"world\"/>\n<joint name=\"world_joint\" type=\"fixed\"><parent link=\"world\"/>"
                            "<child link=\"link0\"/><origin xyz=\"0 0 0.01\"/></joint>\n";
  const RobotModelSpec s = spec(serialArm(6, world));
  for (const std::string prefix : {"", "left_"}) {
    const RobotMjcf r = importRobot(s, prefix, MountPose{}, WORKCELL_MODELS_DIR_FOR_TESTS);
    EXPECT_EQ(r.base_body, prefix + "mount");
    EXPECT_THAT(r.body, ::testing::Not(HasSubstr("name=\"world\"")));
  }
  const RobotReport report = checkRobot(s, WORKCELL_MODELS_DIR_FOR_TESTS, 10);
  EXPECT_EQ(report.robot.arm_joints.size(), 6u);
}

// Tests that the default tool is the link where the chain branches into the hand, never a finger: with
// two hinged fingers on the flange, and with one hinged finger that mimics another.
TEST_F(RobotImportTest, DefaultToolIsNeverAFinger) {
  const std::string fingers =
      "<link name=\"finger_a\">" + inertial(0.05) + "</link>\n<link name=\"finger_b\">" + inertial(0.05) + "</link>\n" +
      revolute("finger_a_joint", "flange", "finger_a", "1 0 0") + "\n" + revolute("finger_b_joint", "flange", "finger_b", "1 0 0") +
      "\n";
  RobotModelSpec s = spec(serialArm(6, fingers));
  EXPECT_EQ(defaultToolLink(s), "flange");
  const std::string one_mimic = "<link name=\"finger_a\">" + inertial(0.05) + "</link>\n" +
                                "<joint name=\"finger_a_joint\" type=\"revolute\"><parent link=\"flange\"/><child "
                                "link=\"finger_a\"/><axis xyz=\"1 0 0\"/><limit lower=\"0\" upper=\"1\" effort=\"5\" "
                                "velocity=\"1\"/><mimic joint=\"j6\"/></joint>\n";
  s = spec(serialArm(6, one_mimic));
  EXPECT_EQ(defaultToolLink(s), "flange");
}

// Tests that ROS_PACKAGE_PATH is crawled as ROS does: a folder holding a package.xml is the package its
// <name> gives, whatever the folder is called.
TEST_F(RobotImportTest, PackageFoundByItsPackageXmlName) {
  writeBinaryStl(dir_ / "ws" / "src" / "checkout-42" / "meshes" / "link.stl", 0.02f, 0.02f, 0.04f);
  writeText(dir_ / "ws" / "src" / "checkout-42" / "package.xml",
            "<?xml version=\"1.0\"?>\n<package format=\"3\">\n  <name> my_robot </name>\n</package>\n");
  const RobotModelSpec s = spec(serialArm(6, "", {{1, packageMeshLink("package://my_robot/meshes/link.stl")}}));
  const RobotMjcf r = importWithRosPackagePath(s, (dir_ / "ws").string());
  ASSERT_EQ(r.files.size(), 1u);
  compileAndStep(r);
}

// Tests that a URDF inside its package finds its package:// meshes without being told where it is.
TEST_F(RobotImportTest, ModelFindsItsOwnPackage) {
  writeBinaryStl(dir_ / "pkg" / "meshes" / "link.stl", 0.02f, 0.02f, 0.04f);
  writeText(dir_ / "pkg" / "package.xml", "<package><name>own_robot</name></package>\n");
  const RobotModelSpec s = spec(serialArm(6, "", {{1, packageMeshLink("package://own_robot/meshes/link.stl")}}),
                                GripperMode::kNone, "pkg/urdf/robot.urdf");
  RobotMjcf r;
  EXPECT_NO_THROW(r = import(s));
  ASSERT_EQ(r.files.size(), 1u);
}

// Tests that <gazebo>, <transmission> and <ros2_control> are not read as model data.
TEST_F(RobotImportTest, SimulatorElementsAreIgnored) {
  const std::string tail =
      "<gazebo reference=\"link1\"><origin xyz=\"not a number\"/><mu1>0.2</mu1></gazebo>\n"
      "<transmission name=\"t\"><type>transmission_interface/SimpleTransmission</type>"
      "<joint name=\"j1\"><limit effort=\"nan\"/></joint></transmission>\n"
      "<ros2_control name=\"r\" type=\"system\"><joint name=\"j1\"><param name=\"x\">1</param></joint></ros2_control>\n";
  const RobotMjcf r = import(spec(serialArm(6, tail)));
  EXPECT_EQ(r.arm_joints.size(), 6u);
}

}  // namespace
}  // namespace workcell::robot
