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
#include "workcell/episode/run_spec.hpp"
#include "workcell/exec/registry.hpp"
#include "workcell/job/job.hpp"

namespace workcell::episode {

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
  exec::ExecutorFigures figures;               // what the executor measured (parts placed, physics steps)
  exec::EventLog events;
  std::vector<std::string> notes;        // what observers report ("rendered 368 frames into ...")
  /// The first failure's sentence ("" on success).
  std::string failure() const { return failures.empty() ? std::string() : failures.front().message; }
};

/// The episode was stopped from outside (RunSpec::cancel), before it ended.
class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted") {}
};

/// The registry of the process: it knows "nominal" from the start; sim adds "physics", render the recorder.
exec::ExecutorRegistry& defaultRegistry();

/// Runs one episode to its end: builds the executor, the observers and the tree (every input problem is
/// thrown here, before any simulation: job::JobError, bt::ParseError, std::invalid_argument), ticks the
/// tree in simulated time, and returns the result; failures during the episode are in the result.
RunResult run(const RunSpec& spec, const exec::ExecutorRegistry& registry = defaultRegistry());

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
