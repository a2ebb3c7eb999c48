// Importing any URDF arm: chain, merged fixed links, meshes, mimic joints, fingers and tuned joints.
#include "import_urdf.hpp"

#include <algorithm>
#include <cstring>
#include <functional>
#include <locale>
#include <cmath>
#include <fstream>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include "mesh_assets.hpp"
#include "fragments.hpp"
#include "workcell/mujoco/mjcf_text.hpp"

namespace workcell::robot::detail {
namespace {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using mujoco::mjcf::num;
using mujoco::mjcf::vec3;

// limits a URDF leaves out or gives as 0
constexpr double kDefaultHingeVelocity = 2.0;  // rad/s
constexpr double kDefaultHingeEffort = 100.0;  // N m
constexpr double kDefaultSlideVelocity = 0.2;  // m/s
constexpr double kDefaultSlideEffort = 100.0;  // N

// a moving link without mass: about a 1 g bead of 5 cm, light enough not to matter and heavy enough
// for MuJoCo (which rejects massless moving bodies)
constexpr double kTinyMass = 1e-3;     // kg
constexpr double kTinyInertia = 1e-6;  // kg m^2, each principal moment

// a repaired inertia's principal moments are at least those of a sphere of 1 cm with the link's mass,
// and at least 1e-4 of its largest moment
constexpr double kRepairRadius = 0.01;  // m
constexpr double kRepairRatio = 1e-4;

// joint tuning that URDF cannot express. The arm controller cancels damping and uses the mass matrix
// with armature, so these serve stability at the 2 ms implicit step, not tracking:
//  - hinge armature: a tenth of the inertia the joint carries (about its origin, at q = 0), at least
//    0.01 kg m^2, so that a light wrist does not ring against contacts;
//  - hinge damping (when the URDF gives none): 2/s times (carried inertia + armature);
//  - slide armature 0.01 kg, as the shipped gripper;
//  - finger servo kp: the finger's effort limit at 5 cm of error (800 N/m for the shipped 40 N fingers),
//    and damping (when the URDF gives none) 2 sqrt(kp (carried mass + armature)), i.e. critical;
//  - hinged finger servo kp: the finger's effort limit at 0.6 rad of error; its armature a tenth of the
//    inertia it carries, at least 1e-4 kg m^2 (an arm joint's 0.01 would make a finger sluggish), and its
//    damping critical as a sliding finger's.
constexpr double kHingeArmatureShare = 0.1;
constexpr double kMinHingeArmature = 0.01;   // kg m^2
constexpr double kHingeDampingRate = 2.0;    // 1/s
constexpr double kSlideArmature = 0.01;      // kg
constexpr double kMinFingerArmature = 1e-4;  // kg m^2

constexpr const char* kPadFriction = "1.5 0.02 0.001";
constexpr const char* kPadSolref = "0.004 1";
constexpr const char* kPadSolimp = "0.95 0.99 0.001";
constexpr double kTouchMargin = 0.002;  // m around a pad

Isometry3d toIso(const urdf::Pose& p) {
  double qx = 0, qy = 0, qz = 0, qw = 1;
  p.rotation.getQuaternion(qx, qy, qz, qw);
  Isometry3d t = Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
  t.translation() = Vector3d(p.position.x, p.position.y, p.position.z);
  return t;
}

// mujoco quaternions are w x y z
std::string poseAttrs(const Isometry3d& t) {
  const Eigen::Quaterniond q(t.rotation());
  const Vector3d& p = t.translation();
  return "pos=\"" + vec3(p.x(), p.y(), p.z()) + "\" quat=\"" + num(q.w()) + " " + vec3(q.x(), q.y(), q.z()) + "\"";
}



std::string readModel(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read robot model '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const char* typeName(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE: return "revolute";
    case urdf::Joint::CONTINUOUS: return "continuous";
    case urdf::Joint::PRISMATIC: return "prismatic";
    case urdf::Joint::FLOATING: return "floating";
    case urdf::Joint::PLANAR: return "planar";
    case urdf::Joint::FIXED: return "fixed";
    default: return "unknown";
  }
}

// mass, centre and tensor about the centre, all in one body's frame
struct Inertial {
  double mass = 0;
  Vector3d com = Vector3d::Zero();
  Matrix3d inertia = Matrix3d::Zero();

  // parallel-axis theorem: both tensors moved to the common centre
  void add(const Inertial& o) {
    if (o.mass <= 0) return;
    const double m = mass + o.mass;
    const Vector3d c = (mass * com + o.mass * o.com) / m;
    auto shifted = [&](const Inertial& i) {
      const Vector3d d = i.com - c;
      return Matrix3d(i.inertia + i.mass * (d.squaredNorm() * Matrix3d::Identity() - d * d.transpose()));
    };
    inertia = shifted(*this) + shifted(o);
    com = c;
    mass = m;
  }
};

// one URDF file
struct Source {
  std::string file;
  urdf::ModelInterfaceSharedPtr model;
};

struct Geom {
  std::string shape;  // type and size attributes
  Isometry3d pose = Isometry3d::Identity();
  std::string rgba;
  std::string site_size;  // box half sizes wrapping it, for a touch site
  Isometry3d site_pose = Isometry3d::Identity();
};

struct Body {
  std::string name;
  std::string head_link;
  const Source* source = nullptr;
  Isometry3d pose = Isometry3d::Identity();   // in the parent body
  Isometry3d frame = Isometry3d::Identity();  // in the base body, at q = 0
  const urdf::Joint* joint = nullptr;
  bool finger = false;
  Inertial inertial;
  std::vector<Geom> visuals;
  std::vector<Geom> collisions;
  std::optional<Isometry3d> tcp;
  std::vector<int> children;
};

enum class Role { kArm, kFinger, kFollower, kLocked, kMerged };

class UrdfImporter {
 public:
  UrdfImporter(const RobotModelSpec& spec, std::string prefix, const std::string& models_dir)
      : spec_(spec), prefix_(std::move(prefix)), meshes_(prefix_, spec.urdf) {
    arm_.file = spec.urdf;
    arm_.model = parse(spec.urdf);
    if (spec.gripper == GripperMode::kWorkcell) {
      gripper_.file = models_dir + "/gripper.urdf";
      gripper_.model = parse(gripper_.file);
    }
    out_.prefix = prefix_;
    out_.source = spec.urdf;
    out_.gripper = spec.gripper;
  }

  RobotMjcf run(const MountPose& mount) {
    const auto& model = *arm_.model;
    const std::string& file = arm_.file;
    const urdf::LinkConstSharedPtr base = spec_.base.empty() ? model.getRoot() : model.getLink(spec_.base);
    if (!base) throw std::runtime_error(file + ": no link '" + spec_.base + "' (the base); links: " + linkNames());
    if (spec_.tool.empty()) {
      throw std::runtime_error(file + ": no tool link given (model tool:); links: " + linkNames());
    }
    const urdf::LinkConstSharedPtr tool = model.getLink(spec_.tool);
    if (!tool) throw std::runtime_error(file + ": no link '" + spec_.tool + "' (the tool); links: " + linkNames());
    findChain(*base, *tool);
    classifyFingers();
    classifyOthers(*base);
    warnDroppedAncestors(*base);

    // bodies: the base at the mount, a body per kept moving joint, everything else merged
    Isometry3d mount_pose = Isometry3d::Identity();
    mount_pose.linear() = Eigen::AngleAxisd(mount.yaw, Vector3d::UnitZ()).toRotationMatrix();
    mount_pose.translation() = Vector3d(mount.pos[0], mount.pos[1], mount.pos[2]);
    bodies_.push_back(Body{});
    // a root link named as MuJoCo names its world (ROS's "world" link) is the mounting frame
    bodies_[0].name = prefix_ + (base->name == "world" ? std::string("mount") : base->name);
    bodies_[0].head_link = base->name;
    bodies_[0].source = &arm_;
    bodies_[0].pose = mount_pose;
    visit(arm_, *base, 0, Isometry3d::Identity());
    if (!tcp_placed_) throw std::logic_error("importRobot: the tcp was not placed");
    for (const auto& [j, role] : role_) {
      if ((role == Role::kFinger || role == Role::kFollower) && body_of_.count(j) == 0) {
        throw std::runtime_error(arm_.file + ": finger joint '" + j->name + "' is not below the base link '" +
                                 base->name + "'");
      }
    }

    finishInertials();
    out_.base_body = bodies_[0].name;
    out_.tcp_site = prefix_ + "tcp";
    out_.tool_body = bodies_[static_cast<std::size_t>(tool_frame_body_)].name;
    out_.tool_frame_pos = {tool_frame_.translation().x(), tool_frame_.translation().y(), tool_frame_.translation().z()};
    out_.chain_bodies.push_back(bodies_[0].name);
    for (const urdf::Joint* j : chain_) {
      if (role_.at(j) == Role::kArm) out_.chain_bodies.push_back(bodies_[static_cast<std::size_t>(body_of_.at(j))].name);
    }

    std::ostringstream body;
    emitBody(body, 0, 1);
    out_.body = body.str();
    // arm motors and sensors in chain order, then the fingers
    for (const urdf::Joint* j : chain_) {
      if (role_.at(j) == Role::kArm) emitArmActuator(*j);
    }
    for (const auto& [j, role] : ordered_fingers_) emitFingerActuator(*j, role);
    out_.actuators = actuators_.str();
    out_.sensors = sensors_.str() + touch_sensors_.str();
    out_.equalities = equalities_.str();
    out_.assets = meshes_.assets();
    out_.files = meshes_.takeFiles();
    return std::move(out_);
  }

 private:
  // urdfdom refuses a <limit> without effort or velocity: those become 0, which limitsOf() replaces by
  // the defaults with a warning
  static std::string fillLimitAttributes(const std::string& text, const std::string& path) {
    tinyxml2::XMLDocument doc;
    if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
      throw std::runtime_error(path + ": not valid XML (line " + std::to_string(doc.ErrorLineNum()) + ": " +
                               doc.ErrorStr() + ")");
    }
    tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
    if (robot == nullptr) throw std::runtime_error(path + ": no <robot> element");
    checkValues(robot, path);
    bool changed = false;
    for (auto* joint = robot->FirstChildElement("joint"); joint != nullptr;
         joint = joint->NextSiblingElement("joint")) {
      tinyxml2::XMLElement* limit = joint->FirstChildElement("limit");
      if (limit == nullptr) continue;
      for (const char* attr : {"effort", "velocity"}) {
        if (limit->Attribute(attr) == nullptr) {
          limit->SetAttribute(attr, "0");
          changed = true;
        }
      }
    }
    if (!changed) return text;
    tinyxml2::XMLPrinter printer;
    doc.Print(&printer);
    return printer.CStr();
  }

  // what urdfdom lets through or silently drops: names that cannot be MJCF names, numbers that are not
  // finite (a NaN mass is dropped and the link would pass as massless), negative masses and limits, and
  // more links than an arm has (the conversion walks the tree recursively)
  static void checkValues(const tinyxml2::XMLElement* robot, const std::string& path) {
    constexpr int kMaxLinks = 1000;
    int links = 0;
    auto at = [&](const tinyxml2::XMLElement* e) { return path + ":" + std::to_string(e->GetLineNum()) + ": "; };
    std::function<void(const tinyxml2::XMLElement*)> visit = [&](const tinyxml2::XMLElement* e) {
      const std::string tag = e->Name();
      // what simulators and controllers of ROS read is not model data: left as it is
      if (e->Parent() == robot && (tag == "gazebo" || tag == "transmission" || tag == "ros2_control")) return;
      if (tag == "link" && e->Parent() == robot && ++links > kMaxLinks) {
        throw std::runtime_error(at(e) + "more than " + std::to_string(kMaxLinks) + " links; expected an arm");
      }
      if ((tag == "link" || tag == "joint") && e->Parent() == robot) {
        const char* name = e->Attribute("name");
        for (const char* c = name; c != nullptr && *c != '\0'; ++c) {
          if (std::strchr("\"'<>&", *c) != nullptr || static_cast<unsigned char>(*c) < 0x20) {
            throw std::runtime_error(at(e) + tag + " '" + name + "': a name may not hold quotes, '<', '>', '&' or control characters");
          }
        }
      }
      for (const auto* a = e->FirstAttribute(); a != nullptr; a = a->Next()) {
        const std::string attr = a->Name();
        static const std::set<std::string> numeric{"xyz", "rpy", "value", "ixx", "ixy", "ixz", "iyy", "iyz", "izz", "size",
                                                   "radius", "length", "scale", "lower", "upper", "effort", "velocity",
                                                   "multiplier", "offset", "damping", "friction"};
        if (numeric.count(attr) == 0 || tag == "color" || tag == "texture") continue;
        std::istringstream in(a->Value());
        in.imbue(std::locale::classic());
        std::string token;
        while (in >> token) {
          char* end = nullptr;
          const double v = std::strtod(token.c_str(), &end);
          if (end == token.c_str() || *end != '\0' || !std::isfinite(v)) {
            throw std::runtime_error(at(e) + "<" + tag + " " + attr + "=\"" + a->Value() + "\">: '" + token +
                                     "' is not a finite number");
          }
          const bool non_negative = (tag == "mass" && attr == "value") || (tag == "limit" && (attr == "effort" || attr == "velocity")) ||
                                    attr == "radius" || attr == "length" || (tag == "box" && attr == "size");
          if (non_negative && v < 0) {
            throw std::runtime_error(at(e) + "<" + tag + " " + attr + "=\"" + a->Value() + "\">: expected a value of 0 or more");
          }
        }
      }
      for (const auto* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) visit(c);
    };
    visit(robot);
  }

  static urdf::ModelInterfaceSharedPtr parse(const std::string& path) {
    const std::string text = fillLimitAttributes(readModel(path), path);
    urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text);
    if (!model) throw std::runtime_error(path + ": not a valid URDF (urdfdom could not parse it)");
    if (!model->getRoot()) throw std::runtime_error(path + ": URDF has no root link");
    return model;
  }

  std::string linkNames() const {
    std::vector<urdf::LinkSharedPtr> links;
    arm_.model->getLinks(links);
    std::vector<std::string> names;
    for (const auto& l : links) names.push_back(l->name);
    std::sort(names.begin(), names.end());
    return joinNames(names);
  }

  void warn(const std::string& line) { out_.warnings.push_back(line); }

  // the joints from base to tool; their moving ones are the arm joints
  void findChain(const urdf::Link& base, const urdf::Link& tool) {
    const std::string& file = arm_.file;
    std::vector<const urdf::Joint*> up;
    const urdf::Link* link = &tool;
    while (link != &base) {
      const auto joint = link->parent_joint;
      if (!joint) {
        throw std::runtime_error(file + ": tool link '" + tool.name + "' is not below base link '" + base.name + "'");
      }
      up.push_back(joint.get());
      link = arm_.model->getLink(joint->parent_link_name).get();
    }
    chain_.assign(up.rbegin(), up.rend());
    std::vector<std::string> moving;
    for (const urdf::Joint* j : chain_) {
      switch (j->type) {
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS:
          if (j->mimic) {
            throw std::runtime_error(file + ": joint '" + j->name + "' of the chain mimics '" + j->mimic->joint_name +
                                     "'; only joints outside the chain may mimic");
          }
          role_[j] = Role::kArm;
          moving.push_back(j->name);
          break;
        case urdf::Joint::FIXED:
          role_[j] = Role::kMerged;
          break;
        default:
          throw std::runtime_error(file + ": joint '" + j->name + "' between '" + base.name + "' and '" + tool.name +
                                   "' is " + typeName(j->type) +
                                   "; an arm's chain may hold only revolute, continuous and fixed joints");
      }
    }
    if (moving.size() < 4 || moving.size() > 7) {
      throw std::runtime_error(file + ": the chain from link '" + base.name + "' to link '" + tool.name + "' has " +
                               std::to_string(moving.size()) + " revolute/continuous joints (" + joinNames(moving) +
                               "); an arm needs 4 to 7");
    }
  }

  std::vector<const urdf::Joint*> jointsOf(const Source& s) const {
    std::vector<const urdf::Joint*> out;
    for (const auto& [name, j] : s.model->joints_) out.push_back(j.get());
    return out;
  }

  // the driven fingers and the joints that mimic them
  void classifyFingers() {
    const Source* src = nullptr;
    std::vector<const urdf::Joint*> named;
    if (spec_.gripper == GripperMode::kWorkcell) {
      src = &gripper_;
      for (const urdf::Joint* j : jointsOf(gripper_)) {
        if (j->type == urdf::Joint::PRISMATIC) named.push_back(j);
      }
    } else if (spec_.gripper == GripperMode::kOwn) {
      src = &arm_;
      if (spec_.fingers.empty()) {
        throw std::runtime_error(arm_.file + ": gripper 'own' needs its finger joints (fingers:); joints off the arm's chain: " +
                                 joinNames(fingerCandidates()));
      }
      for (const auto& name : spec_.fingers) {
        const auto j = arm_.model->getJoint(name);
        if (!j) {
          throw std::runtime_error(arm_.file + ": no joint '" + name + "' (a finger); joints off the arm's chain: " +
                                   joinNames(fingerCandidates()));
        }
        if (role_.count(j.get()) != 0) {
          throw std::runtime_error(arm_.file + ": finger joint '" + name + "' is in the arm's chain");
        }
        if (j->type == urdf::Joint::CONTINUOUS) {
          throw std::runtime_error(arm_.file + ": finger joint '" + name +
                                   "' is continuous; a hinged finger must be revolute, with the limits it opens and closes between");
        }
        if (j->type != urdf::Joint::PRISMATIC && j->type != urdf::Joint::REVOLUTE) {
          throw std::runtime_error(arm_.file + ": finger joint '" + name + "' is " + typeName(j->type) +
                                   "; fingers must be prismatic (sliding) or revolute (hinged)");
        }
        // a finger moves with the hand: its parent link is the tool, lies below it, or is rigidly joined to it
        // (the links above the tool up to the last moving joint)
        std::set<std::string> hand;
        for (const urdf::Link* l = arm_.model->getLink(spec_.tool).get(); l != nullptr;) {
          hand.insert(l->name);
          if (!l->parent_joint || l->parent_joint->type != urdf::Joint::FIXED) break;
          l = arm_.model->getLink(l->parent_joint->parent_link_name).get();
        }
        bool on_hand = false;
        for (const urdf::Link* l = arm_.model->getLink(j->parent_link_name).get(); l != nullptr && !on_hand;
             l = l->parent_joint ? arm_.model->getLink(l->parent_joint->parent_link_name).get() : nullptr) {
          on_hand = l->name == spec_.tool || (l->name == j->parent_link_name && hand.count(l->name) != 0);
        }
        if (!on_hand) {
          throw std::runtime_error(arm_.file + ": finger joint '" + name + "' is not on the hand: its link '" +
                                   j->parent_link_name + "' is neither the tool link '" + spec_.tool +
                                   "', below it, nor rigidly joined to it");
        }
        if (std::find(named.begin(), named.end(), j.get()) != named.end()) {
          throw std::runtime_error(arm_.file + ": finger joint '" + name + "' is listed twice");
        }
        named.push_back(j.get());
      }
    } else {
      return;
    }
    for (const urdf::Joint* j : named) role_[j] = j->mimic ? Role::kFollower : Role::kFinger;
    for (const urdf::Joint* j : named) {
      if (!j->mimic) continue;
      const auto leader = src->model->getJoint(j->mimic->joint_name);
      if (!leader || role_.count(leader.get()) == 0 || role_.at(leader.get()) != Role::kFinger) {
        throw std::runtime_error(src->file + ": finger joint '" + j->name + "' mimics '" + j->mimic->joint_name +
                                 "', which is not a driven finger");
      }
    }
    // sliding and hinged joints that mimic a driven finger, or a joint that follows one, follow it (a
    // linkage's knuckles and tips)
    for (bool grew = true; grew;) {
      grew = false;
      for (const urdf::Joint* j : jointsOf(*src)) {
        if (role_.count(j) != 0 || !j->mimic) continue;
        if (j->type != urdf::Joint::PRISMATIC && j->type != urdf::Joint::REVOLUTE) continue;
        const auto leader = src->model->getJoint(j->mimic->joint_name);
        if (!leader || role_.count(leader.get()) == 0) continue;
        const Role r = role_.at(leader.get());
        if (r == Role::kFinger || r == Role::kFollower) {
          role_[j] = Role::kFollower;
          grew = true;
        }
      }
    }
  }

  // the joints a finger can be: sliding or hinged with limits, off the arm's chain
  std::vector<std::string> fingerCandidates() const {
    std::vector<std::string> out;
    for (const urdf::Joint* j : jointsOf(arm_)) {
      const bool kind = j->type == urdf::Joint::PRISMATIC || j->type == urdf::Joint::REVOLUTE;
      if (kind && role_.count(j) == 0) out.push_back(j->name);
    }
    std::sort(out.begin(), out.end());
    return out;
  }

  // joints below the base outside the chain: fixed ones merge, moving ones are locked
  void classifyOthers(const urdf::Link& link) {
    for (const auto& j : link.child_joints) {
      if (role_.count(j.get()) == 0) {
        if (j->type == urdf::Joint::FIXED) {
          role_[j.get()] = Role::kMerged;
        } else {
          role_[j.get()] = Role::kLocked;
          warn(arm_.file + ": joint '" + j->name + "' (" + typeName(j->type) +
               ") is neither in the chain nor a finger; locked at 0");
        }
      }
      if (const auto child = arm_.model->getLink(j->child_link_name)) classifyOthers(*child);
    }
  }

  void warnDroppedAncestors(const urdf::Link& base) {
    std::vector<std::string> dropped;
    std::set<const urdf::Link*> below;
    std::vector<const urdf::Link*> stack{&base};
    while (!stack.empty()) {
      const urdf::Link* l = stack.back();
      stack.pop_back();
      below.insert(l);
      for (const auto& c : l->child_links) stack.push_back(c.get());
    }
    std::vector<urdf::LinkSharedPtr> links;
    arm_.model->getLinks(links);
    for (const auto& l : links) {
      const bool has_content = (l->inertial && l->inertial->mass > 0) || !l->visual_array.empty() ||
                               !l->collision_array.empty();
      if (below.count(l.get()) == 0 && has_content) dropped.push_back(l->name);
    }
    std::sort(dropped.begin(), dropped.end());
    if (!dropped.empty()) {
      warn(arm_.file + ": links outside the base link '" + base.name + "' subtree are left out: " + joinNames(dropped));
    }
  }

  Role roleOf(const urdf::Joint& j) const {
    const auto it = role_.find(&j);
    return it == role_.end() ? Role::kMerged : it->second;
  }

  // adds a link (at t in body b) and what hangs from it
  void visit(const Source& src, const urdf::Link& link, int b, const Isometry3d& t) {
    addInertial(link, b, t);
    addGeoms(src, link, b, t);
    const bool is_tool = &src == &arm_ && link.name == spec_.tool;
    const bool is_gripper_tcp = &src == &gripper_ && link.name == "tcp";
    const Isometry3d offset = tcpOffset(spec_);
    if (is_tool) {
      tool_frame_body_ = b;
      tool_frame_ = t;
    }
    if ((is_tool && spec_.gripper != GripperMode::kWorkcell) || is_gripper_tcp) {
      bodies_[static_cast<std::size_t>(b)].tcp = is_tool ? t * offset : t;
      tcp_placed_ = true;
    }
    for (const auto& j : link.child_joints) {
      const auto child = src.model->getLink(j->child_link_name);
      if (!child) continue;
      const Isometry3d child_t = t * toIso(j->parent_to_joint_origin_transform);
      const Role role = roleOf(*j);
      if (role == Role::kMerged || role == Role::kLocked) {
        visit(src, *child, b, child_t);
        continue;
      }
      // a moving joint starts a body
      Body nb;
      nb.name = prefix_ + child->name;
      nb.head_link = child->name;
      nb.source = &src;
      nb.pose = child_t;
      nb.frame = bodies_[static_cast<std::size_t>(b)].frame * child_t;
      nb.joint = j.get();
      nb.finger = role == Role::kFinger || role == Role::kFollower;
      if (nb.finger) ordered_fingers_.emplace_back(j.get(), role);
      bodies_.push_back(std::move(nb));
      const int nb_index = static_cast<int>(bodies_.size()) - 1;
      bodies_[static_cast<std::size_t>(b)].children.push_back(nb_index);
      body_of_[j.get()] = nb_index;
      visit(src, *child, nb_index, Isometry3d::Identity());
    }
    // the shipped gripper hangs from the tool frame moved by the tcp offset
    if (is_tool && spec_.gripper == GripperMode::kWorkcell) visit(gripper_, *gripper_.model->getRoot(), b, t * offset);
  }

  void addInertial(const urdf::Link& link, int b, const Isometry3d& t) {
    if (!link.inertial || link.inertial->mass <= 0) return;
    const auto& in = *link.inertial;
    const Isometry3d frame = t * toIso(in.origin);
    Matrix3d tensor;
    tensor << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    Inertial i;
    i.mass = in.mass;
    i.com = frame.translation();
    i.inertia = frame.rotation() * tensor * frame.rotation().transpose();
    bodies_[static_cast<std::size_t>(b)].inertial.add(i);
  }

  std::string rgbaOf(const Source& src, const urdf::Visual& vis) const {
    urdf::MaterialSharedPtr mat = vis.material;
    if (!mat && !vis.material_name.empty()) mat = src.model->getMaterial(vis.material_name);
    if (!mat || mat->color.a <= 0) return "0.7 0.7 0.7 1";
    const auto& c = mat->color;
    return num(c.r) + " " + num(c.g) + " " + num(c.b) + " " + num(c.a);
  }

  // type/size of a geom, with the box half sizes (and centre) that wrap it
  Geom shapeOf(const Source& src, const urdf::Geometry& g, const Isometry3d& pose, const std::string& link,
               const std::string& uri_path) {
    Geom out;
    out.pose = pose;
    out.site_pose = pose;
    const double m = kTouchMargin;
    switch (g.type) {
      case urdf::Geometry::BOX: {
        const auto& s = static_cast<const urdf::Box&>(g);
        out.shape = "type=\"box\" size=\"" + vec3(s.dim.x / 2, s.dim.y / 2, s.dim.z / 2) + "\"";
        out.site_size = vec3(s.dim.x / 2 + m, s.dim.y / 2 + m, s.dim.z / 2 + m);
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& s = static_cast<const urdf::Cylinder&>(g);
        out.shape = "type=\"cylinder\" size=\"" + num(s.radius) + " " + num(s.length / 2) + "\"";
        out.site_size = vec3(s.radius + m, s.radius + m, s.length / 2 + m);
        break;
      }
      case urdf::Geometry::SPHERE: {
        const auto& s = static_cast<const urdf::Sphere&>(g);
        out.shape = "type=\"sphere\" size=\"" + num(s.radius) + "\"";
        out.site_size = vec3(s.radius + m, s.radius + m, s.radius + m);
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& s = static_cast<const urdf::Mesh&>(g);
        const std::array<double, 3> scale{s.scale.x, s.scale.y, s.scale.z};
        const std::string asset = meshes_.add(uri_path, scale, link);
        out.shape = "type=\"mesh\" mesh=\"" + asset + "\"";
        const MeshBounds& bb = meshes_.bounds(asset);
        Vector3d centre, half;
        for (int k = 0; k < 3; ++k) {
          const auto ku = static_cast<std::size_t>(k);
          centre[k] = 0.5 * (bb.lo[ku] + bb.hi[ku]) * scale[ku];
          half[k] = 0.5 * std::abs(bb.hi[ku] - bb.lo[ku]) * std::abs(scale[ku]) + m;
        }
        out.site_size = vec3(half.x(), half.y(), half.z());
        out.site_pose = pose * Eigen::Translation3d(centre);
        break;
      }
      default:
        throw std::runtime_error(src.file + ": link '" + link + "' has a geometry type MuJoCo cannot take");
    }
    return out;
  }

  void addGeoms(const Source& src, const urdf::Link& link, int b, const Isometry3d& t) {
    Body& body = bodies_[static_cast<std::size_t>(b)];
    std::vector<Geom> collisions;
    for (const auto& col : link.collision_array) {
      if (!col || !col->geometry) continue;
      std::string path;
      if (col->geometry->type == urdf::Geometry::MESH) {
        const auto& mesh = static_cast<const urdf::Mesh&>(*col->geometry);
        path = resolveMeshUri(mesh.filename, src.file, link.name, spec_.packages);
        const MeshFormat format = meshFormat(path);
        if (!format.readable && format.name != "COLLADA") {
          throw std::runtime_error(src.file + ": link '" + link.name + "': collision mesh '" + mesh.filename + "' is " +
                                   format.name + ", which MuJoCo cannot read; convert it to STL or OBJ");
        }
      }
      // a COLLADA collision mesh is read through Assimp, all its meshes as one
      collisions.push_back(shapeOf(src, *col->geometry, t * toIso(col->origin), link.name, path));
    }
    bool fallback = false;
    for (const auto& vis : link.visual_array) {
      if (!vis || !vis->geometry) continue;
      std::string path;
      if (vis->geometry->type == urdf::Geometry::MESH) {
        const auto& mesh = static_cast<const urdf::Mesh&>(*vis->geometry);
        path = resolveMeshUri(mesh.filename, src.file, link.name, spec_.packages);
        const MeshFormat format = meshFormat(path);
        std::string unreadable = format.name + ", which MuJoCo cannot read";
        if (format.name == "COLLADA") {
          // read through Assimp: each of its meshes a geom, in its material's colour (else the URDF's)
          const std::array<double, 3> scale{mesh.scale.x, mesh.scale.y, mesh.scale.z};
          try {
            for (const auto& [asset, colour] : meshes_.addCollada(path, scale, link.name, false)) {
              Geom g;
              g.shape = "type=\"mesh\" mesh=\"" + asset + "\"";
              g.pose = t * toIso(vis->origin);
              g.rgba = colour ? *colour : rgbaOf(src, *vis);
              body.visuals.push_back(std::move(g));
            }
            continue;
          } catch (const std::runtime_error& e) {
            const std::string what = e.what();
            unreadable = "COLLADA that " + std::string(what.find("no triangles") != std::string::npos
                                                            ? "holds no triangles"
                                                            : "Assimp could not read");
          }
        }
        if (!format.readable) {
          // shown with the collision geometry instead, one warning per mesh file
          if (warned_meshes_.insert(path).second) {
            warn(src.file + ": link '" + link.name + "': visual mesh '" + mesh.filename + "' is " + unreadable +
                 "; shown with its collision geometry");
          }
          if (!fallback) {
            for (Geom g : collisions) {
              g.rgba = rgbaOf(src, *vis);
              body.visuals.push_back(std::move(g));
            }
          }
          fallback = true;
          continue;
        }
      }
      Geom g = shapeOf(src, *vis->geometry, t * toIso(vis->origin), link.name, path);
      g.rgba = rgbaOf(src, *vis);
      body.visuals.push_back(std::move(g));
    }
    for (auto& g : collisions) body.collisions.push_back(std::move(g));
  }

  // every body needs mass; MuJoCo needs positive principal moments obeying A + B >= C
  void finishInertials() {
    for (auto& body : bodies_) {
      Inertial& in = body.inertial;
      const std::string& file = body.source->file;
      if (in.mass <= 0) {
        // MuJoCo refuses a body without mass whose geoms carry none either (ours are massless), even a
        // fixed one: "body mass is too small"
        warn(file + ": link '" + body.head_link + "' " + (body.joint != nullptr ? "moves but has" : "has") +
             " no mass; given " + num(kTinyMass) + " kg and " + num(kTinyInertia) + " kg m^2");
        in.mass = kTinyMass;
        in.com = Vector3d::Zero();
        in.inertia = kTinyInertia * Matrix3d::Identity();
        continue;
      }
      if (in.mass <= 0) continue;
      const Eigen::SelfAdjointEigenSolver<Matrix3d> eig(in.inertia);
      Vector3d e = eig.eigenvalues();  // ascending
      const bool bad = e[0] <= 1e-12 || e[0] + e[1] < e[2] * (1 - 1e-9);
      if (!bad) continue;
      const Vector3d before = e;
      const double floor = std::max(kRepairRatio * e[2], 0.4 * in.mass * kRepairRadius * kRepairRadius);
      // raising to a floor and lifting the two smaller moments keep the order, so the axes still match
      for (int k = 0; k < 3; ++k) e[k] = std::max(e[k], floor);
      if (e[0] + e[1] < e[2]) {
        const double lift = 0.5 * (e[2] - e[0] - e[1]) + 1e-6 * e[2];
        e[0] += lift;
        e[1] += lift;
      }
      const Matrix3d v = eig.eigenvectors();
      in.inertia = v * e.asDiagonal() * v.transpose();
      warn(file + ": link '" + body.head_link + "': inertia with principal moments " +
           vec3(before[0], before[1], before[2]) + " is not physical; repaired to " + vec3(e[0], e[1], e[2]));
    }
  }

  // the mass a joint's body carries and its inertia about the joint origin, at q = 0
  void carried(int b, const Vector3d& origin, double& mass, double& inertia) const {
    const Body& body = bodies_[static_cast<std::size_t>(b)];
    const Inertial& in = body.inertial;
    if (in.mass > 0) {
      const Vector3d c = body.frame * in.com;
      mass += in.mass;
      inertia += in.mass * (c - origin).squaredNorm() + 0.5 * in.inertia.trace();
    }
    for (int c : body.children) carried(c, origin, mass, inertia);
  }

  struct Limits {
    double lower, upper, velocity, effort;
    bool limited;
  };

  Limits limitsOf(const urdf::Joint& j, const std::string& file) {
    const bool slide = j.type == urdf::Joint::PRISMATIC;
    Limits l{-std::numbers::pi, std::numbers::pi, 0, 0, j.type != urdf::Joint::CONTINUOUS && j.limits != nullptr};
    if (l.limited) {
      l.lower = j.limits->lower;
      l.upper = j.limits->upper;
      if (!(l.lower < l.upper)) {
        throw std::runtime_error(file + ": joint '" + j.name + "' has an empty range [" + num(l.lower) + ", " +
                                 num(l.upper) + "]");
      }
    }
    l.velocity = j.limits ? j.limits->velocity : 0;
    l.effort = j.limits ? j.limits->effort : 0;
    const std::string unit_v = slide ? " m/s" : " rad/s";
    const std::string unit_e = slide ? " N" : " N m";
    if (!(l.velocity > 0)) {
      l.velocity = slide ? kDefaultSlideVelocity : kDefaultHingeVelocity;
      warn(file + ": joint '" + j.name + "' has no velocity limit; using " + num(l.velocity) + unit_v);
    }
    if (!(l.effort > 0)) {
      l.effort = slide ? kDefaultSlideEffort : kDefaultHingeEffort;
      warn(file + ": joint '" + j.name + "' has no effort limit; using " + num(l.effort) + unit_e);
    }
    return l;
  }

  void emitJoint(std::ostringstream& os, const Body& body, const std::string& ind) {
    const urdf::Joint& j = *body.joint;
    const std::string& file = body.source->file;
    const bool slide = j.type == urdf::Joint::PRISMATIC;
    const Limits l = limitsOf(j, file);
    limits_[&j] = l;
    double mass = 0, inertia = 0;
    carried(body_of_.at(&j), body.frame.translation(), mass, inertia);
    const double urdf_damping = j.dynamics ? j.dynamics->damping : 0.0;
    double armature = kSlideArmature, damping = urdf_damping;
    const auto role = role_.find(&j);
    const bool finger = role != role_.end() && (role->second == Role::kFinger || role->second == Role::kFollower);
    if (slide) {
      if (!(damping > 0)) damping = 2 * std::sqrt(l.effort / kFingerForceTravel * (mass + armature));
    } else if (finger) {
      // a hinged finger: light armature, and its servo critically damped about what it carries
      armature = std::max(kMinFingerArmature, kHingeArmatureShare * inertia);
      if (!(damping > 0)) damping = 2 * std::sqrt(l.effort / kFingerTorqueTurn * (inertia + armature));
    } else {
      armature = std::max(kMinHingeArmature, kHingeArmatureShare * inertia);
      if (!(damping > 0)) damping = kHingeDampingRate * (inertia + armature);
    }
    const double friction = j.dynamics ? j.dynamics->friction : 0.0;
    os << ind << "<joint name=\"" << prefix_ << j.name << "\" type=\"" << (slide ? "slide" : "hinge")
       << "\" pos=\"0 0 0\" axis=\"" << vec3(j.axis.x, j.axis.y, j.axis.z) << "\" limited=\""
       << (l.limited ? "true" : "false") << "\"";
    if (l.limited) os << " range=\"" << num(l.lower) << " " << num(l.upper) << "\"";
    os << " damping=\"" << num(damping) << "\" armature=\"" << num(armature) << "\"";
    if (friction > 0.0) os << " frictionloss=\"" << num(friction) << "\"";
    os << "/>\n";
    if (j.mimic) {
      // y - y0 = a0 + a1 (x - x0): joint1 follows joint2 (both have qpos0 = 0)
      equalities_ << "  <joint name=\"" << prefix_ << j.name << "_mimic\" joint1=\"" << prefix_ << j.name
                  << "\" joint2=\"" << prefix_ << j.mimic->joint_name << "\" polycoef=\"" << num(j.mimic->offset) << " "
                  << num(j.mimic->multiplier) << " 0 0 0\"/>\n";
    }
  }

  void emitBody(std::ostringstream& os, int b, int depth) {
    Body& body = bodies_[static_cast<std::size_t>(b)];
    const std::string ind(static_cast<std::size_t>(depth) * 2, ' ');
    const std::string in2 = ind + "  ";
    os << ind << "<body name=\"" << body.name << "\" " << poseAttrs(body.pose) << ">\n";
    if (body.joint != nullptr) emitJoint(os, body, in2);
    const Inertial& in = body.inertial;
    if (in.mass > 0) {
      const Matrix3d& i = in.inertia;
      os << in2 << "<inertial pos=\"" << vec3(in.com.x(), in.com.y(), in.com.z()) << "\" mass=\"" << num(in.mass)
         << "\" fullinertia=\"" << num(i(0, 0)) << " " << num(i(1, 1)) << " " << num(i(2, 2)) << " " << num(i(0, 1))
         << " " << num(i(0, 2)) << " " << num(i(1, 2)) << "\"/>\n";
      out_.mass += in.mass;
    }
    // visuals never collide and carry no mass (inertials come from the urdf)
    int idx = 0;
    for (const auto& g : body.visuals) {
      os << in2 << "<geom name=\"" << body.name << "_visual" << idx++ << "\" " << g.shape << " " << poseAttrs(g.pose)
         << " contype=\"0\" conaffinity=\"0\" group=\"1\" mass=\"0\" rgba=\"" << g.rgba << "\"/>\n";
    }
    // collision geoms: pads squeeze parts, other links only push parts (hidden group 3)
    idx = 0;
    std::string touch_site;
    for (const auto& g : body.collisions) {
      const std::string gname = body.name + "_collision" + std::to_string(idx++);
      if (body.finger) {
        os << in2 << "<geom name=\"" << gname << "\" " << g.shape << " " << poseAttrs(g.pose) << " contype=\""
           << contact_bits::kPad << "\" conaffinity=\"" << contact_bits::kPadAffinity << "\" group=\"3\" mass=\"0\" priority=\"1\" condim=\"4\" friction=\""
           << kPadFriction << "\" solref=\"" << kPadSolref << "\" solimp=\"" << kPadSolimp
           << "\" rgba=\"0.9 0.2 0.2 0.4\"/>\n";
        // the touch site wraps the first pad so that its contacts fall inside the site volume
        if (touch_site.empty()) {
          touch_site = prefix_ + stripJointSuffix(body.joint->name) + "_touch";
          os << in2 << "<site name=\"" << touch_site << "\" type=\"box\" size=\"" << g.site_size << "\" "
             << poseAttrs(g.site_pose) << " group=\"4\" rgba=\"0 1 0 0.2\"/>\n";
        }
      } else {
        os << in2 << "<geom name=\"" << gname << "\" " << g.shape << " " << poseAttrs(g.pose) << " contype=\""
           << contact_bits::kArm << "\" conaffinity=\"" << contact_bits::kArmAffinity << "\" group=\"3\" mass=\"0\" condim=\"3\" rgba=\"0.5 0.5 0.5 0.3\"/>\n";
      }
    }
    if (body.finger && touch_site.empty() && !padBelow(body)) {
      // a linkage's pad may sit on a link below the driven one (its tip); a finger needs one somewhere
      throw std::runtime_error(body.source->file + ": finger link '" + body.head_link +
                               "' has no collision geometry for its pad, nor a finger link below it that has");
    }
    if (!touch_site.empty()) {
      out_.touch_sensors.push_back(touch_site);
      touch_sensors_ << "  <touch name=\"" << touch_site << "\" site=\"" << touch_site << "\"/>\n";
    }
    if (body.tcp) {
      os << in2 << "<site name=\"" << prefix_ << "tcp\" " << poseAttrs(*body.tcp)
         << " size=\"0.006\" group=\"2\" rgba=\"1 0 1 0.8\"/>\n";
    }
    for (int c : body.children) emitBody(os, c, depth + 1);
    os << ind << "</body>\n";
  }

  // whether a finger body below `body` (a follower of its linkage) carries collision geometry
  bool padBelow(const Body& body) const {
    for (int c : body.children) {
      const Body& child = bodies_[static_cast<std::size_t>(c)];
      if (child.finger && (!child.collisions.empty() || padBelow(child))) return true;
    }
    return false;
  }

  // arm joint: raw torque motor, the controller does pd + gravity compensation
  void emitArmActuator(const urdf::Joint& j) {
    const Limits& l = limits_.at(&j);
    const std::string jname = prefix_ + j.name;
    detail::addArmJoint(out_, actuators_, sensors_, jname, l.velocity, l.effort, l.lower, l.upper);
  }

  // finger: force-limited position servo so it squeezes parts by friction; followers only follow
  void emitFingerActuator(const urdf::Joint& j, Role role) {
    if (role != Role::kFinger) return;
    const Limits& l = limits_.at(&j);
    const std::string jname = prefix_ + j.name;
    const std::string aname = prefix_ + stripJointSuffix(j.name);
    const bool hinge = j.type == urdf::Joint::REVOLUTE;
    actuators_ << "  <position name=\"" << aname << "\" joint=\"" << jname << "\" kp=\""
               << num(l.effort / (hinge ? kFingerTorqueTurn : kFingerForceTravel)) << "\" ctrllimited=\"true\" ctrlrange=\"" << num(l.lower) << " "
               << num(l.upper) << "\" forcelimited=\"true\" forcerange=\"" << num(-l.effort) << " " << num(l.effort)
               << "\"/>\n";
    out_.finger_joints.push_back(jname);
    out_.finger_actuators.push_back(aname);
    out_.finger_velocity_limits.push_back(l.velocity);
    out_.finger_effort_limits.push_back(l.effort);
    out_.finger_lower_limits.push_back(l.lower);
    out_.finger_upper_limits.push_back(l.upper);
  }

  const RobotModelSpec& spec_;
  std::string prefix_;
  Source arm_;
  Source gripper_;
  MeshLibrary meshes_;
  RobotMjcf out_;
  std::vector<const urdf::Joint*> chain_;
  std::map<const urdf::Joint*, Role> role_;
  std::map<const urdf::Joint*, int> body_of_;
  std::map<const urdf::Joint*, Limits> limits_;
  std::vector<std::pair<const urdf::Joint*, Role>> ordered_fingers_;
  std::vector<Body> bodies_;
  std::set<std::string> warned_meshes_;
  int tool_frame_body_ = 0;                      // the body the tool link is merged into
  Isometry3d tool_frame_ = Isometry3d::Identity();  // the tool link's frame in that body
  bool tcp_placed_ = false;
  std::ostringstream actuators_;
  std::ostringstream sensors_;
  std::ostringstream touch_sensors_;
  std::ostringstream equalities_;
};

}  // namespace

RobotMjcf importUrdfRobot(const RobotModelSpec& spec, const std::string& prefix, const MountPose& mount,
                          const std::string& models_dir) {
  return UrdfImporter(spec, prefix, models_dir).run(mount);
}

}  // namespace workcell::robot::detail
