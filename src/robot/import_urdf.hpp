#pragma once

// Importing any URDF arm (the general rules; urdfToMjcf keeps the shipped arm's).
#include <string>

#include "workcell/robot/import.hpp"

namespace workcell::robot::detail {

/// Imports spec.urdf: the chain spec.base..spec.tool, fixed links merged, meshes into the VFS, the gripper
/// spec.gripper asks for (models_dir/gripper.urdf for GripperMode::kWorkcell). Throws std::runtime_error
/// naming the model file and the link or joint.
RobotMjcf importUrdfRobot(const RobotModelSpec& spec, const std::string& prefix, const MountPose& mount,
                          const std::string& models_dir);

}  // namespace workcell::robot::detail
