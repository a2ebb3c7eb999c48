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
#include "workcell/exec/event.hpp"
#include "workcell/episode/run_spec.hpp"
#include "workcell/exec/executor.hpp"
#include "workcell/job/job.hpp"

namespace workcell::episode {

struct RunResult;

/// Checks a tree against a job without running it: every node type known, every task it names in the job.
/// Throws bt::ParseError with the file and line.
void checkJobTree(const job::Job& job, const bt::TreeDocument& tree);

/// One episode in three steps: the constructor builds the tree (throws bt::ParseError on a bad tree),
/// run() ticks it to its end in simulated time, result() assembles the results.
class Episode {
 public:
  /// Runs the tree with the spec's policy, solver, seed, time limit, progress callback and cancel flag
  /// (its job, tree, recorder, observers and wrap are run()'s business). With no executor, a nominal one
  /// is made; then the spec must name "nominal" or "auto".
  Episode(const job::Job& job, const bt::TreeDocument& tree, const RunSpec& spec,
          std::unique_ptr<exec::Executor> executor = nullptr);
  ~Episode();
  Episode(const Episode&) = delete;
  Episode& operator=(const Episode&) = delete;
  /// Ticks the tree until it succeeds or fails (a failure is recorded, never thrown).
  void run();
  /// The typed result; call once, after run().
  RunResult result();
  /// The executor the episode runs on.
  exec::Executor& executor();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

/// The solver's name as the CLI writes it.
std::string solverName(alloc::SolverChoice choice);

}  // namespace workcell::episode
