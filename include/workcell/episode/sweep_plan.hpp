// What a sweep is, as data a library user can build, compare and continue: the canonical text of its
// settings (its identity), the split into shards, and the episodes still to run after an interruption.
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "workcell/episode/sweep.hpp"
#include "workcell/job/job.hpp"

namespace workcell::episode {

/// The settings that make a sweep what it is, each as canonical text ("policies" -> "none,wait", ...).
/// Two runs with equal settings compute the same rows; a resume and a merge check them.
using SweepSettings = std::map<std::string, std::string>;

/// One episode of a sweep by name: (job name, policy, seed).
using SweepEpisode = std::tuple<std::string, std::string, std::uint64_t>;

/// The items of a comma-separated list, in order; a trailing comma gives a last, empty item, so that the
/// check of the list can name it.
std::vector<std::string> splitList(const std::string& text);

/// The items joined with commas, as splitList reads them back.
std::string joinList(const std::vector<std::string>& items);

/// Ascending seeds as parseSeedList reads them back, runs written as ranges: "1-200,250".
std::string seedListText(const std::vector<std::uint64_t>& seeds);

/// --shard I/N with 1 <= I <= N <= 100000, as {I - 1, N} (SweepSpec's 0-based shard_index, shard_count).
/// Throws std::invalid_argument naming --shard.
std::pair<int, int> parseShard(const std::string& text);

/// A 64-bit FNV-1a of the job's job.yaml and tree.xml, as 16 hex digits: an edited job is another sweep.
std::string jobFilesHash(const job::Job& job);

/// The names of the spec's jobs, in the order given.
std::vector<std::string> sweepJobNames(const SweepSpec& spec);

/// The identity of a sweep: the jobs (their folders, names and file hashes), the workcell version, the
/// policies, seeds, executor and solver as given (auto stays auto), and the time limit. With with_shard,
/// also "shard" ("I/N"): a batch shard's folder holds only its share, whereas under MPI the ranks write
/// one output of the whole sweep.
SweepSettings sweepSettings(const SweepSpec& spec, bool with_shard);

/// The episodes of shard `index` (0-based) of `count` of the sweep whose settings are given (its
/// job_names, policies and seeds), as sweepKeys splits them.
std::set<SweepEpisode> shardEpisodes(const SweepSettings& settings, int index, int count);

/// What one process of a sweep has left to do, and what its output already holds.
struct SweepPlan {
  std::vector<SweepKey> todo;  ///< this shard's keys that have no row in `done`, in row order
  std::vector<SweepRow> rows;  ///< the rows of `done` that belong in the output, in their order
  std::size_t total = 0;       ///< the episodes of the output
};

/// Plans a sweep given the rows an earlier run finished (a resumed journal). The output holds the
/// spec's shard, or with whole_output every shard (MPI: rank 0 writes what every rank ran).
SweepPlan planSweep(const SweepSpec& spec, const std::vector<SweepRow>& done, bool whole_output);

/// Sorts rows into the order of the sweep: job (in the order of `jobs`), policy (of `policies`), seed.
void sortSweepRows(std::vector<SweepRow>& rows, const std::vector<std::string>& jobs,
                   const std::vector<std::string>& policies);

}  // namespace workcell::episode
