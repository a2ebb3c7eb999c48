#include "workcell/human/body.hpp"

#include <tuple>

#include <Eigen/Geometry>

#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "geometry.hpp"
#include "workcell/human/floor_map.hpp"
#include "workcell/mujoco/mjcf_text.hpp"

namespace workcell::human {

using namespace detail;

namespace {

using mujoco::mjcf::num;

std::string vec(double a, double b, double c) { return mujoco::mjcf::vec3(a, b, c); }

}  // namespace

std::string humanToMjcf(const std::string& name, const std::array<double, 3>& start, double yaw) {
  const std::string skin = "0.87 0.69 0.56 1", shirt = "0.2 0.45 0.7 1", trousers = "0.2 0.22 0.3 1";
  const std::string bits = "contype=\"" + std::to_string(human_contact_bits::kHuman) +
                           "\" conaffinity=\"" + std::to_string(human_contact_bits::kHumanAffinity) +
                           "\" condim=\"3\"";
  const double qw = std::cos(yaw / 2), qz = std::sin(yaw / 2);
  const std::string quat = num(qw) + " 0 0 " + num(qz);
  const double pz = start[2] + HumanProxy::kPelvisHeight;
  auto capsule = [&](const std::string& part, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                     double r, const std::string& rgba) {
    return "      <geom name=\"" + name + "_" + part + "\" type=\"capsule\" fromto=\"" +
           vec(a.x(), a.y(), a.z()) + " " + vec(b.x(), b.y(), b.z()) + "\" size=\"" + num(r) + "\" " +
           bits + " rgba=\"" + rgba + "\"/>\n";
  };
  std::ostringstream os;
  // the root carries the whole body except the hand; the arms hang fixed from the shoulders
  os << "    <body name=\"" << name << "\" mocap=\"true\" pos=\"" << vec(start[0], start[1], pz)
     << "\" quat=\"" << quat << "\">\n"
     << capsule("torso", {0, 0, 0.05}, {0, 0, 0.45}, 0.14, shirt)
     << "      <geom name=\"" << name << "_head\" type=\"sphere\" pos=\"0 0 0.64\" size=\"0.1\" " << bits
     << " rgba=\"" << skin << "\"/>\n"
     << capsule("leg_left", {0, 0.09, -0.05}, {0, 0.09, -0.9}, 0.065, trousers)
     << capsule("leg_right", {0, -0.09, -0.05}, {0, -0.09, -0.9}, 0.065, trousers)
     << capsule("upper_arm_left", {0, kShoulderY, kShoulderZ}, {0, 0.22, 0.14}, 0.045, shirt)
     << capsule("lower_arm_left", {0, 0.22, 0.14}, {0.05, 0.22, -0.12}, 0.04, skin)
     << "    </body>\n";
  // the working (right) arm: upper arm and forearm are mocap bodies of their own, posed each step from
  // the shoulder to wherever the hand is (HumanProxy::setPose), each a capsule along its local z
  const Eigen::Vector3d origin(start[0], start[1], pz);
  for (const auto& [segment, length, radius, rgba] :
       {std::tuple<std::string, double, double, std::string>{"upper_arm_right", HumanProxy::kUpperArm, 0.045, shirt},
        std::tuple<std::string, double, double, std::string>{"lower_arm_right", HumanProxy::kForearm, 0.04, skin}}) {
    os << "    <body name=\"" << name << "_" << segment << "\" mocap=\"true\" pos=\""
       << vec(origin.x(), origin.y(), origin.z()) << "\">\n"
       << "      <geom name=\"" << name << "_" << segment << "\" type=\"capsule\" fromto=\"0 0 0 0 0 " << num(length)
       << "\" size=\"" << num(radius) << "\" " << bits << " rgba=\"" << rgba << "\"/>\n"
       << "    </body>\n";
  }
  const Eigen::Vector3d hand = Eigen::Vector3d(start[0], start[1], pz) + rotZ(yaw, kHandRest);
  os << "    <body name=\"" << name << "_hand\" mocap=\"true\" pos=\"" << vec(hand.x(), hand.y(), hand.z())
     << "\" quat=\"" << quat << "\">\n"
     << "      <geom name=\"" << name << "_hand\" type=\"sphere\" size=\"" << num(kHandRadius) << "\" "
     << bits << " rgba=\"" << skin << "\"/>\n"
     << "      <site name=\"" << name << "_hand\" size=\"0.005\" group=\"4\"/>\n"
     << "    </body>\n";
  return os.str();
}

std::string humanWeldsMjcf(const std::string& name, const std::vector<std::string>& parts) {
  // mocap bodies have no velocity, so the weld damps the carried part against the walk; a stiff,
  // slightly underdamped reference (2 timesteps, ratio 0.7) keeps that lag near 5 mm at 1.2 m/s
  std::string out;
  for (const auto& p : parts) {
    out += "    <weld name=\"" + name + "_holds_" + p + "\" body1=\"" + name + "_hand\" body2=\"" + p +
           "\" active=\"false\" solref=\"0.004 0.7\"/>\n";
  }
  return out;
}

// ---------------------------------------------------------------------------------------------------
// HumanProxy

HumanProxy::HumanProxy(const mjModel* m, const std::string& name, double walk_speed)
    : model_(m), name_(name), walk_speed_(walk_speed) {
  if (m == nullptr) throw std::runtime_error("HumanProxy '" + name + "': null model");
  if (!(walk_speed > 0)) throw std::runtime_error("HumanProxy '" + name + "': walk speed must be positive");
  root_body_ = mj_name2id(m, mjOBJ_BODY, name.c_str());
  hand_body_ = mj_name2id(m, mjOBJ_BODY, (name + "_hand").c_str());
  if (root_body_ < 0) throw std::runtime_error("HumanProxy: model has no body '" + name + "'");
  if (hand_body_ < 0) throw std::runtime_error("HumanProxy: model has no body '" + name + "_hand'");
  root_mocap_ = m->body_mocapid[root_body_];
  hand_mocap_ = m->body_mocapid[hand_body_];
  // the working arm's segments (a model without them keeps the hand alone)
  for (auto [segment, id] : {std::pair<const char*, int*>{"_upper_arm_right", &upper_mocap_},
                             std::pair<const char*, int*>{"_lower_arm_right", &forearm_mocap_}}) {
    const int body = mj_name2id(m, mjOBJ_BODY, (name + segment).c_str());
    *id = body >= 0 ? m->body_mocapid[body] : -1;
  }
  if (root_mocap_ < 0) throw std::runtime_error("HumanProxy: body '" + name + "' is not a mocap body");
  if (hand_mocap_ < 0) throw std::runtime_error("HumanProxy: body '" + name + "_hand' is not a mocap body");
  // welds named "<name>_holds_<part>" from the hand to a part
  const std::string prefix = name + "_holds_";
  for (int i = 0; i < m->neq; ++i) {
    const char* n = mj_id2name(m, mjOBJ_EQUALITY, i);
    if (n == nullptr || std::strncmp(n, prefix.c_str(), prefix.size()) != 0) continue;
    if (m->eq_type[i] != mjEQ_WELD || m->eq_obj1id[i] != hand_body_) {
      throw std::runtime_error("HumanProxy: equality '" + std::string(n) + "' is not a weld from '" + name +
                               "_hand'");
    }
    welds_[mj_id2name(m, mjOBJ_BODY, m->eq_obj2id[i])] = i;
  }
  floor_ = floorMapOf(m);
}

std::vector<int> HumanProxy::bodies() const {
  std::vector<int> out{root_body_, hand_body_};
  for (const char* segment : {"_upper_arm_right", "_lower_arm_right"}) {
    const int b = mj_name2id(model_, mjOBJ_BODY, (name_ + segment).c_str());
    if (b >= 0) out.push_back(b);
  }
  return out;
}

int HumanProxy::weldFor(const std::string& part) const {
  const auto it = welds_.find(part);
  return it == welds_.end() ? -1 : it->second;
}

HumanPose HumanProxy::pose(const mjData* d) const {
  HumanPose p;
  const mjtNum* r = d->mocap_pos + 3 * root_mocap_;
  const mjtNum* q = d->mocap_quat + 4 * root_mocap_;
  const mjtNum* h = d->mocap_pos + 3 * hand_mocap_;
  p.root = {r[0], r[1], r[2]};
  p.yaw = wrapAngle(2.0 * std::atan2(q[3], q[0]));
  p.hand = {h[0], h[1], h[2]};
  return p;
}

void HumanProxy::setPose(mjData* d, const HumanPose& p) const {
  mjtNum* r = d->mocap_pos + 3 * root_mocap_;
  mjtNum* h = d->mocap_pos + 3 * hand_mocap_;
  for (int i = 0; i < 3; ++i) {
    r[i] = p.root[i];
    h[i] = p.hand[i];
  }
  // the hand turns with the body so a held part turns with it
  const mjtNum quat[4] = {std::cos(p.yaw / 2), 0, 0, std::sin(p.yaw / 2)};
  std::memcpy(d->mocap_quat + 4 * root_mocap_, quat, sizeof(quat));
  std::memcpy(d->mocap_quat + 4 * hand_mocap_, quat, sizeof(quat));
  if (upper_mocap_ < 0 || forearm_mocap_ < 0) return;
  const ArmPose arm = armPose(p);
  auto place = [d](int mocap, const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
    const Eigen::Vector3d dir = to - from;
    const Eigen::Quaterniond q = dir.norm() > 1e-9 ? Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), dir)
                                                   : Eigen::Quaterniond::Identity();
    for (int i = 0; i < 3; ++i) d->mocap_pos[3 * mocap + i] = from[i];
    const mjtNum wxyz[4] = {q.w(), q.x(), q.y(), q.z()};
    std::memcpy(d->mocap_quat + 4 * mocap, wxyz, sizeof(wxyz));
  };
  place(upper_mocap_, arm.shoulder, arm.elbow);
  place(forearm_mocap_, arm.elbow_end, arm.wrist);
}

HumanProxy::ArmPose HumanProxy::armPose(const HumanPose& p) {
  // two segments from the shoulder to the hand, the elbow on the circle where they meet, bent down and a
  // little out (away from the body): the analytic solution of a two-link arm
  ArmPose a;
  a.shoulder = shoulder(p);
  a.wrist = p.hand;
  const Eigen::Vector3d reach = a.wrist - a.shoulder;
  const double d = reach.norm();
  const Eigen::Vector3d n = d > 1e-9 ? Eigen::Vector3d(reach / d) : Eigen::Vector3d(0, 0, -1);
  const Eigen::Vector3d out = rotZ(p.yaw, Eigen::Vector3d(0, -1, 0));
  Eigen::Vector3d pole = Eigen::Vector3d(0, 0, -1) + 0.3 * out;
  pole -= pole.dot(n) * n;
  if (pole.norm() < 1e-6) pole = out - out.dot(n) * n;
  pole.normalize();
  const double lo = std::abs(kUpperArm - kForearm) + 1e-6, hi = kUpperArm + kForearm;
  if (d >= hi) {
    // out of the arm's length (a leaning reach): straight, the forearm ending at the hand
    a.elbow = a.shoulder + kUpperArm * n;
    a.elbow_end = a.wrist - kForearm * n;
    return a;
  }
  const double dc = std::max(d, lo);
  const double along = (kUpperArm * kUpperArm - kForearm * kForearm + dc * dc) / (2 * dc);
  const double up = std::sqrt(std::max(0.0, kUpperArm * kUpperArm - along * along));
  a.elbow = a.shoulder + along * n + up * pole;
  a.elbow_end = a.elbow;
  return a;
}

Eigen::Vector3d HumanProxy::shoulder(const HumanPose& p) {
  return p.root + rotZ(p.yaw, Eigen::Vector3d(0, -kShoulderY, kShoulderZ));
}

Eigen::Vector3d HumanProxy::rootPosition(const mjData* d) const {
  const mjtNum* r = d->mocap_pos + 3 * root_mocap_;
  return {r[0], r[1], r[2]};
}

std::vector<Eigen::Vector3d> HumanProxy::bodyPoints(const mjData* d) const {
  const HumanPose p = pose(d);
  auto at = [&](double x, double y, double z) { return Eigen::Vector3d(p.root + rotZ(p.yaw, {x, y, z})); };
  const Eigen::Vector3d sh = shoulder(p);
  // the right arm is sampled on the line from the shoulder to wherever the hand is
  return {p.root,
          at(0, 0, 0.25),
          at(0, 0, 0.45),
          at(0, 0, 0.64),
          at(0, kShoulderY, kShoulderZ),
          at(0, 0.22, 0.14),
          at(0.05, 0.22, -0.12),
          sh,
          sh + (p.hand - sh) / 3.0,
          sh + 2.0 * (p.hand - sh) / 3.0,
          p.hand,
          at(0, 0.09, -0.5),
          at(0, -0.09, -0.5)};
}

}  // namespace workcell::human
