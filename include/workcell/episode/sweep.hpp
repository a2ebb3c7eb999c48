#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "workcell/alloc/solver.hpp"
#include "workcell/bt/tree_document.hpp"
#include "workcell/episode/run.hpp"
#include "workcell/job/job.hpp"

namespace workcell::episode {

/// One episode of a sweep, as episodes.csv holds it: everything but wall_ms is a function of the sweep's
/// arguments alone, so the same arguments give the same rows whatever the threads, shards or ranks.
/// How an episode of a sweep ended: success, or the kind of its first failure (kFailure when it failed
/// without one recorded). The names are "success", "failure" and those of FailureKind.
enum class RowStatus { kSuccess, kFailure, kTask, kStart, kAllocation, kTree, kStall, kTimeLimit, kExecutor };
std::string_view toString(RowStatus status);
/// The status of this name; nullopt for any other (a journal line that is not a row).
std::optional<RowStatus> rowStatusNamed(std::string_view name);
/// The status of an episode that failed first on this kind.
RowStatus rowStatusOf(FailureKind kind);

struct SweepRow {
  std::string job;     ///< the job's name (job: in job.yaml)
  std::string policy;  ///< none, binary, remaining, wait, greedy
  std::uint64_t seed = 0;
  std::string executor;  ///< nominal or physics (auto resolved)
  std::string solver;    ///< auto, glpk or lsap
  RowStatus status = RowStatus::kSuccess;
  double makespan = 0;   ///< seconds of simulated time
  double optimum = 0;    ///< the job's offline optimum at nominal durations (NaN: none could be found)
  /// Idle seconds of each worker of the job (makespan minus busy time), in job order.
  std::vector<std::pair<std::string, double>> idle;
  double human_wait = 0;         ///< idle seconds of the human workers, summed
  double robot_utilisation = 0;  ///< busy seconds of the robots over (robots x makespan); 0 without robots
  int solves = 0;                ///< MILPs solved
  double wall_ms = 0;            ///< wall time of the episode; timing.csv only, never episodes.csv
};

/// The place of a row in a sweep: rows are ordered by job (in the order given), policy (in the order
/// given), then seed, whatever order they were computed in.
struct SweepKey {
  std::size_t job = 0;
  std::size_t policy = 0;
  std::uint64_t seed = 0;
  auto operator<=>(const SweepKey&) const = default;
};

/// What a sweep runs: every (job, policy, seed), or this shard's share of them.
struct SweepSpec {
  std::vector<const job::Job*> jobs;  ///< loaded and checked by the caller; names must differ
  std::vector<std::string> policies;  ///< availability policies, in the order rows and pairs use
  std::vector<std::uint64_t> seeds;   ///< ascending, no repeats
  std::string executor = "auto";      ///< resolved per job
  alloc::SolverChoice solver = alloc::SolverChoice::kAuto;
  double time_limit = 0;  ///< per episode (0: run()'s default)
  int threads = 1;        ///< episodes run at once in this process
  /// The share of the episodes this process runs: those whose place in the full, ordered list is
  /// shard_index modulo shard_count (0-based; 0 of 1 runs everything).
  int shard_index = 0;
  int shard_count = 1;
  /// When it becomes true, no new episode starts and runSweep throws Interrupted once the running
  /// ones are stopped.
  const std::atomic<bool>* cancel = nullptr;
};

/// Checks a spec before any episode: jobs with distinct names, known policies without repeats, seeds
/// ascending without repeats, an executor the registry has for each job, threads >= 1, a valid shard,
/// and each job's tree against the job. Throws std::invalid_argument (job::JobError, bt::ParseError for a
/// job's own files) naming the option or file.
void checkSweep(const SweepSpec& spec, const exec::ExecutorRegistry& registry = defaultRegistry());

/// This shard's episodes, in row order.
std::vector<SweepKey> sweepKeys(const SweepSpec& spec);

/// The row of one finished episode.
SweepRow sweepRow(const RunResult& result, double optimum);

/// Runs the episodes of `todo` (keys of sweepKeys) on spec.threads threads, each its own episode, and
/// calls on_row once per finished episode, from one thread at a time, in the order they finish. Every
/// episode's inputs are checked first (checkSweep). The first error of a worker thread stops the others
/// and is rethrown here. The episode's events are not kept: a sweep's memory does not grow with its size.
void runSweep(const SweepSpec& spec, const std::vector<SweepKey>& todo,
              const std::function<void(const SweepKey&, SweepRow)>& on_row,
              const exec::ExecutorRegistry& registry = defaultRegistry());

/// What a list of availability policies is expected to be: "expected a comma-separated list of none,
/// binary, ..." (every known policy).
std::string policyListExpected();

/// Checks that each policy is known and listed once; throws std::invalid_argument naming --policies.
void checkPolicyNames(const std::vector<std::string>& policies);

/// Seeds written as a list: "1-200", "1,5,9", "1-10,20-30"; ascending after sorting, no repeats. Throws
/// std::invalid_argument naming --seeds.
std::vector<std::uint64_t> parseSeedList(const std::string& text);

}  // namespace workcell::episode
