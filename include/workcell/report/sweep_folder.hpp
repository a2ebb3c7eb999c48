#pragma once

#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "workcell/episode/sweep.hpp"
#include "workcell/episode/sweep_plan.hpp"
#include "workcell/report/output_folder.hpp"
#include "workcell/report/sweep_report.hpp"

namespace workcell::report {

/// The settings that make a sweep what it is (episode::sweepSettings); a resume and a merge check them.
using SweepSettings = episode::SweepSettings;

/// The seed of the paired bootstrap of every sweep's summary: fixed, so that the summary is a function
/// of the rows alone.
inline constexpr std::uint64_t kSweepBootstrapSeed = 20261213;

/// What the manifest of a sweep's folder says.
struct SweepManifest {
  SweepSettings settings;
  bool complete = false;           ///< every episode of the sweep (or its shard) is in results.jsonl
  std::vector<std::string> files;  ///< the files it names
};

/// The sweep manifest of dir; nullopt when dir holds no workcell sweep.
std::optional<SweepManifest> readSweepManifest(const std::filesystem::path& dir);

/// The journal of a sweep folder: one JSON line per finished episode, appended as each finishes.
inline constexpr const char* kJournalName = "results.jsonl";

/// The rows of a sweep folder's journal, in file order; a last line cut short by an interruption is
/// left out (and counted in *dropped when given).
std::vector<episode::SweepRow> readJournal(const std::filesystem::path& dir, std::size_t* dropped = nullptr);

/// A sweep's output folder. It is written in place, so that an interrupted sweep can be continued: its
/// manifest (state "running") and its journal results.jsonl exist from the start, one line is appended
/// (and flushed) per finished episode, and the final files are each written under a temporary name and
/// renamed in by finish(), which then marks the manifest "complete". A new sweep refuses what
/// OutputFolder refuses; with force it first removes the files an earlier workcell output's manifest
/// names; with resume it continues a sweep of the same settings (OutputRefused otherwise).
class SweepFolder {
 public:
  SweepFolder(const OutputRequest& request, SweepSettings settings, bool resume);
  ~SweepFolder();
  SweepFolder(const SweepFolder&) = delete;
  SweepFolder& operator=(const SweepFolder&) = delete;

  const std::filesystem::path& path() const { return dir_; }
  /// The settings the manifest records.
  const SweepSettings& settings() const { return settings_; }
  /// The rows an earlier, interrupted run of this sweep left in the journal (empty for a new sweep).
  const std::vector<episode::SweepRow>& previous() const { return previous_; }
  /// Appends one row to the journal and flushes it; throws WriteError.
  void append(const episode::SweepRow& row);
  /// Writes the final files (name -> content) and marks the sweep complete; throws WriteError.
  void finish(const std::map<std::string, std::string>& files);

 private:
  void writeManifest(bool complete, const std::vector<std::string>& files) const;
  std::filesystem::path dir_;
  std::string command_;
  SweepSettings settings_;
  std::vector<episode::SweepRow> previous_;
  std::vector<std::string> kept_;  // files of the run this one resumes, still named until replaced
  std::FILE* journal_ = nullptr;
};

/// The files every sweep (a single run, a shard, a merge) writes from its rows: episodes.csv,
/// timing.csv, summary.json (with the settings, less where the job folders are, and the episode count),
/// makespan.svg and paired.svg.
std::map<std::string, std::string> sweepFiles(const std::vector<episode::SweepRow>& rows,
                                              const SweepSettings& settings, const SweepSummary& summary);

/// Summarises the rows (in sweep order) with kSweepBootstrapSeed, writes the final files into the folder
/// (sweepFiles of its settings) and marks it complete; returns the summary. Throws WriteError.
SweepSummary finishSweep(SweepFolder& folder, const std::vector<episode::SweepRow>& rows,
                         const std::vector<std::string>& policies);

/// The shards of one sweep, read back from their folders for `sweep merge`.
struct MergedSweep {
  SweepSettings settings;             ///< the shards' common settings, less "shard" and "jobs"
  std::vector<std::string> policies;  ///< in the order the sweep gave them
  std::vector<episode::SweepRow> rows;  ///< every shard's rows, in sweep order
};

/// Reads the folders of the shards of one sweep and checks that they fit: each a complete shard
/// (--shard I/N) with an undamaged journal holding exactly its episodes, all of the same settings and
/// split, no shard twice and none missing. Throws std::invalid_argument naming the folder at fault.
MergedSweep readSweepShards(const std::vector<std::string>& dirs);

}  // namespace workcell::report
