#pragma once

// What every robot import (the shipped arm, URDF, MJCF) shares: one arm joint's fragments, and the small
// name helpers of their messages (private to sim).
#include <algorithm>
#include <cctype>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "workcell/mujoco/mjcf_text.hpp"
#include "workcell/robot/import.hpp"

namespace workcell::robot::detail {

/// A finger servo's kp, in both importers: a sliding finger's is its force at 5 cm of error, a hinged
/// finger's its torque at 0.6 rad.
inline constexpr double kFingerForceTravel = 0.05;  // m
inline constexpr double kFingerTorqueTurn = 0.6;    // rad

/// A joint name without a trailing "_joint" ("finger_left_joint" -> "finger_left"), for actuator names.
inline std::string stripJointSuffix(const std::string& name) {
  const std::string suffix = "_joint";
  if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
    return name.substr(0, name.size() - suffix.size());
  }
  return name;
}

/// The tool centre point's pose in the tool frame: tcp_offset, turned by tcp_rpy (degrees, about the
/// fixed x, then y, then z, as URDF's rpy).
inline Eigen::Isometry3d tcpOffset(const RobotModelSpec& spec) {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(spec.tcp_offset[0], spec.tcp_offset[1], spec.tcp_offset[2]);
  t.linear() = (Eigen::AngleAxisd(spec.tcp_rpy[2] * kDeg, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(spec.tcp_rpy[1] * kDeg, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(spec.tcp_rpy[0] * kDeg, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return t;
}

/// "a, b, c", or "none" for no names.
inline std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out.empty() ? "none" : out;
}

/// The text in lower case (ASCII).
inline std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

/// Adds an arm joint (its MuJoCo name, already prefixed): a raw torque motor of the same name (the
/// controller does computed torque with gravity compensation), its position and velocity sensors, and
/// its limits in out.
inline void addArmJoint(RobotMjcf& out, std::ostream& actuators, std::ostream& sensors, const std::string& jname,
                        double velocity, double effort, double lower, double upper) {
  using mujoco::mjcf::num;
  actuators << "  <motor name=\"" << jname << "\" joint=\"" << jname << "\" gear=\"1\" ctrllimited=\"true\" ctrlrange=\""
            << num(-effort) << " " << num(effort) << "\"/>\n";
  sensors << "  <jointpos name=\"" << jname << "_pos\" joint=\"" << jname << "\"/>\n";
  sensors << "  <jointvel name=\"" << jname << "_vel\" joint=\"" << jname << "\"/>\n";
  out.arm_joints.push_back(jname);
  out.arm_actuators.push_back(jname);
  out.arm_pos_sensors.push_back(jname + "_pos");
  out.arm_vel_sensors.push_back(jname + "_vel");
  out.velocity_limits.push_back(velocity);
  out.effort_limits.push_back(effort);
  out.lower_limits.push_back(lower);
  out.upper_limits.push_back(upper);
}

}  // namespace workcell::robot::detail
