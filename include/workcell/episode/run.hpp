#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <istream>
#include <memory>
#include <optional>
#include <ostream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "workcell/alloc/solver.hpp"
#include "workcell/bt/tree_document.hpp"
#include "workcell/episode/episode_context.hpp"
#include "workcell/episode/event_log.hpp"
#include "workcell/episode/executor.hpp"
#include "workcell/job/job.hpp"

namespace workcell::episode {

/// What the frames of an episode show over the scene: nothing, one or two short lines (the time and
/// the running tasks), or the time and every worker's task, one line each.
enum class OverlayMode { none, compact, full };

/// Frames of a physics episode: where, how often, how large, from which camera, with which overlay
/// (render provides the recorder).
struct RecorderSpec {
  std::filesystem::path dir;     ///< the folder the frames are written into (a fresh staging folder)
  double fps = 10;               ///< frames per simulated second
  int width = 640;
  int height = 480;
  std::string camera = "auto";  ///< auto (framed from the scene), a scene camera, or free:x,y,z:tx,ty,tz
  OverlayMode overlay = OverlayMode::compact;
  std::string video;             ///< also encode this .mp4 with ffmpeg when not empty
  /// Called on the recorder's thread with each frame's file once it is written (a live view reads it).
  std::function<void(const std::filesystem::path&)> on_frame;
};

/// A person or a program playing the human workers over JSON lines (see TextChannelExecutor).
struct HumanChannel {
  std::istream* in = nullptr;
  std::ostream* out = nullptr;
  std::string in_name = "-";   ///< for messages: the file the reports come from
  bool interactive = false;    ///< a person at a terminal: a malformed line is answered, not fatal
};

/// Everything one episode needs.
struct RunSpec {
  const job::Job* job = nullptr;
  /// The tree to run; when absent, the job's tree.xml or, without one, the standard tree.
  std::optional<bt::TreeDocument> tree;
  std::string policy = "remaining";
  alloc::SolverChoice solver = alloc::SolverChoice::kAuto;
  /// A registered executor ("nominal", "physics", ...), or "auto": the first registered one that suits
  /// the job (physics for a job with a physics workcell), else nominal.
  std::string executor = "auto";
  std::uint64_t seed = 0;
  /// Simulated seconds after which the episode fails; 0: ten times the sum of the tasks' longest
  /// nominal durations, plus a minute.
  double time_limit = 0;
  std::optional<RecorderSpec> recorder;
  std::optional<HumanChannel> human;
  /// Called with the simulated time each time it advances (progress display; it must not change anything).
  std::function<void(double)> on_advance;
  /// When it becomes true, the episode stops at its next step and run() throws Interrupted.
  const std::atomic<bool>* cancel = nullptr;
  /// More observers, owned by the caller (a benchmark's probe, say). They start before the recorder and
  /// end after it, in the reverse order of their start.
  std::vector<class EpisodeObserver*> observers;
  /// Wraps the executor before the episode starts (`workcell serve`: its pace, and a person at a
  /// browser). The recorder renders the executor the registry made, not the wrapper.
  std::function<std::unique_ptr<Executor>(std::unique_ptr<Executor>)> wrap;
};

/// A worker's share of an episode.
struct WorkerSummary {
  std::string worker;
  job::WorkerKind kind = job::WorkerKind::kRobot;
  double busy = 0;
  double idle = 0;
};

/// What one episode produced, typed from the episode to the writers in report.
struct RunResult {
  std::string job;
  std::string policy;
  std::string executor;
  std::string solver;
  std::uint64_t seed = 0;
  bool success = false;
  double makespan = 0;
  std::vector<Failure> failures;         // in the order they happened
  std::vector<TaskRecord> tasks;         // in the order they started
  std::vector<WorkerSummary> workers;    // in job order
  std::vector<GroupRecord> groups;
  int solves = 0;
  double solve_time_ms = 0;              // wall time: the only field that varies between runs
  ExecutorFigures figures;               // what the executor measured (parts placed, physics steps)
  EventLog events;
  std::vector<std::string> notes;        // what observers report ("rendered 368 frames into ...")
  /// The first failure's sentence ("" on success).
  std::string failure() const { return failures.empty() ? std::string() : failures.front().message; }
};

/// The episode was stopped from outside (RunSpec::cancel), before it ended.
class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted") {}
};

/// Watches an episode from the outside: a frame recorder, say. Errors in its set-up are thrown before
/// any simulation; errors later end the episode with the error.
class EpisodeObserver {
 public:
  virtual ~EpisodeObserver() = default;
  /// Before the first tick.
  virtual void onStart(Executor& executor) { (void)executor; }
  /// After the episode ended (success or failure); the lines it returns go to RunResult::notes.
  virtual std::vector<std::string> onEnd(Executor& executor) {
    (void)executor;
    return {};
  }
};

/// What an executor factory gets.
struct ExecutorRequest {
  const job::Job& job;
  /// The episode's seed: every random draw of the episode is a function of it (see humanNormal).
  std::uint64_t seed;
};

/// Makes executors and recorders by name, so that episode never depends on the physics or the renderer:
/// sim registers "physics", render registers the recorder.
class ExecutorRegistry {
 public:
  using Factory = std::function<std::unique_ptr<Executor>(const ExecutorRequest&)>;
  using Suits = std::function<bool(const job::Job&)>;
  using RecorderFactory = std::function<std::unique_ptr<EpisodeObserver>(Executor&, const RecorderSpec&)>;

  /// The registry of the process; it knows "nominal" from the start.
  static ExecutorRegistry& global();
  ExecutorRegistry();
  /// Adds (or replaces) an executor; suits tells whether "auto" should pick it for a job.
  void add(const std::string& name, Factory factory, Suits suits = {});
  /// Sets the recorder that RunSpec::recorder asks for.
  void setRecorder(RecorderFactory factory) { recorder_ = std::move(factory); }
  bool has(const std::string& name) const;
  /// The names, in registration order.
  std::vector<std::string> names() const;
  /// The executor "auto" stands for with this job, or name itself.
  std::string resolve(const std::string& name, const job::Job& job) const;
  /// Makes the executor; throws std::invalid_argument for an unknown name.
  std::unique_ptr<Executor> make(const std::string& name, const ExecutorRequest& request) const;
  /// Makes the recorder; throws std::invalid_argument when none is registered.
  std::unique_ptr<EpisodeObserver> makeRecorder(Executor& executor, const RecorderSpec& spec) const;

 private:
  struct Entry {
    std::string name;
    Factory factory;
    Suits suits;
  };
  std::vector<Entry> entries_;
  RecorderFactory recorder_;
};

/// The time limit of an episode whose spec gives none: ten times the job's longest way through at
/// nominal durations (each task on its slowest worker), plus a minute.
double defaultTimeLimit(const job::Job& job);

/// Runs one episode to its end: builds the executor, the observers and the tree (every input problem is
/// thrown here, before any simulation: job::JobError, bt::ParseError, std::invalid_argument), ticks the
/// tree in simulated time, and returns the result; failures during the episode are in the result.
RunResult run(const RunSpec& spec, const ExecutorRegistry& registry = ExecutorRegistry::global());

/// The standard tree of a job, built in memory: a Sequence of one RoleAllocator per group, each over
/// one PAH subtree per task; its elements cite the job file's lines.
bt::TreeDocument standardTree(const job::Job& job);

/// The tree a job runs: its tree.xml when the folder has one, else the standard tree.
bt::TreeDocument jobTree(const job::Job& job);

/// Checks that the tree and the job agree: every task of the job runs under exactly one RoleAllocator,
/// and each RoleAllocator's tasks match its children. Throws bt::ParseError at the tree's line.
void checkTreeCoversJob(const job::Job& job, const bt::TreeDocument& tree);

/// The checks of checkTreeCoversJob that need no job: each RoleAllocator's tasks match its children.
void checkRoleAllocators(const bt::TreeDocument& tree);

}  // namespace workcell::episode
