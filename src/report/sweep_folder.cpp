#include "workcell/report/sweep_folder.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "workcell/episode/sweep_plan.hpp"
#include "workcell/report/sweep_report.hpp"
#include "workcell/version.hpp"

namespace workcell::report {

namespace fs = std::filesystem;

namespace {

constexpr const char* kKind = "sweep";

std::string systemError(int err) { return std::strerror(err); }

// the name a file of the folder is written under before it is renamed in; fixed, so that a manifest can
// name it before it exists and a later run may remove what an interrupted one left
std::string temporaryName(const std::string& name) { return "." + name + ".workcell-tmp"; }

// writes content under the temporary name, then renames it over name: the file is whole or as it was
void replaceFile(const fs::path& dir, const std::string& name, std::string_view content) {
  const fs::path tmp = dir / temporaryName(name);
  try {
    writeFileChecked(tmp, content);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
  std::error_code ec;
  fs::rename(tmp, dir / name, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw WriteError("cannot write " + (dir / name).string() + ": " + ec.message());
  }
}

}  // namespace

std::optional<SweepManifest> readSweepManifest(const fs::path& dir) {
  if (!readManifest(dir)) return std::nullopt;
  std::ifstream in(dir / kManifestName);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (!j.is_object() || j.value("kind", "") != kKind || !j.contains("sweep") || !j["sweep"].is_object()) {
    return std::nullopt;
  }
  SweepManifest m;
  for (const auto& [key, value] : j["sweep"].items()) {
    if (!value.is_string()) return std::nullopt;
    m.settings[key] = value.get<std::string>();
  }
  m.complete = j.value("state", "") == "complete";
  m.files = readManifest(dir)->files;
  return m;
}

std::vector<episode::SweepRow> readJournal(const fs::path& dir, std::size_t* dropped) {
  std::vector<episode::SweepRow> rows;
  std::ifstream in(dir / kJournalName, std::ios::binary);
  std::string line;
  std::size_t bad = 0;
  while (std::getline(in, line)) {
    // a line without its newline was being written when the sweep stopped
    if (in.eof()) {
      ++bad;
      break;
    }
    if (auto row = parseRowJsonLine(line))
      rows.push_back(std::move(*row));
    else
      ++bad;
  }
  if (dropped != nullptr) *dropped = bad;
  return rows;
}

SweepFolder::SweepFolder(const OutputRequest& request, SweepSettings settings, bool resume)
    : command_(request.command), settings_(std::move(settings)) {
  dir_ = checkOutputDestination(request, resume);
  // built in steps: GCC 12 warns falsely (-Wrestrict) on "'" + s + "'"
  std::string shown = "'";
  shown += request.dir.string();
  shown += '\'';
  std::error_code ec;
  const bool exists = fs::is_directory(dir_, ec);
  const auto earlier = exists ? readManifest(dir_) : std::nullopt;
  std::string tail;  // what is left of an interrupted journal, to be cut off
  if (resume) {
    if (!earlier) {
      throw OutputRefused(request.option + " " + shown + ": holds no sweep to resume; run the sweep without --resume");
    }
    const auto sweep = readSweepManifest(dir_);
    if (!sweep)
      throw OutputRefused(request.option + " " + shown +
                          ": holds a workcell output that is not a sweep; nothing to resume");
    for (const auto& [key, value] : settings_) {
      auto it = sweep->settings.find(key);
      const std::string was = it == sweep->settings.end() ? "(none)" : it->second;
      if (was != value) {
        throw OutputRefused(request.option + " " + shown + ": was a sweep with " + key + " " + was + ", not " + value +
                            "; --resume continues the same sweep");
      }
    }
    if (sweep->settings.size() != settings_.size()) {
      throw OutputRefused(request.option + " " + shown +
                          ": was a sweep of other settings; --resume continues the same sweep");
    }
    previous_ = readJournal(dir_);
    // the earlier run's files stay named in the manifest until this run replaces them
    kept_ = earlier->files;
  } else if (earlier) {
    // forced (checkOutputDestination refused it otherwise): the earlier output's own files go now,
    // since a sweep is written in place so that it can be resumed
    for (const auto& f : earlier->files) fs::remove(dir_ / f, ec);
    fs::remove(dir_ / kManifestName, ec);
  }
  if (!exists) {
    fs::create_directories(dir_, ec);
    if (ec) throw OutputRefused(request.option + " " + shown + ": cannot create the folder: " + ec.message());
  }
  // the journal is rewritten from its whole lines, so a line cut short is not continued; it is written
  // beside and renamed over, so a failure here loses none of it
  std::vector<std::string> names = kept_;
  names.push_back(kJournalName);
  names.push_back(temporaryName(kJournalName));
  writeManifest(false, names);
  std::string whole;
  for (const auto& row : previous_) whole += rowJsonLine(row);
  replaceFile(dir_, kJournalName, whole);
  const fs::path journal = dir_ / kJournalName;
  journal_ = std::fopen(journal.c_str(), "ab");
  if (journal_ == nullptr) throw WriteError("cannot open " + journal.string() + ": " + systemError(errno));
}

SweepFolder::~SweepFolder() {
  if (journal_ != nullptr) std::fclose(journal_);
}

void SweepFolder::append(const episode::SweepRow& row) {
  const std::string line = rowJsonLine(row);
  if (std::fwrite(line.data(), 1, line.size(), journal_) != line.size() || std::fflush(journal_) != 0) {
    throw WriteError("cannot write " + (dir_ / kJournalName).string() + ": " + systemError(errno));
  }
}

void SweepFolder::writeManifest(bool complete, const std::vector<std::string>& files) const {
  nlohmann::ordered_json m;
  m["tool"] = "workcell";
  m["kind"] = kKind;
  m["workcell_version"] = kVersion;
  m["schema_version"] = kSchemaVersion;
  m["command"] = command_;
  m["state"] = complete ? "complete" : "running";
  nlohmann::ordered_json s = nlohmann::ordered_json::object();
  for (const auto& [k, v] : settings_) s[k] = v;
  m["sweep"] = s;
  std::set<std::string> sorted(files.begin(), files.end());
  // a kill between writing the manifest and renaming it in leaves its temporary file: named too
  sorted.insert(temporaryName(std::string(kManifestName)));
  m["files"] = std::vector<std::string>(sorted.begin(), sorted.end());
  replaceFile(dir_, std::string(kManifestName), m.dump(2) + "\n");
}

void SweepFolder::finish(const std::map<std::string, std::string>& files) {
  if (journal_ != nullptr) {
    const int closed = std::fclose(journal_);
    journal_ = nullptr;
    if (closed != 0) throw WriteError("cannot write " + (dir_ / kJournalName).string() + ": " + systemError(errno));
  }
  // the manifest names every file before it is written, so a run stopped in between leaves a folder
  // that can still be resumed or replaced
  std::vector<std::string> all = kept_;
  std::vector<std::string> names{kJournalName};
  all.push_back(kJournalName);
  for (const auto& [name, content] : files) {
    all.push_back(name);
    all.push_back(temporaryName(name));
    names.push_back(name);
  }
  writeManifest(false, all);
  // each file is whole or as it was: written beside its name, then renamed over it
  for (const auto& [name, content] : files) replaceFile(dir_, name, content);
  writeManifest(true, names);
}

std::map<std::string, std::string> sweepFiles(const std::vector<episode::SweepRow>& rows,
                                              const SweepSettings& settings, const SweepSummary& summary) {
  std::vector<SummaryField> extra;
  // the settings, but not where the job folders are: the same sweep elsewhere gives the same summary
  for (const auto& [k, v] : settings) {
    if (k != "jobs") extra.push_back({"sweep_" + k, v});
  }
  extra.push_back({"episodes", static_cast<std::uint64_t>(rows.size())});
  return {{"episodes.csv", episodesCsv(rows)},
          {"timing.csv", timingCsv(rows)},
          {"summary.json", sweepSummaryJson(summary, extra)},
          {"makespan.svg", makespanSvg(summary)},
          {"paired.svg", pairedSvg(summary)}};
}

SweepSummary finishSweep(SweepFolder& folder, const std::vector<episode::SweepRow>& rows,
                         const std::vector<std::string>& policies) {
  SweepSummary summary = summariseSweep(rows, policies, kSweepBootstrapSeed);
  folder.finish(sweepFiles(rows, folder.settings(), summary));
  return summary;
}

namespace {

// the shard a merged folder is, and its settings without what may differ between the shards
struct ShardPart {
  std::string shard_text;  // "I/N" as the manifest gives it
  int index = 0;           // 0-based
  int count = 1;
  SweepSettings settings;  // less "shard" and "jobs"
};

// the manifest of a shard's folder: a complete shard of a sweep
ShardPart readShardManifest(const std::string& d) {
  const auto m = readSweepManifest(d);
  if (!m) throw std::invalid_argument("sweep merge: '" + d + "' holds no workcell sweep (no sweep manifest)");
  if (!m->complete) throw std::invalid_argument("sweep merge: '" + d + "' is not complete; finish it with --resume first");
  ShardPart part;
  part.settings = m->settings;
  auto shard = part.settings.find("shard");
  if (shard == part.settings.end())
    throw std::invalid_argument("sweep merge: '" + d + "' is a whole sweep, not a shard (--shard I/N)");
  part.shard_text = shard->second;
  std::tie(part.index, part.count) = episode::parseShard(part.shard_text);
  part.settings.erase(shard);
  // where the job folders were does not matter (shards run on other machines); what they held does
  part.settings.erase("jobs");
  return part;
}

// a later shard has the split and the settings of the first
void checkSameSweep(const std::string& d, const ShardPart& part, const SweepSettings& common, int count) {
  if (part.count != count)
    throw std::invalid_argument("sweep merge: '" + d + "' is shard " + part.shard_text + ", of another split");
  for (const auto& [key, value] : common) {
    auto it = part.settings.find(key);
    if (it == part.settings.end() || it->second != value) {
      throw std::invalid_argument("sweep merge: '" + d + "' is a shard of another sweep: its " + key + " is " +
                                  (it == part.settings.end() ? std::string("(none)") : it->second) + ", not " + value);
    }
  }
  if (part.settings.size() != common.size())
    throw std::invalid_argument("sweep merge: '" + d + "' is a shard of another sweep");
}

// the shard's rows, which must be exactly its episodes: none missing, none twice, none of another shard
std::vector<episode::SweepRow> readShardRows(const std::string& d, const ShardPart& part) {
  std::size_t dropped = 0;
  auto rows = readJournal(d, &dropped);
  if (dropped > 0) throw std::invalid_argument("sweep merge: '" + d + "' has a damaged results.jsonl");
  const std::set<episode::SweepEpisode> expected = episode::shardEpisodes(part.settings, part.index, part.count);
  std::set<episode::SweepEpisode> seen;
  for (const auto& r : rows) {
    const auto key = std::make_tuple(r.job, r.policy, r.seed);
    if (expected.count(key) == 0 || !seen.insert(key).second) {
      throw std::invalid_argument("sweep merge: '" + d + "' holds an episode that is not its shard's, or one twice (" +
                                  r.job + ", " + r.policy + ", seed " + std::to_string(r.seed) + ")");
    }
  }
  if (seen.size() != expected.size()) {
    throw std::invalid_argument("sweep merge: '" + d + "' holds " + std::to_string(seen.size()) + " of its shard's " +
                                std::to_string(expected.size()) + " episodes");
  }
  return rows;
}

}  // namespace

MergedSweep readSweepShards(const std::vector<std::string>& dirs) {
  if (dirs.empty()) throw std::invalid_argument("sweep merge: expected the output folders of the shards");
  MergedSweep merged;
  std::set<int> shards;
  int count = 0;
  for (const auto& d : dirs) {
    const ShardPart part = readShardManifest(d);
    if (count == 0) {
      merged.settings = part.settings;
      count = part.count;
    } else {
      checkSameSweep(d, part, merged.settings, count);
    }
    if (!shards.insert(part.index).second)
      throw std::invalid_argument("sweep merge: shard " + part.shard_text + " is given twice");
    const auto rows = readShardRows(d, part);
    merged.rows.insert(merged.rows.end(), rows.begin(), rows.end());
  }
  if (static_cast<int>(shards.size()) != count) {
    std::string missing;
    for (int i = 0; i < count; ++i) {
      if (shards.count(i) == 0) missing += (missing.empty() ? "" : ", ") + std::to_string(i + 1) + "/" + std::to_string(count);
    }
    throw std::invalid_argument("sweep merge: shard(s) " + missing + " missing");
  }
  merged.policies = episode::splitList(merged.settings["policies"]);
  // jobs in the order the sweep gave them
  episode::sortSweepRows(merged.rows, episode::splitList(merged.settings["job_names"]), merged.policies);
  return merged;
}

}  // namespace workcell::report
