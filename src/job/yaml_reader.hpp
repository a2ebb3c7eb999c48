#pragma once

// Reading job.yaml: typed values with the file, line and key path in every message (private to job).
#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <vector>

#include "workcell/job/job.hpp"

namespace workcell::job::detail {

/// The largest magnitude any number of a job file may have.
inline constexpr double kMaxMagnitude = 1e9;

/// Reads values of one job file, failing with "FILE:LINE: PATH: what".
class YamlReader {
 public:
  /// file names the job file in every message.
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  /// The job file's name.
  const std::string& file() const { return file_; }
  /// 1-based line of a node, 0 when the node is not in the file.
  static int lineOf(const YAML::Node& n);
  /// Throws JobError at the node's line.
  [[noreturn]] void fail(const YAML::Node& at, const std::string& path, const std::string& what) const;
  /// The source of a map entry: its line, path and the line of each key.
  Source source(const YAML::Node& map, const std::string& path) const;

  /// Fails on a map key that is not a scalar, or written twice, anywhere under n.
  void checkStructure(const YAML::Node& n, const std::string& path) const;
  /// The most YAML nodes a job may expand to (aliases count every time they are used), and the deepest
  /// nesting: a small file cannot make the reader work for ever.
  static constexpr std::size_t kMaxNodes = 200000;
  static constexpr int kMaxDepth = 64;
  /// The longest name a job may give (bytes).
  static constexpr std::size_t kMaxNameLength = 200;
  /// Fails on a key outside keys, suggesting the nearest one.
  void onlyKeys(const YAML::Node& n, const std::string& path, const std::set<std::string>& keys) const;
  /// Fails when n is not a map.
  void expectMap(const YAML::Node& n, const std::string& path, const std::string& expected) const;

  /// A scalar as text.
  std::string text(const YAML::Node& n, const std::string& path) const;
  /// A name: non-empty text without control characters.
  std::string name(const YAML::Node& n, const std::string& path) const;
  /// A finite number of magnitude at most kMaxMagnitude.
  double number(const YAML::Node& n, const std::string& path) const;
  /// A number > 0 (positive) or >= 0.
  double number(const YAML::Node& n, const std::string& path, bool positive) const;
  /// A number in [lo, hi]; unit (may be empty) is said in the message.
  double inRange(const YAML::Node& n, const std::string& path, double lo, double hi, const std::string& unit) const;
  /// A duration in seconds: > 0 and at most a day.
  double duration(const YAML::Node& n, const std::string& path) const;
  /// Coordinates in metres: "x y z" text or a list [x, y, z], each within +-limit; with two_ok, "x y"
  /// is also accepted and z is 0 (had_z tells which was written).
  Vec3 vector(const YAML::Node& n, const std::string& path, bool two_ok, bool* had_z = nullptr) const;

 private:
  void checkStructure(const YAML::Node& n, const std::string& path, int depth, std::size_t& visited) const;
  std::string file_;
};

/// The robot primitives of a task (path "tasks.NAME.primitives").
std::vector<Primitive> readPrimitives(const YamlReader& r, const YAML::Node& list, const std::string& path);
/// The human skills of a task (path "tasks.NAME.skills").
std::vector<Skill> readSkills(const YamlReader& r, const YAML::Node& list, const std::string& path);

}  // namespace workcell::job::detail
