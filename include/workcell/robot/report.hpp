#pragma once

// What `workcell robot check` says of a robot model: its chain, limits, mass, tool frame and reach.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "workcell/mujoco/handles.hpp"
#include "workcell/robot/import.hpp"

namespace workcell::robot {

/// A robot imported on its own, compiled, and sampled.
struct RobotReport {
  RobotMjcf robot;              ///< the import (names without a prefix)
  std::string mjcf;             ///< a complete MJCF document of the robot alone (meshes by their VFS names)
  mujoco::ModelPtr model;               ///< that document compiled
  double mass = 0;              ///< every body's mass [kg]
  std::array<double, 3> tool_at_zero{};  ///< the tcp at zero joint angles (clamped into the limits), base frame [m]
  /// The tcp frame's axes at zero joint angles, base frame: x, y and z (the approach axis).
  std::array<std::array<double, 3>, 3> tool_axes{};
  /// How the approach axis lies against the flange at zero joints: the cosine of its angle to the last arm
  /// joint's axis, turned to point away from the joint before it (1: straight out of the flange; near 0:
  /// sideways; below 0: back into the arm).
  double approach_outward = 1;
  int samples = 0;              ///< joint configurations sampled for the reach
  double reach_max = 0;         ///< farthest tcp from the first joint's origin [m]
  double radius_min = 0;        ///< nearest and farthest tcp from the first joint's axis, horizontally [m]
  double radius_max = 0;
  double z_min = 0;             ///< lowest and highest tcp relative to the base [m]
  double z_max = 0;
};

/// The tool link a URDF arm most likely means when none is named: from the root, through revolute,
/// continuous and fixed joints only (never into fingers), the link with the most revolute joints above it,
/// then the farthest down through fixed joints (a flange, tool0, a hand). Throws std::runtime_error naming
/// the file when it cannot be read; empty for an MJCF model.
std::string defaultToolLink(const RobotModelSpec& spec);

/// The MJCF document of one imported robot alone: the robot's fragments under a world with gravity, the
/// workcell's timestep and integrator; compiles with robot.files.
std::string robotDocument(const RobotMjcf& robot);

/// Imports the model with no name prefix, mounted at the origin, compiles it alone and samples `samples`
/// joint configurations within the limits (seeded, so the same model gives the same figures); throws
/// std::runtime_error naming the model file and the link or joint, or what MuJoCo refused.
RobotReport checkRobot(const RobotModelSpec& spec, const std::string& models_dir, int samples = 4000,
                       std::uint64_t seed = 1);

/// The report as text for a terminal, one fact per line.
std::string formatRobotReport(const RobotReport& report);

}  // namespace workcell::robot
