#pragma once

// Importing an arm given as a MuJoCo model file (MJCF, as MuJoCo Menagerie ships them).
#include <string>

#include "workcell/robot/import.hpp"

namespace workcell::robot::detail {

/// Default velocity limits MJCF cannot express (it has no velocity limits).
inline constexpr double kMjcfDefaultHingeVelocity = 2.0;  ///< rad/s
inline constexpr double kMjcfDefaultSlideVelocity = 0.2;  ///< m/s

/// Imports spec.mjcf: includes resolved, default classes expanded onto each element, angles in radians,
/// every name prefixed, the subtree of spec.base under a mount body "<prefix>mount", the chain spec.base ..
/// spec.tool as the arm, meshes and textures into the VFS, and the gripper spec.gripper asks for
/// (models_dir/gripper.urdf for GripperMode::kWorkcell). Throws std::runtime_error naming the model file
/// (with the line) and the body or joint.
RobotMjcf importMjcfRobot(const RobotModelSpec& spec, const std::string& prefix, const MountPose& mount,
                          const std::string& models_dir);

}  // namespace workcell::robot::detail
