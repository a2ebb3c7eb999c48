#pragma once

#include "workcell/exec/registry.hpp"

namespace workcell::sim {

/// Registers the physics executor as "physics" with the episode library; "auto" picks it for a job
/// whose robots have mounts (a physics workcell).
void registerPhysicsExecutor(exec::ExecutorRegistry& registry);

}  // namespace workcell::sim
