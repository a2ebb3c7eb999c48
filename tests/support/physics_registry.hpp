#pragma once

// The episode library's executors as the CLI has them, the physics executor registered (for tests in sim).
#include "workcell/episode/run.hpp"
#include "workcell/sim/registration.hpp"

namespace workcell::testing {

/// One registry for the test process with the physics executor registered.
inline const exec::ExecutorRegistry& physicsRegistry() {
  static const exec::ExecutorRegistry r = [] {
    exec::ExecutorRegistry out;
    sim::registerPhysicsExecutor(out);
    return out;
  }();
  return r;
}

}  // namespace workcell::testing
