#include "workcell/report/output_folder.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "workcell/version.hpp"

namespace workcell::report {

namespace fs = std::filesystem;

namespace {

// built in steps: GCC 12 warns falsely (-Wrestrict) on "'" + s + "'"
std::string quoted(const fs::path& p) {
  std::string s = "'";
  s += p.string();
  s += '\'';
  return s;
}

// the absolute, normalised form of p, with symbolic links of the existing part resolved
fs::path resolved(const fs::path& p) {
  std::error_code ec;
  fs::path r = fs::weakly_canonical(fs::absolute(p), ec);
  if (ec) r = fs::absolute(p).lexically_normal();
  // no trailing separator: "out/" and "out" are one folder
  if (!r.has_filename() && r.has_parent_path() && r != r.root_path()) r = r.parent_path();
  return r;
}

// true when a is b or a folder above b
bool holds(const fs::path& a, const fs::path& b) {
  auto ai = a.begin(), bi = b.begin();
  for (; ai != a.end(); ++ai, ++bi) {
    if (bi == b.end() || *ai != *bi) return false;
  }
  return true;
}

// a process-wide counter, so two outputs of one process never share a staging name
int nextSerial() {
  static std::atomic<int> serial{0};
  return ++serial;
}

}  // namespace

void writeFileChecked(const fs::path& file, std::string_view content) {
  std::FILE* f = std::fopen(file.c_str(), "wb");
  if (f == nullptr) throw WriteError("cannot create " + file.string() + ": " + std::strerror(errno));
  const bool written = content.empty() || std::fwrite(content.data(), 1, content.size(), f) == content.size();
  int err = written ? 0 : errno;
  if (std::fflush(f) != 0 && err == 0) err = errno;
  if (std::fclose(f) != 0 && err == 0) err = errno;
  if (!written && err == 0) err = EIO;
  if (err != 0) throw WriteError("cannot write " + file.string() + ": " + std::strerror(err));
}

void replaceFileChecked(const fs::path& file, std::string_view content) {
  // built by appending: GCC 12 warns (-Wrestrict, wrongly) on "." + string here
  std::string name(1, '.');
  name += file.filename().string();
  name += ".workcell-";
  name += std::to_string(::getpid());
  const fs::path tmp = file.parent_path() / name;
  std::error_code ec;
  try {
    writeFileChecked(tmp, content);
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
  fs::rename(tmp, file, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw WriteError("cannot write " + file.string() + ": " + ec.message());
  }
}

std::optional<Manifest> readManifest(const fs::path& dir) {
  std::ifstream in(dir / kManifestName);
  if (!in) return std::nullopt;
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (!j.is_object() || j.value("tool", "") != "workcell" || !j.contains("files") || !j["files"].is_array()) {
    return std::nullopt;
  }
  Manifest m;
  m.workcell_version = j.value("workcell_version", "");
  m.schema_version = j.value("schema_version", 0);
  m.command = j.value("command", "");
  for (const auto& f : j["files"]) {
    if (!f.is_string()) return std::nullopt;
    const fs::path name = f.get<std::string>();
    // a manifest names files inside its folder only
    if (name.empty() || name.is_absolute() || name.lexically_normal() != name || *name.begin() == "..") {
      return std::nullopt;
    }
    m.files.push_back(name.string());
  }
  return m;
}

fs::path checkOutputDestination(const OutputRequest& request, bool earlier_output_ok) {
  const std::string& opt = request.option;
  if (request.dir.empty()) throw OutputRefused(opt + ": expected a folder name, found ''");
  const fs::path dir = resolved(request.dir);
  const fs::path shown = request.dir;
  auto refuse = [&](const std::string& why) { throw OutputRefused(opt + " " + quoted(shown) + ": " + why); };

  // folders that hold what a user cares about are never an output
  if (dir == dir.root_path()) refuse("refusing to write over the root folder; choose a new folder");
  std::error_code ec;
  const fs::path cwd = resolved(fs::current_path(ec));
  if (!ec && holds(dir, cwd)) refuse("refusing to replace the current folder or one above it; choose a new folder");
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0' && holds(dir, resolved(home))) {
    refuse("refusing to replace the home folder or one above it; choose a new folder");
  }
  for (const auto& p : request.protected_paths) {
    if (holds(dir, resolved(p))) refuse("refusing to write over " + quoted(p) + ", an input of this run");
  }
  // "out/" names the same entry as "out": a link there is a link, whatever the trailing separator
  fs::path named = request.dir;
  while (named.has_parent_path() && !named.has_filename() && named != named.root_path()) named = named.parent_path();
  const fs::file_status st = fs::symlink_status(named, ec);
  if (fs::is_symlink(st)) refuse("is a symbolic link; choose a real folder");
  // an output inside an earlier output would be a file that output did not write
  for (fs::path up = dir.parent_path(); !up.empty(); up = up.parent_path()) {
    if (readManifest(up)) refuse("is inside " + quoted(up) + ", an earlier workcell output; choose a folder outside it");
    if (up == up.parent_path()) break;
  }
  if (fs::exists(st) && !fs::is_directory(st)) refuse("exists and is not a folder; choose a new folder");
  if (fs::is_directory(st)) {
    const auto manifest = readManifest(dir);
    const bool empty = fs::is_empty(dir, ec);
    if (!manifest && !empty) {
      refuse("is not empty and was not written by workcell (it has no " + std::string(kManifestName) +
             "); choose a new folder");
    }
    if (manifest) {
      if (!request.force && !earlier_output_ok) refuse("holds an earlier workcell output; pass --force to replace it");
      // only an output made of the files its manifest names may be replaced whole
      std::set<std::string> own(manifest->files.begin(), manifest->files.end());
      own.insert(std::string(kManifestName));
      for (const auto& entry : fs::recursive_directory_iterator(dir)) {
        const std::string rel = entry.path().lexically_relative(dir).string();
        if (entry.is_symlink()) refuse("holds '" + rel + "', a symbolic link, which workcell never writes; move it away first");
        if (entry.is_directory()) continue;
        if (own.count(rel) == 0) refuse("holds '" + rel + "', which workcell did not write; move it away first");
      }
    }
  }
  return dir;
}

OutputFolder::OutputFolder(OutputRequest request) : request_(std::move(request)) {
  dir_ = checkOutputDestination(request_, false);
  const fs::path parent = dir_.parent_path();
  const fs::path shown = request_.dir;
  const std::string& opt = request_.option;
  auto refuse = [&](const std::string& why) { throw OutputRefused(opt + " " + quoted(shown) + ": " + why); };
  std::error_code ec;

  // the staging folder beside the destination, so the final rename stays on one file system
  // the folders made for it are remembered, so an output that is not committed leaves none behind
  for (fs::path p = parent; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    created_.push_back(p);
    if (p == p.parent_path()) break;
  }
  fs::create_directories(parent, ec);
  if (ec) {
    created_.clear();
    refuse("cannot create the folder " + quoted(parent) + ": " + ec.message());
  }
  staging_ = parent / ("." + dir_.filename().string() + ".workcell-" + std::to_string(::getpid()) + "-" +
                       std::to_string(nextSerial()));
  if (!fs::create_directory(staging_, ec) || ec) {
    removeCreatedFolders();
    refuse("cannot write into " + quoted(parent) + ": " + (ec ? ec.message() : std::string("it exists")));
  }
}

OutputFolder::~OutputFolder() {
  if (committed_) return;
  // the staging folder holds only what this object wrote
  std::error_code ec;
  fs::remove_all(staging_, ec);
  removeCreatedFolders();
}

void OutputFolder::removeCreatedFolders() noexcept {
  // deepest first, and only while empty: something another program put there since stays
  std::error_code ec;
  for (const auto& p : created_) {
    if (!fs::is_empty(p, ec) || ec) break;
    fs::remove(p, ec);
  }
  created_.clear();
}

void OutputFolder::write(std::string_view name, std::string_view content) const {
  writeFileChecked(staging_ / name, content);
}

void OutputFolder::commit() {
  // the manifest names every file of the staging folder: all of them are this run's
  nlohmann::ordered_json m;
  m["tool"] = "workcell";
  m["workcell_version"] = kVersion;
  m["schema_version"] = kSchemaVersion;
  m["command"] = request_.command;
  auto files = nlohmann::ordered_json::array();
  std::vector<std::string> names;
  for (const auto& entry : fs::recursive_directory_iterator(staging_)) {
    if (entry.is_regular_file()) names.push_back(entry.path().lexically_relative(staging_).string());
  }
  std::sort(names.begin(), names.end());
  for (const auto& n : names) files.push_back(n);
  m["files"] = files;
  write(kManifestName, m.dump(2) + "\n");

  std::error_code ec;
  const auto previous = fs::is_directory(dir_, ec) ? readManifest(dir_) : std::nullopt;
  if (!fs::exists(dir_, ec)) {
    if (std::rename(staging_.c_str(), dir_.c_str()) != 0) {
      throw WriteError("cannot move the output into " + dir_.string() + ": " + std::strerror(errno));
    }
    committed_ = true;
    return;
  }
  // swap in one step, so the destination always holds one whole output, then remove the old one
  if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, dir_.c_str(), RENAME_EXCHANGE) != 0) {
    const fs::path aside = staging_.string() + "-old";
    if (std::rename(dir_.c_str(), aside.c_str()) != 0 || std::rename(staging_.c_str(), dir_.c_str()) != 0) {
      throw WriteError("cannot move the output into " + dir_.string() + ": " + std::strerror(errno));
    }
    staging_ = aside;
  }
  committed_ = true;
  // staging_ now holds the previous output: remove exactly the files its manifest named
  if (previous) {
    for (const auto& f : previous->files) fs::remove(staging_ / f, ec);
  }
  fs::remove(staging_ / kManifestName, ec);
  // then its (now empty) folders, deepest first; anything left is kept
  std::vector<fs::path> folders;
  for (const auto& entry : fs::recursive_directory_iterator(staging_, ec)) {
    if (entry.is_directory()) folders.push_back(entry.path());
  }
  for (auto it = folders.rbegin(); it != folders.rend(); ++it) fs::remove(*it, ec);
  fs::remove(staging_, ec);
}

}  // namespace workcell::report
