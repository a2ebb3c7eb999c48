// The typed steps of tasks: robot primitives and human skills, each checked where it is written.
#include "yaml_reader.hpp"
#include "workcell/overloaded.hpp"

namespace workcell::job {

namespace {

constexpr double kMaxForce = 1000;  // newtons: beyond any tool of the workcell

}  // namespace

std::string_view typeName(const Primitive& step) {
  return std::visit(Overloaded{[](const MovePrimitive&) { return "move"; }, [](const PickPrimitive&) { return "pick"; },
                               [](const PlacePrimitive&) { return "place"; },
                               [](const GraspPrimitive&) { return "grasp"; },
                               [](const ReleasePrimitive&) { return "release"; },
                               [](const HoldPrimitive&) { return "hold"; }, [](const PressPrimitive&) { return "press"; }},
                    step);
}

std::string_view typeName(const Skill& step) {
  return std::visit(Overloaded{[](const GotoSkill&) { return "goto"; }, [](const ReachSkill&) { return "reach"; },
                               [](const PickSkill&) { return "pick"; }, [](const PlaceSkill&) { return "place"; },
                               [](const WorkSkill&) { return "work"; }},
                    step);
}

const Source& sourceOf(const Primitive& step) {
  return std::visit([](const auto& s) -> const Source& { return s.source; }, step);
}

const Source& sourceOf(const Skill& step) {
  return std::visit([](const auto& s) -> const Source& { return s.source; }, step);
}

namespace detail {

namespace {

// what one step entry holds, with helpers that read its keys under its path
class StepEntry {
 public:
  StepEntry(const YamlReader& r, const YAML::Node& n, std::string path) : r_(r), n_(n), path_(std::move(path)) {}

  const std::string& path() const { return path_; }
  bool has(const char* key) const { return static_cast<bool>(n_[key]); }
  YAML::Node at(const char* key) const { return n_[key]; }
  std::string sub(const char* key) const { return path_ + "." + key; }
  [[noreturn]] void fail(const std::string& what) const { r_.fail(n_, path_, what); }
  [[noreturn]] void failKey(const char* key, const std::string& what) const { r_.fail(n_[key], sub(key), what); }

  // a required name, e.g. the part to pick
  std::string name(const char* key, const std::string& expected) const {
    if (!has(key)) fail("missing '" + std::string(key) + "'; expected " + expected);
    return r_.name(n_[key], sub(key));
  }
  std::optional<std::string> optionalName(const char* key) const {
    if (!has(key)) return std::nullopt;
    return r_.name(n_[key], sub(key));
  }
  double range(const char* key, double fallback, double lo, double hi, const std::string& unit) const {
    return has(key) ? r_.inRange(n_[key], sub(key), lo, hi, unit) : fallback;
  }
  double duration(const char* key, double fallback) const {
    return has(key) ? r_.duration(n_[key], sub(key)) : fallback;
  }
  std::optional<Vec3> vector(const char* key, bool two_ok, bool* had_z = nullptr) const {
    if (!has(key)) return std::nullopt;
    return r_.vector(n_[key], sub(key), two_ok, had_z);
  }
  Source source() const { return r_.source(n_, path_); }

  // exactly one of two ways to say where: a name or a position
  void eitherOr(const char* name_key, const char* position_key) const {
    const bool a = has(name_key), b = has(position_key);
    if (a && b) {
      failKey(position_key, "both '" + std::string(name_key) + "' and '" + position_key + "' are given; expected one of them");
    }
    if (!a && !b) {
      fail("missing '" + std::string(name_key) + "' or '" + position_key + "'; expected '" + name_key + ": NAME' or '" +
           position_key + ": \"x y z\"'");
    }
  }

 private:
  const YamlReader& r_;
  const YAML::Node& n_;
  std::string path_;
};

// the step's type, checked against the known ones, and its keys against what that type takes
std::string stepType(const YamlReader& r, const YAML::Node& n, const std::string& path, const char* what,
                     const std::map<std::string, std::set<std::string>>& keys) {
  if (!n.IsMap()) r.fail(n, path, "expected a map {type: ..., ...}");
  if (!n["type"]) r.fail(n, path + ".type", std::string("missing; expected the ") + what + "'s type");
  const std::string type = r.text(n["type"], path + ".type");
  std::vector<std::string> names;
  for (const auto& [k, v] : keys) names.push_back(k);
  const auto it = keys.find(type);
  if (it == keys.end()) r.fail(n["type"], path + ".type", unknownName(what, type, names));
  std::set<std::string> allowed = it->second;
  allowed.insert("type");
  r.onlyKeys(n, path, allowed);
  return type;
}

Primitive readPrimitive(const YamlReader& r, const YAML::Node& n, const std::string& path) {
  static const std::map<std::string, std::set<std::string>> kKeys = {
      {"move", {"to", "position", "height", "yaw"}},
      {"pick", {"part", "grasp_height", "yaw"}},
      {"place", {"slot", "position", "height", "yaw"}},
      {"grasp", {"part"}},
      {"release", {}},
      {"hold", {"duration"}},
      {"press", {"force", "duration"}},
  };
  const std::string type = stepType(r, n, path, "primitive", kKeys);
  const StepEntry e(r, n, path);
  const double yaw = e.range("yaw", 0, -360, 360, "degrees");
  if (type == "move") {
    MovePrimitive p;
    e.eitherOr("to", "position");
    if (e.has("height") && !e.has("to")) e.failKey("height", "a height applies to 'to: NAME' only; expected no height with a position");
    p.to = e.optionalName("to").value_or("");
    p.position = e.vector("position", false);
    p.height = e.range("height", p.height, -0.5, 2, "metres");
    p.yaw_deg = yaw;
    p.source = e.source();
    return p;
  }
  if (type == "pick") {
    PickPrimitive p;
    p.part = e.name("part", "the part to pick");
    p.grasp_height = e.range("grasp_height", p.grasp_height, -0.1, 0.1, "metres");
    p.yaw_deg = yaw;
    p.source = e.source();
    return p;
  }
  if (type == "place") {
    PlacePrimitive p;
    e.eitherOr("slot", "position");
    p.slot = e.optionalName("slot").value_or("");
    p.position = e.vector("position", false);
    p.height = e.range("height", p.height, 0, 0.5, "metres");
    p.yaw_deg = yaw;
    p.source = e.source();
    return p;
  }
  if (type == "grasp") return GraspPrimitive{e.name("part", "the part to grasp"), e.source()};
  if (type == "release") return ReleasePrimitive{e.source()};
  if (type == "hold") return HoldPrimitive{e.duration("duration", 1.0), e.source()};
  PressPrimitive p;
  p.force = e.has("force") ? r.number(n["force"], e.sub("force")) : p.force;
  if (p.force <= 0 || p.force > kMaxForce) {
    e.failKey("force", "expected a force above 0 and at most 1000 newtons, found " + n["force"].Scalar());
  }
  p.duration = e.duration("duration", 1.0);
  p.source = e.source();
  return p;
}

Skill readSkill(const YamlReader& r, const YAML::Node& n, const std::string& path) {
  static const std::map<std::string, std::set<std::string>> kKeys = {
      {"goto", {"to", "position"}},
      {"reach", {"position"}},
      {"pick", {"part"}},
      {"place", {"part", "slot", "position"}},
      {"work", {"duration"}},
  };
  const std::string type = stepType(r, n, path, "skill", kKeys);
  const StepEntry e(r, n, path);
  if (type == "goto") {
    GotoSkill s;
    e.eitherOr("to", "position");
    s.to = e.optionalName("to").value_or("");
    s.position = e.vector("position", true);
    s.source = e.source();
    return s;
  }
  if (type == "reach") {
    if (!e.has("position")) e.fail("missing 'position'; expected 'position: \"x y z\"'");
    return ReachSkill{*e.vector("position", false), e.source()};
  }
  if (type == "pick") return PickSkill{e.name("part", "the part to pick"), e.source()};
  if (type == "place") {
    PlaceSkill s;
    s.part = e.name("part", "the part to set down");
    e.eitherOr("slot", "position");
    s.slot = e.optionalName("slot").value_or("");
    bool had_z = true;
    s.position = e.vector("position", true, &had_z);
    s.on_table = s.position.has_value() && !had_z;
    s.source = e.source();
    return s;
  }
  if (!e.has("duration")) e.fail("missing 'duration'; expected the seconds of work");
  return WorkSkill{e.duration("duration", 0), e.source()};
}

template <typename Step, typename ReadOne>
std::vector<Step> readList(const YamlReader& r, const YAML::Node& list, const std::string& path, ReadOne read) {
  std::vector<Step> out;
  if (!list) return out;
  if (!list.IsSequence()) r.fail(list, path, "expected a list of {type, ...}");
  for (std::size_t k = 0; k < list.size(); ++k) out.push_back(read(r, list[k], path + "[" + std::to_string(k) + "]"));
  return out;
}

}  // namespace

std::vector<Primitive> readPrimitives(const YamlReader& r, const YAML::Node& list, const std::string& path) {
  return readList<Primitive>(r, list, path, readPrimitive);
}

std::vector<Skill> readSkills(const YamlReader& r, const YAML::Node& list, const std::string& path) {
  return readList<Skill>(r, list, path, readSkill);
}

}  // namespace detail
}  // namespace workcell::job
