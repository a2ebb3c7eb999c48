#pragma once

#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "workcell/episode/sweep.hpp"
#include "workcell/report/output_folder.hpp"

namespace workcell::report {

/// The settings that make a sweep what it is, each as canonical text ("policies" -> "none,wait", ...).
/// Two runs with equal settings compute the same rows; a resume and a merge check them.
using SweepSettings = std::map<std::string, std::string>;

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

}  // namespace workcell::report
