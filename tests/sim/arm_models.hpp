#pragma once

// Arms for the tests of sim: serial chains of any number of joints from generated URDF, compiled alone,
// and the shipped 6-joint and our 7-joint arm in the workcell scene.
#include <mujoco/mujoco.h>

#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "workcell/mujoco/compile.hpp"
#include "workcell/robot/arm.hpp"
#include "workcell/sim/scene.hpp"
#include "workcell/robot/import.hpp"

namespace workcell::sim::test_arms {

// one revolute joint of a test chain: its axis, and the child link's name and length along z
struct ChainJoint {
  const char* axis;
  const char* link;
  double length;
};

inline std::string inertial(double mass, double z) {
  std::ostringstream s;
  s << "<inertial><origin xyz=\"0 0 " << z << "\"/><mass value=\"" << mass
    << "\"/><inertia ixx=\"0.002\" ixy=\"0\" ixz=\"0\" iyy=\"0.002\" iyz=\"0\" izz=\"0.001\"/></inertial>";
  return s.str();
}

// a serial arm of cylinders with the given joints (each +-2.6 rad), and, when fingers is set, two
// prismatic fingers named like arm6's (left 0..0.04 m, right 0.005..0.035 m); the link "tcp" is the tool
inline std::string chainUrdf(const std::vector<ChainJoint>& joints, bool fingers) {
  std::ostringstream u;
  u << "<?xml version=\"1.0\"?>\n<robot name=\"chain\">\n";
  u << "<link name=\"plinth\">" << inertial(3.0, 0.04)
    << "<collision><origin xyz=\"0 0 0.04\"/><geometry><cylinder radius=\"0.06\" length=\"0.08\"/></geometry>"
       "</collision></link>\n";
  std::string parent = "plinth";
  double offset = 0.08;
  for (std::size_t k = 0; k < joints.size(); ++k) {
    const ChainJoint& j = joints[k];
    u << "<joint name=\"j" << k + 1 << "\" type=\"revolute\"><parent link=\"" << parent << "\"/><child link=\""
      << j.link << "\"/><origin xyz=\"0 0 " << offset << "\"/><axis xyz=\"" << j.axis
      << "\"/><limit lower=\"-2.6\" upper=\"2.6\" effort=\"120\" velocity=\"2.0\"/>"
         "<dynamics damping=\"1.0\"/></joint>\n";
    u << "<link name=\"" << j.link << "\">" << inertial(1.5, j.length / 2)
      << "<collision><origin xyz=\"0 0 " << j.length / 2 << "\"/><geometry><cylinder radius=\"0.04\" length=\""
      << j.length << "\"/></geometry></collision></link>\n";
    parent = j.link;
    offset = j.length;
  }
  u << "<joint name=\"hand_mount\" type=\"fixed\"><parent link=\"" << parent
    << "\"/><child link=\"hand\"/><origin xyz=\"0 0 " << offset << "\"/></joint>\n";
  u << "<link name=\"hand\">" << inertial(0.8, 0.02)
    << "<collision><origin xyz=\"0 0 0.02\"/><geometry><box size=\"0.12 0.05 0.04\"/></geometry></collision>"
       "</link>\n";
  if (fingers) {
    for (const auto& [side, axis, lower, upper] :
         {std::tuple{"left", "1 0 0", 0.0, 0.04}, std::tuple{"right", "-1 0 0", 0.005, 0.035}}) {
      u << "<joint name=\"finger_" << side << "_joint\" type=\"prismatic\"><parent link=\"hand\"/><child link=\"finger_"
        << side << "_link\"/><origin xyz=\"0 0 0.04\"/><axis xyz=\"" << axis << "\"/><limit lower=\"" << lower
        << "\" upper=\"" << upper << "\" effort=\"40\" velocity=\"0.2\"/><dynamics damping=\"20\"/></joint>\n";
      u << "<link name=\"finger_" << side << "_link\">" << inertial(0.1, 0.03)
        << "<collision><origin xyz=\"0 0 0.03\"/><geometry><box size=\"0.01 0.02 0.06\"/></geometry></collision>"
           "</link>\n";
    }
  }
  u << "<joint name=\"tcp_joint\" type=\"fixed\"><parent link=\"hand\"/><child link=\"tcp\"/>"
       "<origin xyz=\"0 0 0.10\"/></joint>\n";
  u << "<link name=\"tcp\">" << inertial(0.001, 0) << "</link>\n</robot>\n";
  return u.str();
}

// a 7-joint arm with links of unusual names, axes z y z y z y z
inline std::vector<ChainJoint> sevenJoints() {
  return {{"0 0 1", "alpha", 0.12}, {"0 1 0", "bravo", 0.25}, {"0 0 1", "charlie", 0.15}, {"0 1 0", "delta", 0.2},
          {"0 0 1", "echo", 0.12},  {"0 1 0", "foxtrot", 0.08}, {"0 0 1", "golf", 0.04}};
}

// a 4-joint arm: base yaw and three pitch joints, so its tool axis stays in the vertical plane of the base
inline std::vector<ChainJoint> fourJoints() {
  return {{"0 0 1", "turret", 0.12}, {"0 1 0", "boom", 0.35}, {"0 1 0", "stick", 0.3}, {"0 1 0", "wrist", 0.06}};
}

// a compiled model of one arm and what the importer says of it
struct ArmModel {
  ModelPtr model;
  robot::RobotMjcf meta;
};

// converts a URDF arm and compiles it alone in a minimal world
inline ArmModel compileChain(const std::string& urdf, robot::GripperMode gripper = robot::GripperMode::kOwn) {
  ArmModel out;
  out.meta = robot::urdfToMjcf(urdf, "c_", robot::MountPose{});
  out.meta.gripper = gripper;
  if (gripper == robot::GripperMode::kNone) {
    out.meta.finger_joints.clear();
    out.meta.finger_actuators.clear();
  }
  std::ostringstream x;
  x << "<mujoco model=\"chain\">\n<compiler angle=\"radian\"/>\n<option timestep=\"0.002\"/>\n<worldbody>\n" << out.meta.body << "</worldbody>\n";
  if (!out.meta.actuators.empty()) x << "<actuator>\n" << out.meta.actuators << "</actuator>\n";
  if (!out.meta.sensors.empty()) x << "<sensor>\n" << out.meta.sensors << "</sensor>\n";
  if (!out.meta.contacts.empty()) x << "<contact>\n" << out.meta.contacts << "</contact>\n";
  if (!out.meta.equalities.empty()) x << "<equality>\n" << out.meta.equalities << "</equality>\n";
  x << "</mujoco>\n";
  out.model = mujoco::compileModel(x.str(), "chain.xml", out.meta.files);
  return out;
}

// the shipped 6-joint arm in the workcell scene
inline ArmModel shippedArm() {
  SceneSpec spec;
  spec.arms.push_back({"left", {-0.45, -0.3, 0.75}, M_PI / 2});
  Scene scene = buildScene(spec);
  return {std::move(scene.model), scene.arms[0]};
}

// our 7-joint arm (models/arm7.urdf) with the workcell gripper on its flange
inline ArmModel arm7() {
  SceneSpec spec;
  robot::RobotModelSpec model;
  model.urdf = modelsDir() + "/arm7.urdf";
  model.tool = "flange";
  model.gripper = robot::GripperMode::kWorkcell;
  spec.arms.push_back({"seven", {-0.45, -0.3, 0.75}, M_PI / 2, model});
  Scene scene = buildScene(spec);
  return {std::move(scene.model), scene.arms[0]};
}

inline Eigen::VectorXd randomJoints(const robot::Arm& arm, std::mt19937& rng, double fraction = 1.0) {
  Eigen::VectorXd q(arm.dofs());
  for (int k = 0; k < arm.dofs(); ++k) {
    const double mid = 0.5 * (arm.lowerLimits()[k] + arm.upperLimits()[k]);
    const double half = 0.5 * fraction * (arm.upperLimits()[k] - arm.lowerLimits()[k]);
    q[k] = std::uniform_real_distribution<double>(mid - half, mid + half)(rng);
  }
  return q;
}

}  // namespace workcell::sim::test_arms
