#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>


#include "workcell/alloc/solver.hpp"
#include "workcell/bt/tree_document.hpp"
#include "workcell/episode/episode_context.hpp"
#include "workcell/episode/event_log.hpp"
#include "workcell/episode/executor.hpp"
#include "workcell/job/job.hpp"

namespace workcell::episode {

/// How to run an episode.
struct EpisodeOptions {
  std::string policy = "remaining";  // none | binary | remaining
  alloc::SolverChoice solver = alloc::SolverChoice::kAuto;
  std::uint64_t seed = 0;
  std::string executor = "nominal";
  /// Called with the simulation time each time it advances (progress display; it must not change anything).
  std::function<void(double)> on_advance;
  /// Simulated seconds after which the episode fails (0: no limit).
  double time_limit = 0;
  /// When it becomes true, run() stops and throws Interrupted.
  const std::atomic<bool>* cancel = nullptr;
};

struct RunResult;

/// Checks a tree against a job without running it: every node type known, every task it names in the job.
/// Throws bt::ParseError with the file and line.
void checkJobTree(const job::Job& job, const bt::TreeDocument& tree);

/// One episode in three steps: the constructor builds the tree (throws bt::ParseError on a bad tree),
/// run() ticks it to its end in simulated time, result() assembles the results.
class Episode {
 public:
  /// With no executor, the one options.executor names is made (the episode library knows "nominal").
  Episode(const job::Job& job, const bt::TreeDocument& tree, const EpisodeOptions& options,
          std::unique_ptr<Executor> executor = nullptr);
  ~Episode();
  Episode(const Episode&) = delete;
  Episode& operator=(const Episode&) = delete;
  /// Ticks the tree until it succeeds or fails (a failure is recorded, never thrown).
  void run();
  /// The typed result; call once, after run().
  RunResult result();
  /// The executor the episode runs on.
  Executor& executor();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

/// The solver's name as the CLI writes it.
std::string solverName(alloc::SolverChoice choice);

}  // namespace workcell::episode
