#include <cstdint>
#include "yaml_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <sstream>

namespace workcell::job {

namespace {

// true when s is well-formed UTF-8 (no overlong forms, no surrogates, nothing above U+10FFFF)
bool validUtf8(const std::string& s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    int n = 0;
    std::uint32_t cp = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xE0) == 0xC0) {
      n = 1;
      cp = c & 0x1F;
    } else if ((c & 0xF0) == 0xE0) {
      n = 2;
      cp = c & 0x0F;
    } else if ((c & 0xF8) == 0xF0) {
      n = 3;
      cp = c & 0x07;
    } else {
      return false;
    }
    for (int k = 1; k <= n; ++k) {
      if (i + static_cast<std::size_t>(k) >= s.size()) return false;
      const auto d = static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]);
      if ((d & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (d & 0x3F);
    }
    static constexpr std::uint32_t kMin[] = {0, 0x80, 0x800, 0x10000};
    if (cp < kMin[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
    i += static_cast<std::size_t>(n) + 1;
  }
  return true;
}

}  // namespace

Source Source::at(const std::string& key) const {
  Source s;
  s.path = path.empty() ? key : path + "." + key;
  const auto it = key_lines.find(key);
  s.line = it == key_lines.end() ? line : it->second;
  return s;
}

void failAt(const std::filesystem::path& file, const Source& at, const std::string& what) {
  throw JobError(file.string() + ":" + std::to_string(at.line) + ": " + (at.path.empty() ? "" : at.path + ": ") + what);
}

namespace {

// levenshtein distance with adjacent transpositions counted as one edit
std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string formatNumber(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace

std::optional<std::string> nearestName(std::string_view word, const std::vector<std::string>& candidates) {
  // close enough to be a typo: a third of the word's letters at most, and at least one
  const std::size_t limit = std::max<std::size_t>(1, std::min<std::size_t>(3, word.size() / 3));
  std::optional<std::string> best;
  std::size_t best_distance = limit + 1;
  for (const auto& c : candidates) {
    const std::size_t dist = editDistance(word, c);
    if (dist < best_distance) {
      best_distance = dist;
      best = c;
    }
  }
  return best;
}

std::string unknownName(std::string_view what, std::string_view word, const std::vector<std::string>& candidates,
                        std::string_view expected) {
  std::string out = "unknown " + std::string(what) + " '" + std::string(word) + "'";
  if (auto near = nearestName(word, candidates)) return out + "; did you mean '" + *near + "'?";
  if (!expected.empty()) return out + "; expected " + std::string(expected);
  if (candidates.empty()) return out;
  return out + "; expected one of: " + joined(candidates);
}

void Job::fail(const Source& at, const std::string& what) const { failAt(file, at, what); }

namespace detail {

int YamlReader::lineOf(const YAML::Node& n) {
  // an empty document has no mark: its problems are on the first line
  return n.IsDefined() && n.Mark().line >= 0 ? n.Mark().line + 1 : 1;
}

void YamlReader::fail(const YAML::Node& at, const std::string& path, const std::string& what) const {
  throw JobError(file_ + ":" + std::to_string(lineOf(at)) + ": " + path + ": " + what);
}

Source YamlReader::source(const YAML::Node& map, const std::string& path) const {
  Source s;
  s.line = lineOf(map);
  s.path = path;
  if (map.IsMap()) {
    for (const auto& kv : map) s.key_lines[kv.first.Scalar()] = lineOf(kv.first);
  }
  return s;
}

void YamlReader::checkStructure(const YAML::Node& n, const std::string& path) const {
  std::size_t visited = 0;
  checkStructure(n, path, 0, visited);
}

void YamlReader::checkStructure(const YAML::Node& n, const std::string& path, int depth, std::size_t& visited) const {
  if (++visited > kMaxNodes) {
    fail(n, path.empty() ? "(top)" : path,
         "the file expands to more than " + std::to_string(kMaxNodes) +
             " YAML nodes (aliases repeat what they name); expected a job written out plainly");
  }
  if (depth > kMaxDepth) {
    fail(n, path.empty() ? "(top)" : path, "nested more than " + std::to_string(kMaxDepth) + " levels deep");
  }
  if (n.IsScalar()) {
    if (!validUtf8(n.Scalar())) fail(n, path.empty() ? "(top)" : path, "the text is not valid UTF-8");
    return;
  }
  if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) {
      checkStructure(n[i], path + "[" + std::to_string(i) + "]", depth + 1, visited);
    }
    return;
  }
  if (!n.IsMap()) return;
  // yaml-cpp keeps the first of two equal keys silently: a second one is always a mistake
  std::map<std::string, int> seen;
  for (const auto& kv : n) {
    if (!kv.first.IsScalar()) {
      fail(kv.first, path.empty() ? "(key)" : path, "a key must be a plain name, found a list or a map");
    }
    const std::string key = kv.first.Scalar();
    if (!validUtf8(key)) fail(kv.first, path.empty() ? "(key)" : path, "the key is not valid UTF-8");
    const std::string sub = path.empty() ? key : path + "." + key;
    const int line = lineOf(kv.first);
    if (auto [it, fresh] = seen.emplace(key, line); !fresh) {
      fail(kv.first, sub, "duplicate key; it is already set at line " + std::to_string(it->second) +
                              ", expected each key once");
    }
    checkStructure(kv.second, sub, depth + 1, visited);
  }
}

void YamlReader::onlyKeys(const YAML::Node& n, const std::string& path, const std::set<std::string>& keys) const {
  const std::vector<std::string> list(keys.begin(), keys.end());
  for (const auto& kv : n) {
    const std::string k = kv.first.Scalar();
    if (keys.count(k) != 0) continue;
    std::string what = "unknown key; expected one of: " + joined(list);
    if (auto near = nearestName(k, list)) what += "; did you mean '" + *near + "'?";
    fail(kv.first, path.empty() ? k : path + "." + k, what);
  }
}

void YamlReader::expectMap(const YAML::Node& n, const std::string& path, const std::string& expected) const {
  if (!n.IsMap()) fail(n, path, "expected " + expected);
}

std::string YamlReader::text(const YAML::Node& n, const std::string& path) const {
  if (!n.IsScalar()) fail(n, path, "expected a text value");
  return n.Scalar();
}

std::string YamlReader::name(const YAML::Node& n, const std::string& path) const {
  const std::string s = text(n, path);
  if (s.empty()) fail(n, path, "empty name; expected a non-empty name");
  if (s.size() > kMaxNameLength) {
    fail(n, path, "the name is too long (" + std::to_string(s.size()) + " bytes); expected at most " +
                      std::to_string(kMaxNameLength));
  }
  for (const char c : s) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) fail(n, path, "the name holds a control character; expected printable text");
  }
  return s;
}

double YamlReader::number(const YAML::Node& n, const std::string& path) const {
  if (!n.IsScalar()) fail(n, path, "expected a number");
  const std::string& s = n.Scalar();
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  // yaml spells the non-finite numbers .nan and .inf
  std::string lower;
  for (const char c : s) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == ".nan" || lower == ".inf" || lower == "-.inf" || lower == "+.inf") {
    fail(n, path, "expected a finite number, found '" + s + "'");
  }
  if (used != s.size() || s.empty()) fail(n, path, "expected a number, found '" + s + "'");
  if (!std::isfinite(v)) fail(n, path, "expected a finite number, found '" + s + "'");
  if (std::abs(v) > kMaxMagnitude) fail(n, path, "expected a number between -1e9 and 1e9, found '" + s + "'");
  return v;
}

double YamlReader::number(const YAML::Node& n, const std::string& path, bool positive) const {
  const double v = number(n, path);
  if (v < 0 || (positive && v == 0)) {
    fail(n, path, std::string("expected a ") + (positive ? "positive" : "non-negative") + " number, found " + n.Scalar());
  }
  return v;
}

double YamlReader::inRange(const YAML::Node& n, const std::string& path, double lo, double hi,
                           const std::string& unit) const {
  const double v = number(n, path);
  if (v < lo || v > hi) {
    fail(n, path, "out of range; expected a number from " + formatNumber(lo) + " to " + formatNumber(hi) +
                      (unit.empty() ? "" : " " + unit) + ", found " + n.Scalar());
  }
  return v;
}

double YamlReader::duration(const YAML::Node& n, const std::string& path) const {
  const double v = number(n, path);
  if (v <= 0 || v > 86400) fail(n, path, "expected a duration above 0 and at most 86400 seconds, found " + n.Scalar());
  return v;
}

Vec3 YamlReader::vector(const YAML::Node& n, const std::string& path, bool two_ok, bool* had_z) const {
  constexpr double kLimit = 10;  // metres from the workcell's origin
  const std::string want = two_ok ? "2 or 3 numbers \"x y [z]\" in metres" : "3 numbers \"x y z\" in metres";
  std::vector<double> values;
  if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) values.push_back(number(n[i], path + "[" + std::to_string(i) + "]"));
  } else if (n.IsScalar()) {
    std::istringstream in(n.Scalar());
    std::string word;
    while (in >> word) {
      std::size_t used = 0;
      double v = 0;
      try {
        v = std::stod(word, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != word.size() || !std::isfinite(v)) fail(n, path, "expected " + want + ", found '" + n.Scalar() + "'");
      values.push_back(v);
    }
  } else {
    fail(n, path, "expected " + want);
  }
  const bool count_ok = values.size() == 3 || (two_ok && values.size() == 2);
  if (!count_ok) {
    fail(n, path, "expected " + want + ", found " + std::to_string(values.size()) + " number" +
                      (values.size() == 1 ? "" : "s"));
  }
  for (const double v : values) {
    if (std::abs(v) > kLimit) fail(n, path, "coordinate " + formatNumber(v) + " is out of range; expected metres from -10 to 10");
  }
  if (had_z != nullptr) *had_z = values.size() == 3;
  return {values[0], values[1], values.size() == 3 ? values[2] : 0.0};
}

}  // namespace detail
}  // namespace workcell::job
