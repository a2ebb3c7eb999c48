#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "workcell/alloc/solver.hpp"
#include "workcell/bt/tree_document.hpp"
#include "workcell/episode/episode_context.hpp"
#include "workcell/episode/event_log.hpp"
#include "workcell/episode/executor.hpp"
#include "workcell/job/job.hpp"
#include "workcell/report/gantt.hpp"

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

/// What an episode produced.
struct EpisodeResult {
  bool success = false;
  std::string failure;  // why it failed, as a sentence
  double makespan = 0;
  EventLog events;
  nlohmann::ordered_json summary;  // summary.json
  report::GanttPanel gantt;
};

/// The job's tree: its tree.xml, or the standard tree when the folder has none. Throws bt::ParseError.
bt::TreeDocument loadJobTree(const job::Job& job);

/// Checks a tree against a job without running it: every node type known, every task it names in the job.
/// Throws bt::ParseError with the file and line.
void checkJobTree(const job::Job& job, const bt::TreeDocument& tree);

/// One episode in three steps: the constructor builds the tree (throws bt::ParseError on a bad tree),
/// run() ticks it to its end in simulated time, finish() assembles the results.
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
  /// The events, summary and Gantt panel; call once, after run().
  EpisodeResult finish();
  /// The typed result; call once, after run() (instead of finish()).
  RunResult result();
  /// The executor the episode runs on.
  Executor& executor();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

/// Runs one episode of the job's tree to its end (success, or a reported failure).
EpisodeResult runEpisode(const job::Job& job, const bt::TreeDocument& tree, const EpisodeOptions& options,
                         std::unique_ptr<Executor> executor = nullptr);

/// The solver's name as the CLI writes it.
std::string solverName(alloc::SolverChoice choice);

}  // namespace workcell::episode
