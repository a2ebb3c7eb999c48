#pragma once

// The RAII handles now live in the MuJoCo layer; these names keep the sim code compiling unchanged.
#include "workcell/mujoco/handles.hpp"

namespace workcell::sim {

/// See workcell::mujoco::ModelDeleter.
using ModelDeleter = workcell::mujoco::ModelDeleter;
/// See workcell::mujoco::DataDeleter.
using DataDeleter = workcell::mujoco::DataDeleter;
/// See workcell::mujoco::ModelPtr.
using ModelPtr = workcell::mujoco::ModelPtr;
/// See workcell::mujoco::DataPtr.
using DataPtr = workcell::mujoco::DataPtr;
using workcell::mujoco::makeData;

}  // namespace workcell::sim
