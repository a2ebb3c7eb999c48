// What one episode is to be: the job, the tree, the policy, the executor, and who watches.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "workcell/alloc/availability_policy.hpp"
#include "workcell/alloc/solver.hpp"
#include "workcell/bt/tree_document.hpp"
#include "workcell/exec/registry.hpp"
#include "workcell/job/job.hpp"

namespace workcell::episode {

/// Everything one episode needs.
struct RunSpec {
  const job::Job* job = nullptr;
  /// The tree to run; when absent, the job's tree.xml or, without one, the standard tree.
  std::optional<bt::TreeDocument> tree;
  /// The availability policy, resolved when it is set (an unknown name throws there).
  alloc::PolicyChoice policy;
  alloc::SolverChoice solver = alloc::SolverChoice::kAuto;
  /// A registered executor ("nominal", "physics", ...), or "auto": the first registered one that suits
  /// the job (physics for a job with a physics workcell), else nominal.
  std::string executor = "auto";
  std::uint64_t seed = 0;
  /// Simulated seconds after which the episode fails; 0: defaultTimeLimit(job), ten times the sum of
  /// the tasks' longest nominal durations, plus a minute.
  double time_limit = 0;
  std::optional<exec::RecorderSpec> recorder;
  /// Called with the simulated time each time it advances (progress display; it must not change anything).
  std::function<void(double)> on_advance;
  /// When it becomes true, the episode stops at its next step and run() throws Interrupted.
  const std::atomic<bool>* cancel = nullptr;
  /// More observers, owned by the caller (a benchmark's probe, say). They start before the recorder and
  /// end after it, in the reverse order of their start.
  std::vector<exec::EpisodeObserver*> observers;
  /// Wraps the executor before the episode starts (`workcell serve`: its pace, and a person at a
  /// browser). The recorder renders the executor the registry made, not the wrapper.
  std::function<std::unique_ptr<exec::Executor>(std::unique_ptr<exec::Executor>)> wrap;
};

/// The time limit of an episode whose spec gives none: ten times the job's longest way through at
/// nominal durations (each task on its slowest worker), plus a minute.
double defaultTimeLimit(const job::Job& job);

}  // namespace workcell::episode
