#include "workcell/report/sweep_folder.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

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

}  // namespace workcell::report
