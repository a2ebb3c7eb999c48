// Importing an MJCF arm: includes, expanded default classes, radians, prefixed names, the chain, fingers.
#include "import_mjcf.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <locale>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include <Eigen/Geometry>
#include <tinyxml2.h>

#include "mesh_assets.hpp"
#include "fragments.hpp"
#include "workcell/mujoco/mjcf_text.hpp"
#include "workcell/mujoco/schema.hpp"

namespace workcell::robot::detail {
namespace {

namespace fs = std::filesystem;
using mujoco::mjcf::num;
using mujoco::mjcf::vec3;

constexpr int kMaxIncludeDepth = 8;
constexpr double kDefaultHingeEffort = 100.0;  // N m
constexpr double kDefaultSlideEffort = 100.0;  // N
constexpr double kMjcfDefaultFingerTurnRate = 2.0;  // rad/s for hinged fingers
constexpr double kDefaultDensity = 1000.0;     // kg/m^3, MuJoCo's
constexpr const char* kPadFriction = "1.5 0.02 0.001";
constexpr const char* kPadSolref = "0.004 1";
constexpr const char* kPadSolimp = "0.95 0.99 0.001";
constexpr double kTouchMargin = 0.002;  // m around a pad

using Attrs = std::vector<std::pair<std::string, std::string>>;

// one MJCF element with where it was written; includes are already spliced in
struct Node {
  std::string tag;
  Attrs attrs;
  std::vector<Node> kids;
  std::string file;
  int line = 0;
  std::string raw;  // generated MJCF appended inside the element

  const std::string* get(const std::string& key) const {
    for (const auto& [k, v] : attrs) {
      if (k == key) return &v;
    }
    return nullptr;
  }
  std::string value(const std::string& key, const std::string& fallback = "") const {
    const std::string* v = get(key);
    return v ? *v : fallback;
  }
  void set(const std::string& key, const std::string& v) {
    for (auto& [k, old] : attrs) {
      if (k == key) {
        old = v;
        return;
      }
    }
    attrs.emplace_back(key, v);
  }
  void erase(const std::string& key) {
    attrs.erase(std::remove_if(attrs.begin(), attrs.end(), [&](const auto& a) { return a.first == key; }),
                attrs.end());
  }
  std::string where() const { return file + ":" + std::to_string(line); }
  std::string label() const {
    const std::string* n = get("name");
    return tag + (n ? " '" + *n + "'" : " (unnamed)");
  }
};

[[noreturn]] void fail(const Node& n, const std::string& what) {
  throw std::runtime_error(n.where() + ": " + n.label() + ": " + what);
}

// one finite number of an attribute (or its default), else an error at the element's file and line
double numberOf(const Node& n, const std::string& key, const std::string& fallback) {
  const std::string text = n.value(key, fallback);
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  while (end != nullptr && (*end == ' ' || *end == '\t')) ++end;
  if (end == text.c_str() || *end != '\0' || !std::isfinite(v)) {
    fail(n, key + "=\"" + text + "\" is not a finite number");
  }
  return v;
}

// one whole number of an attribute (or its default), else an error at the element's file and line
int integerOf(const Node& n, const std::string& key, const std::string& fallback) {
  const double v = numberOf(n, key, fallback);
  if (v != std::floor(v) || std::abs(v) > 1e9) fail(n, key + "=\"" + n.value(key, fallback) + "\" is not a whole number");
  return static_cast<int>(v);
}

std::vector<double> numbers(const std::string& text) {
  std::istringstream in(text);
  in.imbue(std::locale::classic());
  std::vector<double> out;
  double v = 0;
  while (in >> v) out.push_back(v);
  return out;
}

std::string numList(const std::vector<double>& v) {
  std::string out;
  for (double x : v) {
    if (!out.empty()) out += ' ';
    out += num(x);
  }
  return out;
}




std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string xmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

void write(std::ostringstream& os, const Node& n, int depth) {
  const std::string ind(static_cast<std::size_t>(depth) * 2, ' ');
  os << ind << "<" << n.tag;
  for (const auto& [k, v] : n.attrs) os << " " << k << "=\"" << xmlEscape(v) << "\"";
  if (n.kids.empty() && n.raw.empty()) {
    os << "/>\n";
    return;
  }
  os << ">\n";
  for (const Node& k : n.kids) write(os, k, depth + 1);
  os << n.raw;
  os << ind << "</" << n.tag << ">\n";
}

// the file's elements with every <include> replaced by the included file's top-level elements
Node convert(const tinyxml2::XMLElement& e, const std::string& file, int depth);

std::vector<Node> loadIncluded(const Node& include, const std::string& including_file, int depth) {
  const std::string* name = include.get("file");
  if (name == nullptr) fail(include, "<include> needs a file attribute");
  if (depth >= kMaxIncludeDepth) {
    fail(include, "includes nest deeper than " + std::to_string(kMaxIncludeDepth) + " files (a cycle?)");
  }
  fs::path path = fs::path(*name);
  if (path.is_relative()) path = fs::path(including_file).parent_path() / path;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) fail(include, "included file '" + path.string() + "' not found");
  const std::string file = path.lexically_normal().string();
  tinyxml2::XMLDocument doc;
  const std::string text = readBytes(file);
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
    throw std::runtime_error(file + ":" + std::to_string(doc.ErrorLineNum()) + ": not valid XML (" +
                             doc.ErrorStr() + ")");
  }
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (root == nullptr || std::string(root->Name()) != "mujoco") {
    throw std::runtime_error(file + ": an included file needs a <mujoco> root element");
  }
  return convert(*root, file, depth + 1).kids;
}

Node convert(const tinyxml2::XMLElement& e, const std::string& file, int depth) {
  Node n;
  n.tag = e.Name();
  n.file = file;
  n.line = e.GetLineNum();
  for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a != nullptr; a = a->Next()) {
    n.attrs.emplace_back(a->Name(), a->Value());
  }
  for (const tinyxml2::XMLElement* c = e.FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
    if (std::string(c->Name()) == "include") {
      Node inc = convert(*c, file, depth);
      for (Node& k : loadIncluded(inc, file, depth)) n.kids.push_back(std::move(k));
    } else {
      n.kids.push_back(convert(*c, file, depth));
    }
  }
  return n;
}

Node loadModel(const std::string& path) {
  std::ifstream probe(path, std::ios::binary);
  if (!probe) throw std::runtime_error("cannot read robot model '" + path + "'");
  tinyxml2::XMLDocument doc;
  const std::string text = readBytes(path);
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
    throw std::runtime_error(path + ":" + std::to_string(doc.ErrorLineNum()) + ": not valid XML (" +
                             doc.ErrorStr() + ")");
  }
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (root == nullptr || std::string(root->Name()) != "mujoco") {
    throw std::runtime_error(path + ": not a MuJoCo model (no <mujoco> root element)");
  }
  return convert(*root, path, 0);
}

bool isActuatorTag(const std::string& tag) {
  static const std::set<std::string> tags{"general", "motor", "position", "velocity", "cylinder", "muscle",
                                          "intvelocity", "adhesion", "damper"};
  return tags.count(tag) != 0;
}

// a default class: the attributes it gives each element kind, and its parent
struct DefaultClass {
  std::string parent;
  std::map<std::string, Attrs> by_tag;
};

class MjcfImporter {
 public:
  MjcfImporter(const RobotModelSpec& spec, std::string prefix, std::string models_dir)
      : spec_(spec), prefix_(std::move(prefix)), models_dir_(std::move(models_dir)), file_(spec.mjcf),
        meshes_(prefix_, spec.mjcf) {
    out_.prefix = prefix_;
    out_.source = spec.mjcf;
    out_.gripper = spec.gripper;
  }

  RobotMjcf run(const MountPose& mount) {
    root_ = loadModel(file_);
    readCompiler();
    for (const Node& k : root_.kids) {
      if (k.tag == "default") readDefault(k, "");
    }
    collectSections();
    numberJoints();
    Node base = takeBase();
    expandBody(base, inherited_class_);
    translateForThisMujoco(base, "body");
    convertAngles(base);
    checkElements(base);
    std::vector<Node*> path = findTool(base);
    classifyJoints(base, path);
    readActuators();
    readHome();
    prepareAssets(base);
    handleGeoms(base, false);
    computeMass(base);
    keepEqualitiesAndContacts(base);
    excludeWhatTheModelNeverCollides();
    emitArm();

    prefixNames(base);
    for (Node& a : assets_) prefixNames(a);
    // chain: the mount, then base .. tool, then the gripper's bodies up to its tcp
    out_.base_body = prefix_ + "mount";
    out_.chain_bodies.push_back(out_.base_body);
    for (const Node* b : path) out_.chain_bodies.push_back(b->value("name"));
    addGripper(path.back());
    // adding sites moves bodies in memory: the path is not used after this
    findPadBodies();
    addSites(base);
    out_.tcp_site = prefix_ + "tcp";
    out_.tool_body = prefix_ + tool_body_;
    out_.tool_frame_pos = {tool_frame_pos_.x(), tool_frame_pos_.y(), tool_frame_pos_.z()};

    Node mount_body;
    mount_body.tag = "body";
    mount_body.attrs = {{"name", out_.base_body},
                        {"pos", vec3(mount.pos[0], mount.pos[1], mount.pos[2])},
                        {"quat", num(std::cos(mount.yaw / 2)) + " 0 0 " + num(std::sin(mount.yaw / 2))}};
    mount_body.kids.push_back(std::move(base));
    std::ostringstream body;
    write(body, mount_body, 1);
    out_.body = body.str();
    std::ostringstream assets;
    for (const Node& a : assets_) write(assets, a, 2);
    out_.assets = assets.str();
    std::ostringstream eq;
    for (Node& e : equalities_) {
      prefixNames(e);
      write(eq, e, 1);
    }
    out_.equalities = eq.str() + gripper_equalities_;
    std::ostringstream contacts;
    for (Node& c : excludes_) {
      prefixNames(c);
      write(contacts, c, 1);
    }
    out_.contacts = contacts.str();
    out_.actuators = actuators_.str() + gripper_actuators_;
    out_.sensors = sensors_.str() + touch_sensors_.str() + gripper_sensors_;
    out_.files = meshes_.takeFiles();
    for (auto& f : other_files_) out_.files.push_back(std::move(f));
    return std::move(out_);
  }

 private:
  void warn(const std::string& line) { out_.warnings.push_back(file_ + ": " + line); }
  // a warning about one element, at its own file and line
  void warnAt(const Node& n, const std::string& line) { out_.warnings.push_back(n.where() + ": " + n.label() + ": " + line); }

  // <compiler>: the units and folders of the model
  void readCompiler() {
    static const std::set<std::string> handled{"angle", "meshdir", "texturedir", "assetdir", "eulerseq",
                                               "autolimits", "inertiafromgeom"};
    for (const Node& c : root_.kids) {
      if (c.tag != "compiler") continue;
      if (const auto* v = c.get("angle")) {
        if (*v != "degree" && *v != "radian") fail(c, "angle must be 'degree' or 'radian', not '" + *v + "'");
        degrees_ = *v == "degree";
      }
      if (const auto* v = c.get("meshdir")) meshdir_ = *v;
      if (const auto* v = c.get("texturedir")) texturedir_ = *v;
      if (const auto* v = c.get("assetdir")) assetdir_ = *v;
      if (const auto* v = c.get("autolimits")) autolimits_ = *v == "true";
      if (const auto* v = c.get("eulerseq")) {
        if (v->size() != 3 || lower(*v).find_first_not_of("xyz") != std::string::npos) {
          fail(c, "eulerseq must be three of x, y, z (either case), not '" + *v + "'");
        }
        eulerseq_ = *v;
      }
      if (const auto* v = c.get("inertiafromgeom"); v && *v != "auto") {
        warn("compiler inertiafromgeom=\"" + *v + "\" is not carried over; the scene infers inertia from geoms "
             "only for bodies without <inertial>");
      }
      for (const auto& [k, v] : c.attrs) {
        if (handled.count(k) == 0) warn("compiler attribute " + k + "=\"" + v + "\" is not carried over");
      }
    }
  }

  void readDefault(const Node& d, const std::string& parent) {
    std::string name = d.value("class", parent.empty() ? "main" : "");
    if (name.empty()) fail(d, "a nested <default> needs a class");
    if (parent.empty()) root_class_ = name;
    if (classes_.count(name) != 0 && !(parent.empty() && name == "main")) fail(d, "default class '" + name + "' twice");
    DefaultClass& c = classes_[name];
    c.parent = parent;
    for (const Node& k : d.kids) {
      if (k.tag == "default") {
        readDefault(k, name);
        continue;
      }
      Attrs& into = c.by_tag[isActuatorTag(k.tag) ? "actuator" : k.tag];
      for (const auto& [key, v] : k.attrs) {
        bool replaced = false;
        for (auto& [ok, ov] : into) {
          if (ok == key) {
            ov = v;
            replaced = true;
          }
        }
        if (!replaced) into.emplace_back(key, v);
      }
    }
  }

  // writes an element's class chain explicitly on it, nearest class first
  void expand(Node& n, const std::string& inherited) {
    const bool named = n.get("class") != nullptr;
    std::string cls = n.value("class", inherited.empty() ? root_class_ : inherited);
    n.erase("class");
    if (classes_.empty() && !named) return;
    if (classes_.count(cls) == 0) fail(n, "unknown default class '" + cls + "'");
    const std::string tag = isActuatorTag(n.tag) ? "actuator" : n.tag;
    for (std::string c = cls; !c.empty(); c = classes_.at(c).parent) {
      const auto& by_tag = classes_.at(c).by_tag;
      const auto it = by_tag.find(tag);
      if (it == by_tag.end()) continue;
      for (const auto& [k, v] : it->second) {
        if (n.get(k) == nullptr) n.attrs.emplace_back(k, v);
      }
    }
  }

  void expandBody(Node& body, const std::string& inherited) {
    const std::string cls = body.value("childclass", inherited);
    if (!cls.empty() && classes_.count(cls) == 0) fail(body, "unknown childclass '" + cls + "'");
    body.erase("childclass");
    body.erase("class");
    for (Node& k : body.kids) {
      if (k.tag == "body") {
        expandBody(k, cls);
      } else if (k.tag != "inertial" && k.tag != "freejoint") {
        expand(k, cls);
      }
    }
  }

  void collectSections() {
    std::set<std::string> dropped;
    for (Node& k : root_.kids) {
      if (k.tag == "worldbody") {
        for (Node& c : k.kids) world_.push_back(std::move(c));
      } else if (k.tag == "asset") {
        for (Node& c : k.kids) assets_.push_back(std::move(c));
      } else if (k.tag == "actuator") {
        for (Node& c : k.kids) model_actuators_.push_back(std::move(c));
      } else if (k.tag == "equality") {
        for (Node& c : k.kids) equalities_.push_back(std::move(c));
      } else if (k.tag == "tendon") {
        for (Node& c : k.kids) tendons_.push_back(std::move(c));
        dropped.insert("tendon");
      } else if (k.tag == "keyframe") {
        // the "home" key is the arm's ready pose (readHome); the others have no use here
        for (Node& c : k.kids) keys_.push_back(std::move(c));
      } else if (k.tag == "contact") {
        for (Node& c : k.kids) {
          if (c.tag == "exclude") {
            excludes_.push_back(std::move(c));
          } else {
            dropped.insert("contact " + c.tag);
          }
        }
      } else if (k.tag != "compiler" && k.tag != "default") {
        dropped.insert(k.tag);
      }
    }
    if (!dropped.empty()) {
      warn("left out: " + joinNames(std::vector<std::string>(dropped.begin(), dropped.end())) +
           " (actuators are rebuilt for the arm and its fingers)");
    }
  }

  // each joint's address in the whole model's qpos, in document order, for reading keyframes
  void numberJoints() {
    int address = 0;
    std::function<void(const Node&)> walk = [&](const Node& n) {
      for (const Node& k : n.kids) {
        if (k.tag == "freejoint" || (k.tag == "joint" && k.value("type") == "free")) {
          address += 7;
        } else if (k.tag == "joint") {
          if (k.get("name")) joint_address_[k.value("name")] = address;
          address += k.value("type") == "ball" ? 4 : 1;
        } else if (k.tag == "body") {
          walk(k);
        }
      }
    };
    Node w;
    w.kids = world_;
    walk(w);
  }

  // the arm joints' angles in the "home" keyframe
  void readHome() {
    for (const Node& key : keys_) {
      if (key.tag != "key" || key.value("name") != "home" || key.get("qpos") == nullptr) continue;
      const std::vector<double> q = numbers(key.value("qpos"));
      std::vector<double> home;
      for (const Node* j : chain_) {
        const auto it = joint_address_.find(j->value("name"));
        if (it == joint_address_.end() || it->second >= static_cast<int>(q.size())) {
          warnAt(key, "keyframe 'home' has no value for joint '" + j->value("name") + "'; not used");
          return;
        }
        const double v = q[static_cast<std::size_t>(it->second)];
        if (!std::isfinite(v)) fail(key, "qpos holds a value that is not a finite number");
        home.push_back(v);
      }
      out_.home = std::move(home);
    }
  }

  static bool hasJoint(const Node& body) {
    for (const Node& k : body.kids) {
      if (k.tag == "joint" || k.tag == "freejoint" || (k.tag == "body" && hasJoint(k))) return true;
    }
    return false;
  }

  static void bodyNames(const Node& n, std::vector<std::string>& out) {
    for (const Node& k : n.kids) {
      if (k.tag != "body") continue;
      out.push_back(k.value("name", "(unnamed)"));
      bodyNames(k, out);
    }
  }

  std::string worldBodyNames() const {
    Node w;
    w.kids = world_;
    std::vector<std::string> names;
    bodyNames(w, names);
    return joinNames(names);
  }

  // spec.base (or the first world body with joints under it); the rest of the world is left out
  Node takeBase() {
    std::optional<std::size_t> top;
    std::vector<std::size_t> route;  // child indices from the top-level body down to the base
    std::function<bool(const Node&, std::vector<std::size_t>&)> find = [&](const Node& n,
                                                                          std::vector<std::size_t>& r) {
      for (std::size_t i = 0; i < n.kids.size(); ++i) {
        if (n.kids[i].tag != "body") continue;
        r.push_back(i);
        if (n.kids[i].value("name") == spec_.base || find(n.kids[i], r)) return true;
        r.pop_back();
      }
      return false;
    };
    for (std::size_t i = 0; i < world_.size() && !top; ++i) {
      const Node& n = world_[i];
      if (n.tag != "body") continue;
      if (spec_.base.empty() ? hasJoint(n) : (n.value("name") == spec_.base || find(n, route))) top = i;
    }
    if (!top) {
      if (spec_.base.empty()) throw std::runtime_error(file_ + ": no body of the worldbody has joints (the arm)");
      throw std::runtime_error(file_ + ": no body '" + spec_.base + "' (the base); bodies: " + worldBodyNames());
    }
    for (std::size_t i = 0; i < world_.size(); ++i) {
      if (i == *top) continue;
      const Node& n = world_[i];
      if (n.tag == "light" || (n.tag == "geom" && n.value("type") == "plane")) continue;
      warn("world " + n.label() + " (line " + std::to_string(n.line) + ") is left out");
    }
    // a nested base keeps its own pose under the mount and the classes its ancestors pass down
    Node* n = &world_[*top];
    inherited_class_.clear();
    for (std::size_t idx : route) {
      inherited_class_ = n->value("childclass", inherited_class_);
      n = &n->kids[idx];
    }
    if (!route.empty()) {
      warn("body '" + spec_.base + "' is the base: its ancestors (from '" + world_[*top].value("name") +
           "') are left out and its pose is taken relative to the mount");
    }
    return std::move(*n);
  }

  // euler to quat (any eulerseq), axisangle and hinge/ball joint angles to radians
  void convertAngles(Node& n) {
    const double unit = degrees_ ? std::numbers::pi / 180.0 : 1.0;
    if (const std::string* e = n.get("euler")) {
      const std::vector<double> a = numbers(*e);
      if (a.size() != 3) fail(n, "euler needs 3 numbers");
      Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
      for (int k = 0; k < 3; ++k) {
        const char c = eulerseq_[static_cast<std::size_t>(k)];
        const char lc = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        const Eigen::Vector3d axis = lc == 'x' ? Eigen::Vector3d::UnitX()
                                               : (lc == 'y' ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ());
        const Eigen::Quaterniond r(Eigen::AngleAxisd(a[static_cast<std::size_t>(k)] * unit, axis));
        // lower case: axes that move with the frame (intrinsic); upper case: fixed axes
        q = c == lc ? q * r : r * q;
      }
      n.erase("euler");
      n.set("quat", num(q.w()) + " " + vec3(q.x(), q.y(), q.z()));
    }
    if (const std::string* aa = n.get("axisangle"); aa && degrees_) {
      std::vector<double> a = numbers(*aa);
      if (a.size() != 4) fail(n, "axisangle needs 4 numbers");
      a[3] *= unit;
      n.set("axisangle", numList(a));
    }
    if (n.tag == "joint" && degrees_) {
      const std::string type = n.value("type", "hinge");
      if (type == "hinge" || type == "ball") {
        for (const char* key : {"range", "ref", "springref"}) {
          if (const std::string* v = n.get(key)) {
            std::vector<double> a = numbers(*v);
            for (double& x : a) x *= unit;
            n.set(key, numList(a));
          }
        }
      }
    }
    for (Node& k : n.kids) convertAngles(k);
  }

  // what the scene cannot take, and lights (the scene has its own)
  void checkElements(Node& body) {
    static const std::set<std::string> known{"body", "inertial", "joint", "freejoint", "geom", "site", "camera", "light"};
    for (const Node& k : body.kids) {
      if (known.count(k.tag) == 0) fail(k, "<" + k.tag + "> in body '" + body.value("name") + "' is not supported");
      if (k.tag == "freejoint" || (k.tag == "joint" && k.value("type") == "free")) {
        fail(k, "body '" + body.value("name") + "' has a free joint; an arm must be fixed to its mount");
      }
    }
    const auto lights = std::remove_if(body.kids.begin(), body.kids.end(), [](const Node& k) { return k.tag == "light"; });
    if (lights != body.kids.end()) {
      body.kids.erase(lights, body.kids.end());
      warn("body '" + body.value("name") + "': lights left out");
    }
    // the workcell places the tool centre point site itself
    const auto tcp = std::remove_if(body.kids.begin(), body.kids.end(),
                                    [](const Node& k) { return k.tag == "site" && k.value("name") == "tcp"; });
    if (tcp != body.kids.end()) {
      body.kids.erase(tcp, body.kids.end());
      warn("body '" + body.value("name") + "': site 'tcp' left out; the workcell places its own tool centre point");
    }
    for (Node& k : body.kids) {
      if (k.tag == "body") checkElements(k);
    }
  }

  std::vector<Node*> findTool(Node& base) {
    if (spec_.tool.empty()) throw std::runtime_error(file_ + ": no tool body given (model tool:)");
    std::vector<Node*> path{&base};
    std::function<bool(Node&)> down = [&](Node& n) {
      if (n.value("name") == spec_.tool) return true;
      for (Node& k : n.kids) {
        if (k.tag != "body") continue;
        path.push_back(&k);
        if (down(k)) return true;
        path.pop_back();
      }
      return false;
    };
    // a site names the tool frame inside its body: the path then ends at the site's body
    const Node* site = nullptr;
    std::function<bool(Node&)> downToSite = [&](Node& n) {
      for (const Node& k : n.kids) {
        if (k.tag == "site" && k.value("name") == spec_.tool) {
          site = &k;
          return true;
        }
      }
      for (Node& k : n.kids) {
        if (k.tag != "body") continue;
        path.push_back(&k);
        if (downToSite(k)) return true;
        path.pop_back();
      }
      return false;
    };
    if (!down(base) && !downToSite(base)) {
      std::vector<std::string> names{base.value("name")}, sites;
      bodyNames(base, names);
      siteNames(base, sites);
      throw std::runtime_error(file_ + ": no body or site '" + spec_.tool + "' (the tool) below the base '" +
                               base.value("name") + "'; bodies: " + joinNames(names) + "; sites: " + joinNames(sites));
    }
    tool_body_ = path.back()->value("name");
    // the tcp frame in the tool body: the site's own pose, then the job's offset and turn
    Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
    if (site != nullptr) {
      std::vector<double> p = numbers(site->value("pos", "0 0 0"));
      p.resize(3, 0.0);
      tool.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
      tool.linear() = orientationOf(*site).toRotationMatrix();
    }
    tool_frame_pos_ = tool.translation();
    const Eigen::Isometry3d tcp = tool * tcpOffset(spec_);
    tcp_pos_ = tcp.translation();
    tcp_quat_ = Eigen::Quaterniond(tcp.linear());
    turned_tcp_ = !tcp.linear().isIdentity(1e-12);
    return path;
  }

  static void siteNames(const Node& n, std::vector<std::string>& out) {
    for (const Node& k : n.kids) {
      if (k.tag == "site" && k.get("name")) out.push_back(k.value("name"));
      if (k.tag == "body") siteNames(k, out);
    }
  }

  // a frame's orientation as MJCF writes it: quat, axisangle (radians by now), xyaxes or zaxis
  static Eigen::Quaterniond orientationOf(const Node& n) {
    if (const auto* q = n.get("quat")) {
      const std::vector<double> v = numbers(*q);
      if (v.size() != 4) fail(n, "quat needs 4 numbers");
      const Eigen::Quaterniond out(v[0], v[1], v[2], v[3]);
      if (!(out.norm() > 1e-9)) fail(n, "quat is zero");
      return out.normalized();
    }
    if (const auto* aa = n.get("axisangle")) {
      const std::vector<double> v = numbers(*aa);
      if (v.size() != 4) fail(n, "axisangle needs 4 numbers");
      const Eigen::Vector3d axis(v[0], v[1], v[2]);
      if (!(axis.norm() > 1e-9)) fail(n, "axisangle has a zero axis");
      return Eigen::Quaterniond(Eigen::AngleAxisd(v[3], axis.normalized()));
    }
    if (const auto* xy = n.get("xyaxes")) {
      const std::vector<double> v = numbers(*xy);
      if (v.size() != 6) fail(n, "xyaxes needs 6 numbers");
      const Eigen::Vector3d x = Eigen::Vector3d(v[0], v[1], v[2]).normalized();
      Eigen::Vector3d y(v[3], v[4], v[5]);
      y = (y - x * x.dot(y)).normalized();
      Eigen::Matrix3d r;
      r << x, y, x.cross(y);
      if (!r.allFinite()) fail(n, "xyaxes are parallel or zero");
      return Eigen::Quaterniond(r);
    }
    if (const auto* z = n.get("zaxis")) {
      const std::vector<double> v = numbers(*z);
      if (v.size() != 3) fail(n, "zaxis needs 3 numbers");
      const Eigen::Vector3d axis(v[0], v[1], v[2]);
      if (!(axis.norm() > 1e-9)) fail(n, "zaxis is zero");
      return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis);
    }
    return Eigen::Quaterniond::Identity();
  }

  // limited as newer MuJoCo decides it: explicit true/false, else a range makes it limited (autolimits,
  // on by default since MuJoCo 2.3; 2.2.2 would refuse the range without it)
  bool limitedOf(const Node& n, const char* limited_key, const char* range_key) {
    const std::string l = n.value(limited_key, "auto");
    if (l == "true") return true;
    if (l == "false") return false;
    const bool has_range = n.get(range_key) != nullptr;
    if (has_range && !autolimits_ && !warned_autolimits_) {
      warnAt(n, std::string("has ") + range_key + " but not " + limited_key +
                    "; read as limited, as MuJoCo's autolimits (the default since 2.3) does");
      warned_autolimits_ = true;
    }
    return has_range;
  }

  // what the linked MuJoCo does not know, written for a newer one: attributes with a meaning here are
  // translated (a joint's actuatorfrcrange is its effort limit; a body's gravcomp becomes a force the arm's
  // controller applies), the rest is left out with one warning per attribute
  // naming where it was first written
  void translateForThisMujoco(Node& n, const std::string& parent) {
    for (auto it = n.attrs.begin(); it != n.attrs.end();) {
      const std::string& key = it->first;
      if (mujoco::schemaAccepts(parent, n.tag, key)) {
        ++it;
        continue;
      }
      if (n.tag == "joint" && key == "actuatorfrcrange") {
        const std::vector<double> r = numbers(it->second);
        if (r.size() != 2 || !std::isfinite(r[0]) || !std::isfinite(r[1]) || !(r[0] < r[1])) {
          fail(n, "actuatorfrcrange=\"" + it->second + "\": expected two finite numbers, the lower first");
        }
        joint_force_limit_[n.value("name")] = std::max(std::abs(r[0]), std::abs(r[1]));
      } else if (n.tag == "body" && key == "gravcomp") {
        // applied by the arm's controller as a generalised force on this body (Arm::control)
        const std::vector<double> g = numbers(it->second);
        if (g.size() != 1 || !std::isfinite(g[0]) || g[0] < 0) {
          fail(n, "gravcomp=\"" + it->second + "\": expected one finite number, at least 0");
        }
        if (n.get("name") == nullptr) fail(n, "a body with gravcomp needs a name, so that its compensation can be applied");
        if (g[0] > 0) gravcomp_.emplace_back(n.value("name"), g[0]);
      } else if (key != "actuatorfrclimited" && key != "actuatorgravcomp") {
        const std::string what = n.tag + " " + key;
        if (dropped_attrs_.insert(what).second) {
          warnAt(n, key + "=\"" + it->second + "\" is not a MuJoCo 2.2.2 attribute; left out (and wherever else " + n.tag +
                        " elements have it)");
        }
      }
      it = n.attrs.erase(it);
    }
    for (Node& k : n.kids) translateForThisMujoco(k, n.tag == "worldbody" ? "body" : n.tag);
  }

  // the arm joints along the path, the fingers, and every other joint removed
  void classifyJoints(Node& base, const std::vector<Node*>& path) {
    std::vector<std::string> names;
    for (Node* b : path) {
      for (Node& k : b->kids) {
        if (k.tag != "joint") continue;
        const std::string type = k.value("type", "hinge");
        if (type != "hinge") {
          fail(k, "is a " + type + " joint between the base '" + base.value("name") + "' and the tool '" +
                      tool_body_ + "'; an arm's chain may hold only hinge joints");
        }
        chain_.push_back(&k);
        names.push_back(k.value("name", "(unnamed)"));
      }
    }
    if (chain_.size() < 4 || chain_.size() > 7) {
      throw std::runtime_error(file_ + ": the chain from body '" + base.value("name") + "' to body '" + tool_body_ +
                               "' has " + std::to_string(chain_.size()) + " hinge joints (" + joinNames(names) +
                               "); an arm needs 4 to 7");
    }
    for (Node* j : chain_) {
      if (j->get("name") == nullptr) fail(*j, "an arm joint needs a name");
    }

    std::map<std::string, std::pair<Node*, Node*>> joints;  // name -> (joint, body)
    std::vector<std::string> slides;
    std::function<void(Node&)> gather = [&](Node& b) {
      for (Node& k : b.kids) {
        if (k.tag == "joint" && k.get("name")) {
          joints[*k.get("name")] = {&k, &b};
          if (k.value("type", "hinge") == "slide") slides.push_back(*k.get("name"));
        }
        if (k.tag == "body") gather(k);
      }
    };
    gather(base);
    if (spec_.gripper == GripperMode::kOwn) {
      if (spec_.fingers.empty()) {
        throw std::runtime_error(file_ + ": gripper 'own' needs its finger joints (fingers:); slide joints: " +
                                 joinNames(slides));
      }
      for (const std::string& f : spec_.fingers) {
        const auto it = joints.find(f);
        if (it == joints.end()) {
          throw std::runtime_error(file_ + ": no joint '" + f + "' (a finger) below the base; slide joints: " +
                                   joinNames(slides));
        }
        Node& j = *it->second.first;
        const std::string type = j.value("type", "hinge");
        if (std::find(chain_.begin(), chain_.end(), &j) != chain_.end()) fail(j, "a finger joint is in the arm's chain");
        if (type != "slide" && type != "hinge") {
          fail(j, "finger joint '" + f + "' is a " + type + " joint; fingers must be slide or hinge joints");
        }
        fingers_.push_back({f, &j, it->second.second});
      }
    }
    // every other joint is locked by removing it
    std::function<void(Node&)> lock = [&](Node& b) {
      auto& kids = b.kids;
      for (auto it = kids.begin(); it != kids.end();) {
        const bool keep = it->tag != "joint" || std::find(chain_.begin(), chain_.end(), &*it) != chain_.end() ||
                          std::any_of(fingers_.begin(), fingers_.end(), [&](const Finger& f) { return f.joint == &*it; });
        if (keep) {
          ++it;
          continue;
        }
        const std::string name = it->value("name");
        removed_joints_.insert(name);
        warn("joint '" + name + "' (" + it->value("type", "hinge") + ", body '" + b.value("name") +
             "') is neither in the chain nor a finger; removed (locked at its reference)");
        it = kids.erase(it);
      }
      for (Node& k : kids) {
        if (k.tag == "body") lock(k);
      }
    };
    lockJoints(base, lock);
  }

  // erasing joints moves later siblings: re-find chain and finger pointers after locking
  void lockJoints(Node& base, const std::function<void(Node&)>& lock) {
    std::vector<std::string> chain_names, finger_names;
    for (Node* j : chain_) chain_names.push_back(j->value("name"));
    for (const Finger& f : fingers_) finger_names.push_back(f.name);
    lock(base);
    std::map<std::string, std::pair<Node*, Node*>> joints;
    std::function<void(Node&)> gather = [&](Node& b) {
      for (Node& k : b.kids) {
        if (k.tag == "joint" && k.get("name")) joints[*k.get("name")] = {&k, &b};
        if (k.tag == "body") gather(k);
      }
    };
    gather(base);
    chain_.clear();
    for (const auto& n : chain_names) chain_.push_back(joints.at(n).first);
    for (Finger& f : fingers_) {
      f.joint = joints.at(f.name).first;
      f.body = joints.at(f.name).second;
    }
  }

  // the effort of each joint from the model's actuators: forcerange, or ctrlrange x gear for torque inputs
  void readActuators() {
    std::map<std::string, std::vector<std::string>> tendon_joints;
    for (const Node& t : tendons_) {
      if (t.tag != "fixed" || t.get("name") == nullptr) continue;
      for (const Node& k : t.kids) {
        if (k.tag == "joint") tendon_joints[*t.get("name")].push_back(k.value("joint"));
      }
    }
    for (Node& a : model_actuators_) {
      expand(a, "");
      std::vector<std::string> targets;
      if (const auto* j = a.get("joint")) targets.push_back(*j);
      if (const auto* t = a.get("tendon")) {
        const auto it = tendon_joints.find(*t);
        if (it != tendon_joints.end()) targets = it->second;
      }
      if (targets.empty()) continue;
      const std::vector<double> gear = numbers(a.value("gear", "1"));
      const double g = gear.empty() ? 1.0 : std::abs(gear[0]);
      double effort = 0;
      const bool force_limited = a.value("forcelimited", "auto") == "true" ||
                                 (a.value("forcelimited", "auto") == "auto" && a.get("forcerange"));
      const bool ctrl_limited = a.value("ctrllimited", "auto") == "true" ||
                                (a.value("ctrllimited", "auto") == "auto" && a.get("ctrlrange"));
      const bool torque_input = a.tag == "motor" ||
                                (a.tag == "general" && a.value("biastype", "none") == "none" &&
                                 a.value("dyntype", "none") == "none");
      if (force_limited) {
        for (double v : numbers(a.value("forcerange"))) effort = std::max(effort, std::abs(v) * g);
      } else if (ctrl_limited && torque_input) {
        const std::vector<double> gain = numbers(a.value("gainprm", "1"));
        const double k = gain.empty() ? 1.0 : std::abs(gain[0]);
        for (double v : numbers(a.value("ctrlrange"))) effort = std::max(effort, std::abs(v) * g * k);
      }
      if (effort > 0) {
        for (const auto& t : targets) effort_of_.emplace(t, effort);
      }
    }
  }

  // meshes, textures and hfields the kept geoms use: resolved, loaded into the VFS, renamed
  void prepareAssets(Node& base) {
    // asset names, as MuJoCo gives them when only a file is given
    for (Node& a : assets_) {
      expand(a, "");
      translateForThisMujoco(a, "asset");
      if (a.get("name") == nullptr && a.get("file") != nullptr) a.set("name", fs::path(a.value("file")).stem().string());
    }
    std::set<std::string> used_meshes, used_materials, used_textures, used_hfields;
    std::function<void(const Node&)> refs = [&](const Node& n) {
      if (n.tag == "geom" || n.tag == "site") {
        if (const auto* m = n.get("mesh")) used_meshes.insert(*m);
        if (const auto* m = n.get("material")) used_materials.insert(*m);
        if (const auto* h = n.get("hfield")) used_hfields.insert(*h);
      }
      for (const Node& k : n.kids) refs(k);
    };
    refs(base);
    for (const Node& a : assets_) {
      if (a.tag == "material" && used_materials.count(a.value("name"))) used_textures.insert(a.value("texture"));
    }
    std::vector<Node> kept;
    for (Node& a : assets_) {
      const std::string name = a.value("name");
      const bool keep = (a.tag == "mesh" && used_meshes.count(name)) ||
                        (a.tag == "material" && used_materials.count(name)) ||
                        (a.tag == "texture" && used_textures.count(name)) ||
                        (a.tag == "hfield" && used_hfields.count(name));
      if (keep) kept.push_back(std::move(a));
    }
    assets_ = std::move(kept);
    for (Node& a : assets_) {
      if (a.tag == "mesh" && a.get("file")) loadMesh(a);
      if (a.tag == "texture" || a.tag == "hfield") {
        for (const char* key : {"file", "fileright", "fileleft", "fileup", "filedown", "filefront", "fileback"}) {
          if (const auto* f = a.get(key)) a.set(key, loadFile(a, *f, a.tag == "texture" ? texturedir_ : assetdir_));
        }
      }
    }
  }

  std::string resolve(const Node& a, const std::string& file, const std::string& dir) const {
    fs::path p(file);
    if (p.is_relative()) {
      fs::path d(dir.empty() ? assetdir_ : dir);
      if (d.is_relative()) d = fs::path(file_).parent_path() / d;
      p = d / p;
    }
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) fail(a, "file '" + p.lexically_normal().string() + "' not found");
    return p.lexically_normal().string();
  }

  std::string loadFile(const Node& a, const std::string& file, const std::string& dir) {
    const std::string path = resolve(a, file, dir);
    const std::string bytes = readBytes(path);
    std::string base = fs::path(path).filename().string();
    for (char& c : base) {
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.') c = '_';
    }
    std::ostringstream name;
    name << prefix_ << std::hex << std::setfill('0') << std::setw(16) << fnv1a64(bytes) << "_" << base;
    const std::string vfs = name.str();
    const bool known = std::any_of(other_files_.begin(), other_files_.end(),
                                   [&](const mujoco::VirtualFile& f) { return f.name == vfs; });
    if (!known) other_files_.push_back({vfs, bytes});
    return vfs;
  }

  void loadMesh(Node& a) {
    const std::string path = resolve(a, a.value("file"), meshdir_.empty() ? assetdir_ : meshdir_);
    const std::string ext = lower(fs::path(path).extension().string());
    if (ext == ".msh") {
      a.set("file", loadFile(a, a.value("file"), meshdir_.empty() ? assetdir_ : meshdir_));
      return;
    }
    if (!meshFormat(path).readable) fail(a, "mesh '" + path + "' is " + meshFormat(path).name + ", which MuJoCo 2.2.2 cannot read");
    // the library names and converts the file; its <mesh> line carries the VFS name
    const std::string asset = meshes_.add(path, {1, 1, 1}, a.value("name"));
    const std::string& lines = meshes_.assets();
    const std::string key = "name=\"" + asset + "\" file=\"";
    const auto at = lines.find(key);
    if (at == std::string::npos) throw std::logic_error("importMjcfRobot: mesh asset line not found");
    const auto start = at + key.size();
    a.set("file", lines.substr(start, lines.find('"', start) - start));
    MeshBounds b = meshes_.bounds(asset);
    const std::vector<double> s = numbers(a.value("scale", "1 1 1"));
    for (std::size_t k = 0; k < 3 && k < s.size(); ++k) {
      b.lo[k] *= s[k];
      b.hi[k] *= s[k];
      if (b.lo[k] > b.hi[k]) std::swap(b.lo[k], b.hi[k]);
    }
    mesh_bounds_[a.value("name")] = b;
  }

  // collision geoms push parts (or squeeze them on a finger), visual geoms only show; masses stay
  void handleGeoms(Node& body, bool in_finger) {
    const Finger* finger = nullptr;
    for (const Finger& f : fingers_) {
      if (f.body == &body) finger = &f;
    }
    in_finger = in_finger || finger != nullptr;
    bool has_visual = false;
    std::vector<Node*> collision;
    for (Node& k : body.kids) {
      if (k.tag == "body") {
        handleGeoms(k, in_finger);
        continue;
      }
      if (k.tag != "geom") continue;
      const int contype = integerOf(k, "contype", "1");
      const int conaffinity = integerOf(k, "conaffinity", "1");
      const int group = integerOf(k, "group", "0");
      const bool visual = (contype == 0 && conaffinity == 0) || group == 1 || group == 2;
      has_visual = has_visual || visual;
      if (!visual) {
        collision.push_back(&k);
        if (const auto* name = body.get("name")) own_bits_[*name].emplace_back(contype, conaffinity);
      }
      if (visual) {
        k.set("conaffinity", "0");
        k.set("contype", "0");
        k.set("group", "1");
      } else if (in_finger) {
        k.set("contype", std::to_string(contact_bits::kPad));
        k.set("conaffinity", std::to_string(contact_bits::kPadAffinity));
        k.set("group", "3");
        k.set("priority", "1");
        k.set("condim", "4");
        k.set("friction", kPadFriction);
        k.set("solref", kPadSolref);
        k.set("solimp", kPadSolimp);
        pads_[&body].push_back(&k);
      } else {
        k.set("contype", std::to_string(contact_bits::kArm));
        k.set("conaffinity", std::to_string(contact_bits::kArmAffinity));
        k.set("group", "3");
      }
    }
    // a body that has no visual geom is drawn as its collision geometry
    if (!has_visual) {
      for (Node* k : collision) k->set("group", "2");
    }
  }

  // link pairs whose geoms the model's own contact bits never let collide stay apart in the scene too
  void excludeWhatTheModelNeverCollides() {
    for (auto a = own_bits_.begin(); a != own_bits_.end(); ++a) {
      for (auto b = std::next(a); b != own_bits_.end(); ++b) {
        bool collide = false;
        for (const auto& [ta, aa] : a->second) {
          for (const auto& [tb, ab] : b->second) collide = collide || (ta & ab) != 0 || (tb & aa) != 0;
        }
        if (collide) continue;
        Node x;
        x.tag = "exclude";
        x.attrs = {{"body1", a->first}, {"body2", b->first}};
        excludes_.push_back(std::move(x));
      }
    }
  }

  // a primitive's volume, or nothing for meshes and heightfields
  std::optional<double> volume(const Node& g) const {
    const std::string type = g.value("type", "sphere");
    std::vector<double> s = numbers(g.value("size", "0 0 0"));
    s.resize(3, 0.0);
    if (const auto* ft = g.get("fromto")) {
      const std::vector<double> p = numbers(*ft);
      if (p.size() == 6) s[1] = 0.5 * std::hypot(p[3] - p[0], p[4] - p[1], p[5] - p[2]);
    }
    const double pi = std::numbers::pi;
    if (type == "sphere") return 4.0 / 3.0 * pi * s[0] * s[0] * s[0];
    if (type == "box") return 8.0 * s[0] * s[1] * s[2];
    if (type == "cylinder") return pi * s[0] * s[0] * 2.0 * s[1];
    if (type == "capsule") return pi * s[0] * s[0] * 2.0 * s[1] + 4.0 / 3.0 * pi * s[0] * s[0] * s[0];
    if (type == "ellipsoid") return 4.0 / 3.0 * pi * s[0] * s[1] * s[2];
    return std::nullopt;
  }

  // the robot's mass: <inertial> masses, else the geoms' masses or density x volume (meshes unknown)
  void computeMass(const Node& body) {
    bool has_inertial = false;
    for (const Node& k : body.kids) {
      if (k.tag == "inertial") {
        has_inertial = true;
        out_.mass += numberOf(k, "mass", "0");
      }
    }
    for (const Node& k : body.kids) {
      if (k.tag == "body") computeMass(k);
      if (k.tag != "geom" || has_inertial) continue;
      if (const auto* m = k.get("mass")) {
        out_.mass += numberOf(k, "mass", *m);
      } else if (const auto v = volume(k)) {
        out_.mass += *v * numberOf(k, "density", std::to_string(kDefaultDensity));
      } else if (numberOf(k, "density", "1") != 0) {
        ++unknown_mass_geoms_;
      }
    }
  }

  // joint equalities between listed fingers, and other equalities and excludes whose objects remain
  void keepEqualitiesAndContacts(const Node& base) {
    std::set<std::string> finger_names;
    for (const Finger& f : fingers_) finger_names.insert(f.name);
    std::set<std::string> bodies;
    std::function<void(const Node&)> gather = [&](const Node& n) {
      if (n.tag == "body" && n.get("name")) bodies.insert(n.value("name"));
      for (const Node& k : n.kids) gather(k);
    };
    gather(base);
    std::vector<Node> kept;
    for (Node& e : equalities_) {
      expand(e, "");
      translateForThisMujoco(e, "equality");
      bool keep = false;
      if (e.tag == "joint") {
        keep = finger_names.count(e.value("joint1")) && finger_names.count(e.value("joint2", e.value("joint1")));
        if (keep) followers_.insert(e.value("joint1"));
      } else if (e.tag == "connect" || e.tag == "weld") {
        keep = bodies.count(e.value("body1")) && (e.get("body2") == nullptr || bodies.count(e.value("body2")));
      }
      if (keep) {
        kept.push_back(std::move(e));
      } else {
        warn("equality " + e.tag + " '" + e.value("name", "(unnamed)") + "' (line " + std::to_string(e.line) +
             ") is left out");
      }
    }
    equalities_ = std::move(kept);
    std::vector<Node> excludes;
    for (Node& c : excludes_) {
      if (bodies.count(c.value("body1")) && bodies.count(c.value("body2"))) excludes.push_back(std::move(c));
    }
    excludes_ = std::move(excludes);
  }

  // motors and sensors of the arm joints, servos of the driven fingers
  void emitArm() {
    std::vector<std::string> no_effort;
    for (Node* j : chain_) {
      const std::string name = j->value("name");
      const std::string jname = prefix_ + name;
      double lo = -std::numbers::pi, hi = std::numbers::pi;
      if (limitedOf(*j, "limited", "range")) {
        const std::vector<double> r = numbers(j->value("range", "0 0"));
        if (r.size() != 2 || !(r[0] < r[1])) fail(*j, "has an empty range");
        lo = r[0];
        hi = r[1];
        j->set("limited", "true");
      } else {
        j->set("limited", "false");
      }
      double effort = kDefaultHingeEffort;
      const auto limit = joint_force_limit_.find(name);
      if (const auto it = effort_of_.find(name); it != effort_of_.end()) {
        effort = limit != joint_force_limit_.end() ? std::min(it->second, limit->second) : it->second;
      } else if (limit != joint_force_limit_.end()) {
        effort = limit->second;
      } else {
        no_effort.push_back(name);
      }
      detail::addArmJoint(out_, actuators_, sensors_, jname, kMjcfDefaultHingeVelocity, effort, lo, hi);
    }
    warn("MJCF has no velocity limits; the arm joints use " + num(kMjcfDefaultHingeVelocity) + " rad/s");
    for (const auto& [body, factor] : gravcomp_) out_.gravcomp.emplace_back(prefix_ + body, factor);
    if (!no_effort.empty()) {
      warn("no actuator gives the effort of joints " + joinNames(no_effort) + "; using " + num(kDefaultHingeEffort) +
           " N m");
    }
    bool warned_velocity = false;
    for (Finger& f : fingers_) {
      const bool limited = limitedOf(*f.joint, "limited", "range");
      f.joint->set("limited", limited ? "true" : "false");
      if (followers_.count(f.name)) continue;
      if (!limited) fail(*f.joint, "a finger joint needs a range");
      const std::vector<double> r = numbers(f.joint->value("range"));
      if (r.size() != 2 || !(r[0] < r[1])) fail(*f.joint, "has an empty range");
      double effort = kDefaultSlideEffort;
      if (const auto it = effort_of_.find(f.name); it != effort_of_.end()) {
        effort = it->second;
      } else {
        warn("no actuator gives the force of finger '" + f.name + "'; using " + num(kDefaultSlideEffort) + " N");
      }
      if (!warned_velocity) {
        warn("MJCF has no velocity limits; the fingers use " + num(kMjcfDefaultSlideVelocity) + " m/s");
        warned_velocity = true;
      }
      const std::string jname = prefix_ + f.name;
      const std::string aname = prefix_ + stripJointSuffix(f.name);
      // a hinged finger's servo gives its torque at a tenth of a turn of error, a sliding one's its force at 5 cm
      const bool hinge = f.joint->value("type", "hinge") == "hinge";
      actuators_ << "  <position name=\"" << aname << "\" joint=\"" << jname << "\" kp=\""
                 << num(effort / (hinge ? kFingerTorqueTurn : kFingerForceTravel)) << "\" ctrllimited=\"true\" ctrlrange=\"" << num(r[0]) << " "
                 << num(r[1]) << "\" forcelimited=\"true\" forcerange=\"" << num(-effort) << " " << num(effort)
                 << "\"/>\n";
      out_.finger_joints.push_back(jname);
      out_.finger_actuators.push_back(aname);
      out_.finger_velocity_limits.push_back(hinge ? kMjcfDefaultFingerTurnRate : kMjcfDefaultSlideVelocity);
      out_.finger_effort_limits.push_back(effort);
      out_.finger_lower_limits.push_back(r[0]);
      out_.finger_upper_limits.push_back(r[1]);
    }
    if (unknown_mass_geoms_ > 0) {
      warn("the mass (" + num(out_.mass) + " kg) leaves out " + std::to_string(unknown_mass_geoms_) +
           " mesh geom(s) whose mass MuJoCo infers when it compiles");
    }
  }

  void prefixNames(Node& n) {
    static const std::set<std::string> refs{"name",   "mesh",   "material", "texture", "hfield", "joint",
                                            "joint1", "joint2", "body1",    "body2",   "site",   "body",
                                            "target", "geom1",  "geom2",    "tendon",  "class",  "childclass"};
    for (auto& [k, v] : n.attrs) {
      if (refs.count(k) != 0 && !v.empty()) v = prefix_ + v;
    }
    for (Node& k : n.kids) prefixNames(k);
  }

  // each finger's pad body: the finger's own when it has a collision geom, else the first body below it
  // that has one (a linkage finger's tip)
  void findPadBodies() {
    std::function<Node*(Node&)> first = [&](Node& b) -> Node* {
      if (const auto it = pads_.find(&b); it != pads_.end() && !it->second.empty()) return &b;
      for (Node& k : b.kids) {
        if (k.tag != "body") continue;
        if (Node* n = first(k)) return n;
      }
      return nullptr;
    };
    pad_bodies_.clear();
    for (const Finger& f : fingers_) {
      Node* pad = first(*f.body);
      if (pad == nullptr) fail(*f.body, "finger '" + f.name + "' has no collision geom for its pad, in its body or below it");
      pad_bodies_.push_back(pad);
    }
  }

  // touch sites wrapping each driven or following finger's first pad, and the tcp (kOwn, kNone)
  void addSites(Node& body) {
    for (Node& k : body.kids) {
      if (k.tag == "body") addSites(k);
    }
    for (std::size_t k = 0; k < fingers_.size(); ++k) {
      const Finger& f = fingers_[k];
      if (pad_bodies_[k] != &body) continue;
      const auto it = pads_.find(&body);
      body.kids.push_back(touchSite(*it->second.front(), prefix_ + stripJointSuffix(f.name) + "_touch"));
      out_.touch_sensors.push_back(body.kids.back().value("name"));
      touch_sensors_ << "  <touch name=\"" << body.kids.back().value("name") << "\" site=\""
                     << body.kids.back().value("name") << "\"/>\n";
    }
    if (spec_.gripper != GripperMode::kWorkcell && body.value("name") == prefix_ + tool_body_) {
      Node site;
      site.tag = "site";
      site.attrs = {{"name", prefix_ + "tcp"}, {"pos", vec3(tcp_pos_.x(), tcp_pos_.y(), tcp_pos_.z())}};
      if (turned_tcp_) site.attrs.emplace_back("quat", quatText(tcp_quat_));
      site.attrs.insert(site.attrs.end(), {{"size", "0.006"}, {"group", "2"}, {"rgba", "1 0 1 0.8"}});
      body.kids.push_back(std::move(site));
    }
  }

  Node touchSite(const Node& pad, const std::string& name) const {
    Node s;
    s.tag = "site";
    s.attrs = {{"name", name}, {"type", "box"}};
    const double m = kTouchMargin;
    std::vector<double> size = numbers(pad.value("size", "0 0 0"));
    size.resize(3, 0.0);
    const std::string type = pad.value("type", "sphere");
    Eigen::Vector3d centre = Eigen::Vector3d::Zero(), half;
    if (const auto* ft = pad.get("fromto")) {
      // a capsule or cylinder between two points: a sphere around it
      const std::vector<double> p = numbers(*ft);
      const double r = size[0] + 0.5 * std::hypot(p[3] - p[0], p[4] - p[1], p[5] - p[2]) + m;
      s.attrs = {{"name", name},
                 {"type", "sphere"},
                 {"size", num(r)},
                 {"pos", vec3(0.5 * (p[0] + p[3]), 0.5 * (p[1] + p[4]), 0.5 * (p[2] + p[5]))}};
    } else {
      if (type == "box" || type == "ellipsoid") {
        half = Eigen::Vector3d(size[0], size[1], size[2]);
      } else if (type == "cylinder") {
        half = Eigen::Vector3d(size[0], size[0], size[1]);
      } else if (type == "capsule") {
        half = Eigen::Vector3d(size[0], size[0], size[1] + size[0]);
      } else if (type == "mesh" && mesh_bounds_.count(pad.value("mesh").substr(prefix_.size()))) {
        const MeshBounds& b = mesh_bounds_.at(pad.value("mesh").substr(prefix_.size()));
        for (std::size_t k = 0; k < 3; ++k) {
          centre[static_cast<long>(k)] = 0.5 * (b.lo[k] + b.hi[k]);
          half[static_cast<long>(k)] = 0.5 * (b.hi[k] - b.lo[k]);
        }
      } else {
        half = Eigen::Vector3d::Constant(std::max(size[0], 0.01));
      }
      s.set("size", vec3(half.x() + m, half.y() + m, half.z() + m));
      // the pad's frame, then the mesh centre within it
      Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
      if (const auto* qs = pad.get("quat")) {
        const std::vector<double> v = numbers(*qs);
        if (v.size() == 4) q = Eigen::Quaterniond(v[0], v[1], v[2], v[3]).normalized();
      }
      std::vector<double> p = numbers(pad.value("pos", "0 0 0"));
      p.resize(3, 0.0);
      const Eigen::Vector3d pos = Eigen::Vector3d(p[0], p[1], p[2]) + q * centre;
      s.set("pos", vec3(pos.x(), pos.y(), pos.z()));
      for (const char* key : {"quat", "axisangle", "xyaxes", "zaxis"}) {
        if (const auto* v = pad.get(key)) s.set(key, *v);
      }
    }
    s.set("group", "4");
    s.set("rgba", "0 1 0 0.2");
    return s;
  }

  static std::string quatText(const Eigen::Quaterniond& q) {
    return num(q.w()) + " " + vec3(q.x(), q.y(), q.z());
  }

  // the workcell gripper hangs from the tool body, moved by the tcp offset; a turned tcp frame (a site
  // tool, or tcp_rpy) is a body of its own in the tool body, and the gripper hangs from it
  void addGripper(Node* tool) {
    if (spec_.gripper != GripperMode::kWorkcell) return;
    const std::string path = models_dir_ + "/gripper.urdf";
    RobotMjcf g;
    try {
      const std::array<double, 3> at{tcp_pos_.x(), tcp_pos_.y(), tcp_pos_.z()};
      g = urdfToMjcf(readBytes(path), prefix_, MountPose{turned_tcp_ ? std::array<double, 3>{0, 0, 0} : at, 0.0});
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(path + ": " + e.what());
    }
    if (turned_tcp_) {
      Node frame;
      frame.tag = "body";
      frame.attrs = {{"name", prefix_ + "tcp_frame"},
                     {"pos", vec3(tcp_pos_.x(), tcp_pos_.y(), tcp_pos_.z())},
                     {"quat", quatText(tcp_quat_)}};
      frame.raw = g.body;
      tool->kids.push_back(std::move(frame));
    } else {
      tool->raw = g.body;
    }
    gripper_actuators_ = g.actuators;
    gripper_sensors_ = g.sensors;
    gripper_equalities_ = g.equalities;
    out_.mass += g.mass;
    out_.finger_joints = g.finger_joints;
    out_.finger_actuators = g.finger_actuators;
    out_.touch_sensors = g.touch_sensors;
    out_.finger_velocity_limits = g.finger_velocity_limits;
    out_.finger_effort_limits = g.finger_effort_limits;
    out_.finger_lower_limits = g.finger_lower_limits;
    out_.finger_upper_limits = g.finger_upper_limits;
    for (const auto& b : g.chain_bodies) out_.chain_bodies.push_back(b);
  }

  struct Finger {
    std::string name;
    Node* joint = nullptr;
    Node* body = nullptr;
  };

  const RobotModelSpec& spec_;
  std::string prefix_;
  std::string models_dir_;
  std::string file_;
  MeshLibrary meshes_;
  RobotMjcf out_;
  Node root_;
  bool degrees_ = true;     // MuJoCo's default
  bool autolimits_ = false;  // MuJoCo 2.2.2's default
  bool warned_autolimits_ = false;
  std::set<std::string> dropped_attrs_;              // "tag attribute" left out, warned once each
  std::map<std::string, double> joint_force_limit_;  // a joint's actuatorfrcrange [N m or N]
  std::vector<std::pair<std::string, double>> gravcomp_;  // bodies with gravcomp, unprefixed, and its factor
  // each named body's collision geoms' own (contype, conaffinity), before the workcell's bits replace them
  std::map<std::string, std::vector<std::pair<int, int>>> own_bits_;
  std::string eulerseq_ = "xyz";
  std::string meshdir_, texturedir_, assetdir_;
  std::map<std::string, DefaultClass> classes_;
  std::string root_class_ = "main";
  std::string inherited_class_;
  std::vector<Node> world_, assets_, model_actuators_, equalities_, tendons_, excludes_, keys_;
  std::map<std::string, int> joint_address_;  // joint name -> qpos address in the whole model
  std::vector<Node*> chain_;
  std::string tool_body_;  // the body of the tool (a site's body when tool: names a site), unprefixed
  Eigen::Vector3d tcp_pos_ = Eigen::Vector3d::Zero();  // the tcp frame in the tool body
  Eigen::Vector3d tool_frame_pos_ = Eigen::Vector3d::Zero();  // the tool frame (a site's, or the body's) in it
  Eigen::Quaterniond tcp_quat_ = Eigen::Quaterniond::Identity();
  bool turned_tcp_ = false;  // the tcp frame is turned against the tool body
  std::vector<Finger> fingers_;
  std::vector<Node*> pad_bodies_;  // per finger: the body its touch site wraps (findPadBodies)
  std::set<std::string> removed_joints_, followers_;
  std::map<std::string, double> effort_of_;
  std::map<std::string, MeshBounds> mesh_bounds_;
  std::map<const Node*, std::vector<Node*>> pads_;
  std::vector<mujoco::VirtualFile> other_files_;
  int unknown_mass_geoms_ = 0;
  std::ostringstream actuators_, sensors_, touch_sensors_;
  std::string gripper_actuators_, gripper_sensors_, gripper_equalities_;
};

}  // namespace

RobotMjcf importMjcfRobot(const RobotModelSpec& spec, const std::string& prefix, const MountPose& mount,
                          const std::string& models_dir) {
  return MjcfImporter(spec, prefix, models_dir).run(mount);
}

}  // namespace workcell::robot::detail
