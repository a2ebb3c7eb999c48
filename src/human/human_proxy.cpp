#include "workcell/mujoco/mjcf_text.hpp"
#include "workcell/human/human_proxy.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace workcell::sim {
namespace {

// table footprint (centred at the origin) and the walking clearance around it
constexpr double kTableHalfX = 0.8;
constexpr double kTableHalfY = 0.4;
constexpr double kTableTop = 0.75;
constexpr double kClearance = 0.35;
constexpr double kWalkHalfX = kTableHalfX + kClearance;
constexpr double kWalkHalfY = kTableHalfY + kClearance;

// body geometry in the root frame (x forward, y left, z up, origin at the pelvis)
constexpr double kHandRadius = 0.04;
constexpr double kShoulderY = 0.2;
constexpr double kShoulderZ = 0.42;
const Eigen::Vector3d kHandRest(0.3, -0.2, 0.05);

// motion limits: leaning reach from the right shoulder, walking ramp, turning and hand speeds
constexpr double kReach = 1.1;
constexpr double kWalkAccel = 2.0;
constexpr double kTurnRate = 1.2;
constexpr double kMinTurn = 0.3;
constexpr double kHandSpeed = 0.5;
constexpr double kMinReach = 0.4;
constexpr double kNearDistance = 0.6;
constexpr double kGraspGap = 0.004;
constexpr double kPlaceGap = 0.002;
constexpr double kLift = 0.1;
constexpr double kWorkRadius = 0.05;
constexpr double kWorkPeriod = 1.0;

constexpr const char* kVfsName = "workcell_human_scene.xml";

using mjcf::num;

std::string vec(double a, double b, double c) { return mjcf::vec3(a, b, c); }

double minJerk(double tau) {
  tau = std::clamp(tau, 0.0, 1.0);
  return tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau);
}

double wrapAngle(double a) { return std::remainder(a, 2.0 * M_PI); }

Eigen::Vector3d rotZ(double yaw, const Eigen::Vector3d& v) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y(), v.z()};
}

// parses "x y" or "x y z"; nullopt on anything else
std::optional<Eigen::Vector3d> parseVec(const std::string& text, bool allow2, double z2) {
  std::istringstream in(text);
  std::vector<double> v;
  double x = 0;
  while (in >> x) v.push_back(x);
  if (!in.eof()) return std::nullopt;
  if (v.size() == 3) return Eigen::Vector3d(v[0], v[1], v[2]);
  if (v.size() == 2 && allow2) return Eigen::Vector3d(v[0], v[1], z2);
  return std::nullopt;
}

bool insideWalkArea(const Eigen::Vector2d& p, double eps = 1e-6) {
  return std::abs(p.x()) < kWalkHalfX - eps && std::abs(p.y()) < kWalkHalfY - eps;
}

// the closest point of the walking boundary to a point inside it
Eigen::Vector2d projectToBoundary(const Eigen::Vector2d& p) {
  const double dx = kWalkHalfX - std::abs(p.x());
  const double dy = kWalkHalfY - std::abs(p.y());
  if (dx < dy) return {std::copysign(kWalkHalfX, p.x() == 0 ? 1.0 : p.x()), p.y()};
  return {p.x(), std::copysign(kWalkHalfY, p.y() == 0 ? 1.0 : p.y())};
}

// liang-barsky clip against the open walking rectangle: true when the segment passes through it
bool crossesWalkArea(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  constexpr double eps = 1e-6;
  double t0 = 0, t1 = 1;
  const Eigen::Vector2d d = b - a;
  const double lo[2] = {-kWalkHalfX + eps, -kWalkHalfY + eps};
  const double hi[2] = {kWalkHalfX - eps, kWalkHalfY - eps};
  for (int i = 0; i < 2; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (a[i] <= lo[i] || a[i] >= hi[i]) return false;
      continue;
    }
    double ta = (lo[i] - a[i]) / d[i], tb = (hi[i] - a[i]) / d[i];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 >= t1) return false;
  }
  return t1 - t0 > 1e-9;
}

// shortest path around the walking rectangle: dijkstra over start, goal and its four corners
std::vector<Eigen::Vector2d> planPath(Eigen::Vector2d a, Eigen::Vector2d b) {
  std::vector<Eigen::Vector2d> out;
  if (insideWalkArea(a)) {
    a = projectToBoundary(a);
    out.push_back(a);
  }
  if (insideWalkArea(b)) b = projectToBoundary(b);
  const std::vector<Eigen::Vector2d> nodes = {a,
                                              b,
                                              {kWalkHalfX, kWalkHalfY},
                                              {-kWalkHalfX, kWalkHalfY},
                                              {-kWalkHalfX, -kWalkHalfY},
                                              {kWalkHalfX, -kWalkHalfY}};
  const int n = static_cast<int>(nodes.size());
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<int> prev(n, -1);
  std::vector<bool> done(n, false);
  dist[0] = 0;
  for (int it = 0; it < n; ++it) {
    int u = -1;
    for (int i = 0; i < n; ++i) {
      if (!done[i] && (u < 0 || dist[i] < dist[u])) u = i;
    }
    if (u < 0 || !std::isfinite(dist[u])) break;
    done[u] = true;
    for (int v = 0; v < n; ++v) {
      if (done[v] || crossesWalkArea(nodes[u], nodes[v])) continue;
      const double alt = dist[u] + (nodes[v] - nodes[u]).norm();
      if (alt < dist[v] - 1e-12) {
        dist[v] = alt;
        prev[v] = u;
      }
    }
  }
  std::vector<Eigen::Vector2d> rev;
  for (int v = 1; v > 0; v = prev[v]) rev.push_back(nodes[v]);
  out.insert(out.end(), rev.rbegin(), rev.rend());
  return out;
}

// the closest point of the table footprint, which the human faces after walking
Eigen::Vector2d nearestTablePoint(const Eigen::Vector2d& p) {
  return {std::clamp(p.x(), -kTableHalfX, kTableHalfX), std::clamp(p.y(), -kTableHalfY, kTableHalfY)};
}

// trapezoidal walking profile: distance covered after t of a walk of length len
double walkDistance(double len, double v, double t) {
  const double ramp = v / kWalkAccel;
  if (len < v * ramp) {
    const double half = std::sqrt(len / kWalkAccel);
    if (t <= half) return 0.5 * kWalkAccel * t * t;
    const double tt = std::min(t, 2 * half);
    return len - 0.5 * kWalkAccel * (2 * half - tt) * (2 * half - tt);
  }
  const double total = len / v + ramp;
  if (t <= ramp) return 0.5 * kWalkAccel * t * t;
  if (t >= total) return len;
  if (t >= total - ramp) return len - 0.5 * kWalkAccel * (total - t) * (total - t);
  return 0.5 * v * ramp + v * (t - ramp);
}

double walkDuration(double len, double v) {
  const double ramp = v / kWalkAccel;
  if (len < v * ramp) return 2 * std::sqrt(len / kWalkAccel);
  return len / v + ramp;
}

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
     << capsule("upper_arm_right", {0, -kShoulderY, kShoulderZ}, {0, -0.22, 0.14}, 0.045, shirt)
     << capsule("lower_arm_right", {0, -0.22, 0.14}, {kHandRest.x() - 0.05, kHandRest.y(), kHandRest.z()},
                0.04, skin)
     << "    </body>\n";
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

// ---------------------------------------------------------------------------------------------------
// HumanSkillRunner

namespace {

// one piece of motion with a nominal duration, or a zero-length weld event
struct Phase {
  enum class Kind { Walk, Turn, Reach, Work, Attach, Detach } kind = Kind::Reach;
  double nominal = 0;        // duration at pace 1 [s]
  HumanPose from;            // pose at the start
  Eigen::Vector2d to_xy{0, 0};      // walk end
  double to_yaw = 0;                // turn end
  Eigen::Vector3d to_hand{0, 0, 0}; // reach end
  Eigen::Vector3d hand_local{0, 0, 0};  // hand offset in the root frame while walking or turning
  std::string part;                 // attach / detach
};

HumanPose evaluate(const Phase& ph, double t, double walk_speed) {
  HumanPose p = ph.from;
  switch (ph.kind) {
    case Phase::Kind::Walk: {
      const Eigen::Vector2d a = ph.from.root.head<2>();
      const double len = (ph.to_xy - a).norm();
      const double s = len > 0 ? walkDistance(len, walk_speed, t) / len : 1.0;
      p.root.head<2>() = a + s * (ph.to_xy - a);
      p.hand = p.root + rotZ(p.yaw, ph.hand_local);
      break;
    }
    case Phase::Kind::Turn: {
      const double tau = ph.nominal > 0 ? t / ph.nominal : 1.0;
      p.yaw = ph.from.yaw + minJerk(tau) * wrapAngle(ph.to_yaw - ph.from.yaw);
      p.hand = p.root + rotZ(p.yaw, ph.hand_local);
      break;
    }
    case Phase::Kind::Reach: {
      const double tau = ph.nominal > 0 ? t / ph.nominal : 1.0;
      p.hand = ph.from.hand + minJerk(tau) * (ph.to_hand - ph.from.hand);
      break;
    }
    case Phase::Kind::Work: {
      // circles in the horizontal plane through the start point
      const double a = 2.0 * M_PI * t / kWorkPeriod;
      const Eigen::Vector3d c = ph.from.hand - rotZ(p.yaw, {kWorkRadius, 0, 0});
      p.hand = c + rotZ(p.yaw, {kWorkRadius * std::cos(a), kWorkRadius * std::sin(a), 0});
      break;
    }
    case Phase::Kind::Attach:
    case Phase::Kind::Detach:
      break;
  }
  return p;
}

HumanPose endPose(const Phase& ph, double walk_speed) { return evaluate(ph, ph.nominal, walk_speed); }

// what the planner tracks between skills: the pose, the held part and where parts were put
struct PlanState {
  HumanPose pose;
  std::string held;
  Eigen::Vector3d held_offset{0, 0, 0};  // part centre in the hand frame
  std::map<std::string, Eigen::Vector3d> moved;  // parts placed earlier in the sequence
};

}  // namespace

struct HumanSkillRunner::Impl {
  HumanProxy* proxy;
  std::vector<HumanSkill> skills;
  double pace;

  bool started = false;
  bool finished = false;
  size_t next_skill = 0;
  std::vector<Phase> phases;  // of the current skill
  size_t phase = 0;
  double phase_start = 0;
  PlanState state;

  const mjModel* m() const { return proxy->model(); }

  // world position of a site or body, with parts placed earlier in the plan overriding the data
  std::optional<Eigen::Vector3d> positionOf(const mjData* d, const std::string& name,
                                            const PlanState& st) const {
    if (const auto it = st.moved.find(name); it != st.moved.end()) return it->second;
    if (const int s = mj_name2id(m(), mjOBJ_SITE, name.c_str()); s >= 0) {
      return Eigen::Vector3d(d->site_xpos[3 * s], d->site_xpos[3 * s + 1], d->site_xpos[3 * s + 2]);
    }
    if (const int b = mj_name2id(m(), mjOBJ_BODY, name.c_str()); b >= 0) {
      return Eigen::Vector3d(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]);
    }
    return std::nullopt;
  }

  // half height of a part from its first geom
  std::optional<double> halfHeight(const std::string& part) const {
    const int b = mj_name2id(m(), mjOBJ_BODY, part.c_str());
    if (b < 0 || m()->body_geomnum[b] < 1) return std::nullopt;
    const int g = m()->body_geomadr[b];
    const mjtNum* size = m()->geom_size + 3 * g;
    switch (m()->geom_type[g]) {
      case mjGEOM_BOX: return size[2];
      case mjGEOM_CYLINDER:
      case mjGEOM_CAPSULE: return size[1];
      case mjGEOM_SPHERE: return size[0];
      default: return std::nullopt;
    }
  }

  // appends the walk (turn, straight, turn, ...) to goal and the final turn to face face_at
  void addWalk(std::vector<Phase>& out, PlanState& st, const Eigen::Vector2d& goal,
               const Eigen::Vector2d& face_at) const {
    const double v = proxy->walkSpeed();
    auto turnTo = [&](double yaw) {
      const double dyaw = wrapAngle(yaw - st.pose.yaw);
      if (std::abs(dyaw) < 1e-3) return;
      Phase ph;
      ph.kind = Phase::Kind::Turn;
      ph.from = st.pose;
      ph.to_yaw = st.pose.yaw + dyaw;
      ph.nominal = std::max(kMinTurn, std::abs(dyaw) / kTurnRate);
      ph.hand_local = rotZ(-st.pose.yaw, st.pose.hand - st.pose.root);
      out.push_back(ph);
      st.pose = endPose(ph, v);
    };
    for (const auto& wp : planPath(st.pose.root.head<2>(), goal)) {
      const Eigen::Vector2d d = wp - st.pose.root.head<2>();
      if (d.norm() < 1e-6) continue;
      turnTo(std::atan2(d.y(), d.x()));
      Phase ph;
      ph.kind = Phase::Kind::Walk;
      ph.from = st.pose;
      ph.to_xy = wp;
      ph.nominal = walkDuration(d.norm(), v);
      ph.hand_local = rotZ(-st.pose.yaw, st.pose.hand - st.pose.root);
      out.push_back(ph);
      st.pose = endPose(ph, v);
    }
    const Eigen::Vector2d f = face_at - st.pose.root.head<2>();
    if (f.norm() > 1e-6) turnTo(std::atan2(f.y(), f.x()));
  }

  // walks next to an on-table target when it is farther than the near distance
  void walkNear(std::vector<Phase>& out, PlanState& st, const Eigen::Vector3d& target) const {
    const Eigen::Vector2d t = target.head<2>();
    if ((t - st.pose.root.head<2>()).norm() <= kNearDistance) return;
    Eigen::Vector2d goal = insideWalkArea(t) ? projectToBoundary(t) : t;
    // off the table: stop short of it
    if (!insideWalkArea(t)) {
      const Eigen::Vector2d dir = (t - st.pose.root.head<2>()).normalized();
      goal = t - 0.4 * dir;
    }
    addWalk(out, st, goal, t);
  }

  void addReach(std::vector<Phase>& out, PlanState& st, const Eigen::Vector3d& to) const {
    Phase ph;
    ph.kind = Phase::Kind::Reach;
    ph.from = st.pose;
    ph.to_hand = to;
    ph.nominal = std::max(kMinReach, (to - st.pose.hand).norm() / kHandSpeed);
    out.push_back(ph);
    st.pose = endPose(ph, 0);
  }

  std::optional<std::string> checkReach(const PlanState& st, const Eigen::Vector3d& to,
                                        const std::string& what) const {
    const double dist = (to - HumanProxy::shoulder(st.pose)).norm();
    if (dist <= kReach) return std::nullopt;
    std::ostringstream os;
    os << std::setprecision(3) << what << " is too far to reach (" << dist << " m from the shoulder, limit "
       << kReach << " m)";
    return os.str();
  }

  std::string arg(const HumanSkill& s, const std::string& key) const {
    const auto it = s.args.find(key);
    return it == s.args.end() ? std::string() : it->second;
  }

  // expands one skill into phases from the plan state, advancing it; returns the failure reason
  std::optional<std::string> expand(const HumanSkill& s, const mjData* d, PlanState& st,
                                    std::vector<Phase>& out) const {
    const std::string where = "human '" + proxy->name() + "' " + s.type + ": ";
    if (s.type == "goto") {
      std::optional<Eigen::Vector3d> target;
      if (const auto to = arg(s, "to"); !to.empty()) {
        target = positionOf(d, to, st);
        if (!target) return where + "unknown site or body '" + to + "'";
      } else if (const auto pos = arg(s, "position"); !pos.empty()) {
        target = parseVec(pos, true, 0.0);
        if (!target) return where + "bad position '" + pos + "' (want \"x y\")";
      } else {
        return where + "needs 'to' or 'position'";
      }
      const Eigen::Vector2d t = target->head<2>();
      const Eigen::Vector2d goal = insideWalkArea(t) ? projectToBoundary(t) : t;
      // on-table targets are faced, floor targets face the table
      addWalk(out, st, goal, insideWalkArea(t) ? t : nearestTablePoint(goal));
      return std::nullopt;
    }
    if (s.type == "reach") {
      const auto pos = parseVec(arg(s, "position"), false, 0.0);
      if (!pos) return where + "needs 'position' \"x y z\"";
      if (auto r = checkReach(st, *pos, "position")) return where + *r;
      addReach(out, st, *pos);
      return std::nullopt;
    }
    if (s.type == "pick") {
      const std::string part = arg(s, "part");
      if (part.empty()) return where + "needs 'part'";
      if (!st.held.empty()) return where + "already holds '" + st.held + "'";
      if (proxy->weldFor(part) < 0) return where + "no weld '" + proxy->name() + "_holds_" + part + "'";
      const auto p = positionOf(d, part, st);
      const auto hh = halfHeight(part);
      if (!p || !hh) return where + "unknown part '" + part + "'";
      walkNear(out, st, *p);
      const Eigen::Vector3d grasp = *p + Eigen::Vector3d(0, 0, *hh + kHandRadius + kGraspGap);
      if (auto r = checkReach(st, grasp, "part '" + part + "'")) return where + *r;
      // approach from above so the hand does not push the part sideways
      addReach(out, st, grasp + Eigen::Vector3d(0, 0, 0.08));
      addReach(out, st, grasp);
      Phase at;
      at.kind = Phase::Kind::Attach;
      at.from = st.pose;
      at.part = part;
      out.push_back(at);
      st.held = part;
      st.held_offset = rotZ(-st.pose.yaw, *p - st.pose.hand);
      st.moved.erase(part);
      addReach(out, st, grasp + Eigen::Vector3d(0, 0, kLift));
      return std::nullopt;
    }
    if (s.type == "place") {
      const std::string part = arg(s, "part");
      if (part.empty()) return where + "needs 'part'";
      if (st.held != part) return where + "does not hold '" + part + "'";
      std::optional<Eigen::Vector3d> slot;
      if (const auto sl = arg(s, "slot"); !sl.empty()) {
        slot = positionOf(d, sl, st);
        if (!slot) return where + "unknown slot '" + sl + "'";
      } else if (const auto pos = arg(s, "position"); !pos.empty()) {
        slot = parseVec(pos, true, kTableTop);
        if (!slot) return where + "bad position '" + pos + "'";
      } else {
        return where + "needs 'slot' or 'position'";
      }
      const auto hh = halfHeight(part);
      if (!hh) return where + "unknown part '" + part + "'";
      walkNear(out, st, *slot);
      const Eigen::Vector3d rest_at = *slot + Eigen::Vector3d(0, 0, *hh + kPlaceGap);
      const Eigen::Vector3d hand = rest_at - rotZ(st.pose.yaw, st.held_offset);
      if (auto r = checkReach(st, hand, "slot")) return where + *r;
      addReach(out, st, hand + Eigen::Vector3d(0, 0, kLift));
      addReach(out, st, hand);
      Phase de;
      de.kind = Phase::Kind::Detach;
      de.from = st.pose;
      de.part = part;
      out.push_back(de);
      st.held.clear();
      st.moved[part] = rest_at;
      // up off the part, then back to the rest pose in front of the body
      addReach(out, st, hand + Eigen::Vector3d(0, 0, 0.08));
      addReach(out, st, st.pose.root + rotZ(st.pose.yaw, kHandRest));
      return std::nullopt;
    }
    if (s.type == "work") {
      const std::string text = arg(s, "duration");
      char* end = nullptr;
      const double dur = std::strtod(text.c_str(), &end);
      if (text.empty() || end == nullptr || *end != '\0' || !(dur >= 0)) {
        return where + "needs a non-negative 'duration', got '" + text + "'";
      }
      Phase ph;
      ph.kind = Phase::Kind::Work;
      ph.from = st.pose;
      ph.nominal = dur;
      out.push_back(ph);
      st.pose = endPose(ph, 0);
      return std::nullopt;
    }
    return where + "unknown skill type";
  }

  // the actual state: mocap pose, and the held part with its frozen relpose
  PlanState liveState(const mjData* d) const {
    PlanState st = state;
    st.pose = proxy->pose(d);
    st.moved.clear();
    if (!st.held.empty()) {
      const int w = proxy->weldFor(st.held);
      const mjtNum* rel = m()->eq_data + mjNEQDATA * w + 3;
      st.held_offset = {rel[0], rel[1], rel[2]};
    }
    return st;
  }

  void attach(mjModel* mm, const mjData* d, const std::string& part) {
    const int w = proxy->weldFor(part);
    const int b = mj_name2id(mm, mjOBJ_BODY, part.c_str());
    const mjtNum* hp = d->mocap_pos + 3 * proxy->handMocap();
    const mjtNum* hq = d->mocap_quat + 4 * proxy->handMocap();
    // the part pose from its free joint, which is current even before mj_forward
    mjtNum pp[3], pq[4];
    if (mm->body_jntnum[b] > 0 && mm->jnt_type[mm->body_jntadr[b]] == mjJNT_FREE) {
      const mjtNum* q = d->qpos + mm->jnt_qposadr[mm->body_jntadr[b]];
      mju_copy3(pp, q);
      mju_copy4(pq, q + 3);
    } else {
      mju_copy3(pp, d->xpos + 3 * b);
      mju_copy4(pq, d->xquat + 4 * b);
    }
    // eq_data of a weld (2.2.2): anchor[3] in body2, relpose pos[3] and quat[4] of body2 in body1, torquescale
    mjtNum* data = mm->eq_data + mjNEQDATA * w;
    mjtNum diff[3], inv[4];
    mju_sub3(diff, pp, hp);
    mju_negQuat(inv, hq);
    mju_zero3(data);
    mju_rotVecQuat(data + 3, diff, inv);
    mju_mulQuat(data + 6, inv, pq);
    mm->eq_active[w] = 1;
    state.held = part;
    state.held_offset = {data[3], data[4], data[5]};
  }

  void detach(mjModel* mm, const std::string& part) {
    mm->eq_active[proxy->weldFor(part)] = 0;
    state.held.clear();
  }
};

HumanSkillRunner::HumanSkillRunner(HumanProxy& proxy, std::vector<HumanSkill> skills, double pace)
    : impl_(std::make_unique<Impl>()) {
  impl_->proxy = &proxy;
  impl_->skills = std::move(skills);
  impl_->pace = pace > 0 ? pace : 1.0;
  // a part already welded to the hand counts as held
  for (int i = 0; i < proxy.model()->neq; ++i) {
    if (!proxy.model()->eq_active[i] || proxy.model()->eq_obj1id[i] != proxy.handBody()) continue;
    const char* n = mj_id2name(proxy.model(), mjOBJ_BODY, proxy.model()->eq_obj2id[i]);
    if (n != nullptr && proxy.weldFor(n) == i) impl_->state.held = n;
  }
}

HumanSkillRunner::~HumanSkillRunner() = default;
HumanSkillRunner::HumanSkillRunner(HumanSkillRunner&&) noexcept = default;
HumanSkillRunner& HumanSkillRunner::operator=(HumanSkillRunner&&) noexcept = default;

std::optional<double> HumanSkillRunner::estimate(const mjData* d, std::string* reason) const {
  PlanState st = impl_->liveState(d);
  double total = 0;
  for (const auto& s : impl_->skills) {
    std::vector<Phase> phases;
    if (auto err = impl_->expand(s, d, st, phases)) {
      if (reason != nullptr) *reason = *err;
      return std::nullopt;
    }
    for (const auto& ph : phases) total += ph.nominal;
  }
  return total;
}

std::optional<SkillOutcome> HumanSkillRunner::step(mjModel* m, mjData* d, double now, double /*dt*/) {
  Impl& im = *impl_;
  if (im.finished) return SkillOutcome{};
  if (!im.started) {
    im.started = true;
    im.phase_start = now;
  }
  constexpr double eps = 1e-9;
  for (;;) {
    // expand the next skill from the live state once the current one is used up
    if (im.phase >= im.phases.size()) {
      if (im.next_skill >= im.skills.size()) {
        im.finished = true;
        return SkillOutcome{};
      }
      PlanState st = im.liveState(d);
      im.phases.clear();
      im.phase = 0;
      if (auto err = im.expand(im.skills[im.next_skill++], d, st, im.phases)) {
        im.finished = true;
        return SkillOutcome{false, *err};
      }
      continue;
    }
    const Phase& ph = im.phases[im.phase];
    const double dur = ph.nominal * im.pace;
    if (ph.kind == Phase::Kind::Attach) {
      im.attach(m, d, ph.part);
      ++im.phase;
      continue;
    }
    if (ph.kind == Phase::Kind::Detach) {
      im.detach(m, ph.part);
      ++im.phase;
      continue;
    }
    const double t = now - im.phase_start;
    if (t >= dur - eps) {
      // finished phases leave the pose at their exact end so events see it
      im.proxy->setPose(d, endPose(ph, im.proxy->walkSpeed()));
      im.phase_start += dur;
      ++im.phase;
      continue;
    }
    im.proxy->setPose(d, evaluate(ph, t / im.pace, im.proxy->walkSpeed()));
    return std::nullopt;
  }
}

}  // namespace workcell::sim
