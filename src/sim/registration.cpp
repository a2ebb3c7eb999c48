#include "workcell/sim/registration.hpp"

#include "workcell/sim/physics_executor.hpp"

namespace workcell::sim {

void registerPhysicsExecutor(exec::ExecutorRegistry& registry) {
  registry.add(
      "physics",
      [](const exec::ExecutorRequest& r) {
        PhysicsOptions options;
        options.seed = r.seed;
        return std::make_unique<PhysicsExecutor>(r.job, options);
      },
      [](const job::Job& job) {
        for (const auto& w : job.workers) {
          if (w.kind == job::WorkerKind::kRobot && w.mount) return true;
        }
        return false;
      });
}

}  // namespace workcell::sim
