#include <algorithm>
#include <limits>
#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>

#include "workcell/robot/arm.hpp"
#include <iomanip>
#include <sstream>
#include "workcell/mujoco/geometry.hpp"
#include "workcell/mujoco/names.hpp"
#include "workcell/mujoco/handles.hpp"

namespace workcell::robot {

namespace {

int require(const mjModel* m, mjtObj type, const std::string& name, const char* what, const std::string& source) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw std::runtime_error("the scene has no " + std::string(what) + " '" + name + "'" + source);
  return id;
}

// the world-frame rotation that takes the current orientation to the target, as a rotation vector
Eigen::Vector3d orientationError(const Eigen::Quaterniond& target, const Eigen::Quaterniond& current) {
  Eigen::Quaterniond e = target * current.conjugate();
  if (e.w() < 0) e.coeffs() *= -1;
  const Eigen::AngleAxisd aa(e);
  return aa.axis() * aa.angle();
}

// the world-frame rotation that turns the current tool axis onto the target's, as a rotation vector
Eigen::Vector3d axisError(const Eigen::Quaterniond& target, const Eigen::Quaterniond& current) {
  const Eigen::Vector3d want = target * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d have = current * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d cross = have.cross(want);
  const double s = cross.norm();
  const double angle = std::atan2(s, have.dot(want));
  if (s < 1e-12) {
    // aligned, or opposite: then any perpendicular axis turns it
    if (angle < 1) return Eigen::Vector3d::Zero();
    return angle * have.unitOrthogonal();
  }
  return cross * (angle / s);
}

// a solve has reached its target within these (position in metres, orientation or tool axis in radians)
constexpr double kReachedPosition = 2e-4;
constexpr double kReachedAngle = 1e-3;
// an anchor this close to a joint's axis counts as on it (the distance is added to the envelope's slack)
constexpr double kOnAxis = 1e-6;

double distanceToAxis(const Eigen::Vector3d& point, const Eigen::Vector3d& anchor, const Eigen::Vector3d& axis) {
  return (point - anchor).cross(axis.normalized()).norm();
}

// the bits of a number, so that keys compare exactly (-0 and 0 differ, as they may in a solve)
std::uint64_t bitsOf(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

}  // namespace

void JointPath::sample(double t, Eigen::VectorXd& q, Eigen::VectorXd& qd) const {
  if (times.empty()) return;
  if (t <= 0 || times.size() == 1) {
    q = points.front();
    qd = Eigen::VectorXd::Zero(q.size());
    return;
  }
  if (t >= times.back()) {
    q = points.back();
    qd = Eigen::VectorXd::Zero(q.size());
    return;
  }
  const auto it = std::upper_bound(times.begin(), times.end(), t);
  const std::size_t k = static_cast<std::size_t>(it - times.begin());
  const double dt = times[k] - times[k - 1];
  const double a = (t - times[k - 1]) / dt;
  q = points[k - 1] + a * (points[k] - points[k - 1]);
  qd = (points[k] - points[k - 1]) / dt;
}

double JointPath::velocityRatio(const Eigen::VectorXd& limits) const {
  double ratio = 0;
  for (std::size_t k = 1; k < times.size(); ++k) {
    const double dt = times[k] - times[k - 1];
    if (dt <= 0) continue;
    const Eigen::VectorXd v = (points[k] - points[k - 1]).cwiseAbs() / dt;
    ratio = std::max(ratio, v.cwiseQuotient(limits).maxCoeff());
  }
  return ratio;
}

Arm::Arm(const mjModel* model, const RobotMjcf& meta, double acceleration_limit)
    : model_(model), prefix_(meta.prefix), acceleration_limit_(acceleration_limit) {
  const std::string where = " (robot '" + name() + "'" + (meta.source.empty() ? "" : " from " + meta.source) + ")";
  if (meta.arm_actuators.size() != meta.arm_joints.size()) {
    throw std::runtime_error("an arm needs one actuator per joint" + where);
  }
  if (meta.velocity_limits.size() != meta.arm_joints.size()) {
    throw std::runtime_error("an arm needs one velocity limit per joint" + where);
  }
  Binding b;
  b.joints = meta.arm_joints;
  b.actuators = meta.arm_actuators;
  b.tcp_site = meta.tcp_site.empty() ? meta.prefix + "tcp" : meta.tcp_site;
  b.chain_bodies = meta.chain_bodies;
  if (meta.gripper != GripperMode::kNone) {
    if (meta.finger_actuators.size() != meta.finger_joints.size()) {
      throw std::runtime_error("a gripper needs one actuator per finger joint" + where);
    }
    b.finger_joints = meta.finger_joints;
    b.finger_actuators = meta.finger_actuators;
    if (meta.finger_lower_limits.size() == meta.finger_joints.size() &&
        meta.finger_upper_limits.size() == meta.finger_joints.size()) {
      b.finger_closed = meta.finger_lower_limits;
      b.finger_open = meta.finger_upper_limits;
    }
  }
  if (meta.lower_limits.size() == meta.arm_joints.size() && meta.upper_limits.size() == meta.arm_joints.size()) {
    b.lower = meta.lower_limits;
    b.upper = meta.upper_limits;
  }
  b.gravcomp = meta.gravcomp;
  b.source = where;
  bind(b);
  velocity_limits_ = Eigen::Map<const Eigen::VectorXd>(meta.velocity_limits.data(), dofs());
}

void Arm::bind(const Binding& b) {
  bindJoints(b);
  bindFingers(b);
  tcp_site_ = require(model_, mjOBJ_SITE, b.tcp_site, "site", b.source);
  for (const std::string& link : b.chain_bodies) {
    const int body = mj_name2id(model_, mjOBJ_BODY, link.c_str());
    if (body < 0) throw std::runtime_error("the scene has no body '" + link + "'" + b.source);
    chain_bodies_.push_back(body);
  }
  // the geometry below is read at the model's reference pose
  const mujoco::DataPtr d = mujoco::makeData(model_);
  mj_kinematics(model_, d.get());
  std::vector<int> joints;
  bindReach(b, d.get(), joints);
  bindPalmClearance(b, d.get());
  bindFingerGeometry(d.get());
  bindFingerYaw(d.get());
  bindModelViews();
  bindTreeState(b, joints);
}

void Arm::bindJoints(const Binding& b) {
  const int n = static_cast<int>(b.joints.size());
  if (n < 4 || n > 7) {
    throw std::runtime_error("an arm needs 4 to 7 joints, not " + std::to_string(n) + b.source);
  }
  if (b.actuators.size() != b.joints.size()) throw std::runtime_error("an arm needs one actuator per joint" + b.source);
  lower_.resize(n);
  upper_.resize(n);
  for (int k = 0; k < n; ++k) {
    const std::size_t i = static_cast<std::size_t>(k);
    const int j = require(model_, mjOBJ_JOINT, b.joints[i], "joint", b.source);
    if (model_->jnt_type[j] != mjJNT_HINGE) throw std::runtime_error("arm joint '" + b.joints[i] + "' is not a hinge" + b.source);
    qpos_.push_back(model_->jnt_qposadr[j]);
    dof_.push_back(model_->jnt_dofadr[j]);
    actuator_.push_back(require(model_, mjOBJ_ACTUATOR, b.actuators[i], "actuator", b.source));
    if (model_->jnt_limited[j]) {
      lower_[k] = model_->jnt_range[2 * j];
      upper_[k] = model_->jnt_range[2 * j + 1];
    } else {
      // a joint without limits is kept within one turn, so that restarts and the posture task have a range
      lower_[k] = b.lower.empty() ? -M_PI : b.lower[i];
      upper_[k] = b.upper.empty() ? M_PI : b.upper[i];
    }
  }
}

void Arm::bindFingers(const Binding& b) {
  if (b.finger_actuators.size() != b.finger_joints.size()) {
    throw std::runtime_error("a gripper needs one actuator per finger joint" + b.source);
  }
  for (std::size_t k = 0; k < b.finger_joints.size(); ++k) {
    const int j = require(model_, mjOBJ_JOINT, b.finger_joints[k], "joint", b.source);
    Finger f;
    f.qpos = model_->jnt_qposadr[j];
    f.actuator = require(model_, mjOBJ_ACTUATOR, b.finger_actuators[k], "actuator", b.source);
    if (!b.finger_closed.empty()) {
      f.closed = b.finger_closed[k];
      f.open = b.finger_open[k];
    } else {
      f.closed = model_->jnt_range[2 * j];
      f.open = model_->jnt_range[2 * j + 1];
    }
    f.direction = f.open >= f.closed ? 1.0 : -1.0;
    f.joint = j;
    fingers_.push_back(f);
  }
}

void Arm::bindReach(const Binding& b, const mjData* d, std::vector<int>& joints) {
  // how far the tcp can ever be from the first joint's anchor: the distance between consecutive anchors
  // is fixed (both lie on the rigid body between the joints), and so is the last one's to the tcp, so
  // their sum bounds the reach whatever the joint angles (triangle inequality)
  std::vector<Eigen::Vector3d> points;
  for (const std::string& joint : b.joints) {
    const int j = mj_name2id(model_, mjOBJ_JOINT, joint.c_str());
    points.emplace_back(d->xanchor[3 * j], d->xanchor[3 * j + 1], d->xanchor[3 * j + 2]);
  }
  points.emplace_back(d->site_xpos[3 * tcp_site_], d->site_xpos[3 * tcp_site_ + 1], d->site_xpos[3 * tcp_site_ + 2]);
  reach_origin_ = points.front();
  reach_bound_ = 0;
  for (std::size_t k = 1; k < points.size(); ++k) reach_bound_ += (points[k] - points[k - 1]).norm();
  for (const std::string& joint : b.joints) joints.push_back(mj_name2id(model_, mjOBJ_JOINT, joint.c_str()));
  bindReachEnvelope(d, joints);
}

void Arm::bindPalmClearance(const Binding& b, const mjData* d) {
  // how far behind the tcp, along the approach axis, the hand's own geometry begins: the collision geoms
  // fixed to the last arm joint's body, fingers and what hangs from them excepted
  const int wrist = model_->jnt_bodyid[mj_name2id(model_, mjOBJ_JOINT, b.joints.back().c_str())];
  auto hand = [&](int body) {
    for (int at = body; at > 0; at = model_->body_parentid[at]) {
      for (int j = model_->body_jntadr[at]; j >= 0 && j < model_->body_jntadr[at] + model_->body_jntnum[at]; ++j) {
        if (std::find(qpos_.begin(), qpos_.end(), model_->jnt_qposadr[j]) == qpos_.end()) return false;
      }
      if (at == wrist) return true;
    }
    return false;
  };
  const double* tcp = d->site_xpos + 3 * tcp_site_;
  const double z[3] = {d->site_xmat[9 * tcp_site_ + 2], d->site_xmat[9 * tcp_site_ + 5],
                       d->site_xmat[9 * tcp_site_ + 8]};
  double front = -std::numeric_limits<double>::infinity();
  for (int g = 0; g < model_->ngeom; ++g) {
    if ((model_->geom_contype[g] | model_->geom_conaffinity[g]) == 0 || !hand(model_->geom_bodyid[g])) continue;
    front = std::max(front, mujoco::geomSupport(model_, d, g, z) - (tcp[0] * z[0] + tcp[1] * z[1] + tcp[2] * z[2]));
  }
  palm_clearance_ = -front;
}

void Arm::bindFingerGeometry(const mjData* d) {
  // a hinged finger: its opening in metres is the pad's arc (its distance from the axis times the angle),
  // and its closed end is the one that brings the pad nearer the tool axis
  for (Finger& f : fingers_) {
    if (model_->jnt_type[f.joint] != mjJNT_HINGE) continue;
    const int body = model_->jnt_bodyid[f.joint];
    int pad = -1;
    for (int g = 0; g < model_->ngeom && pad < 0; ++g) {
      if ((model_->geom_contype[g] | model_->geom_conaffinity[g]) == 0) continue;
      for (int at = model_->geom_bodyid[g]; at > 0; at = model_->body_parentid[at]) {
        if (at == body) {
          pad = g;
          break;
        }
      }
    }
    const Eigen::Vector3d anchor(d->xanchor + 3 * f.joint), axis(d->xaxis + 3 * f.joint);
    auto padOffAxis = [&](double q) {
      const mujoco::DataPtr probe = mujoco::makeData(model_);
      probe->qpos[f.qpos] = q;
      mj_kinematics(model_, probe.get());
      const Eigen::Vector3d p = pad >= 0 ? Eigen::Vector3d(probe->geom_xpos + 3 * pad) : anchor;
      const Eigen::Vector3d tcp(probe->site_xpos + 3 * tcp_site_);
      const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> frame(probe->site_xmat + 9 * tcp_site_);
      const Eigen::Vector3d r = p - tcp;
      return (r - r.dot(frame.col(2)) * frame.col(2)).norm();
    };
    if (pad >= 0) {
      const Eigen::Vector3d r = Eigen::Vector3d(d->geom_xpos + 3 * pad) - anchor;
      f.lever = std::max(0.01, (r - r.dot(axis) * axis).norm());
    } else {
      f.lever = 0.05;
    }
    if (padOffAxis(f.closed) > padOffAxis(f.open)) std::swap(f.closed, f.open);
    f.direction = f.open >= f.closed ? 1.0 : -1.0;
  }
}

void Arm::bindFingerYaw(const mjData* d) {
  // the direction the first finger opens in, as an angle about the tool axis from the tool frame's x:
  // a grasp's yaw is that of the fingers, whatever way the hand is mounted (modulo a half turn)
  finger_yaw_ = 0;
  if (fingers_.empty()) return;
  const int j = fingers_.front().joint;
  Eigen::Vector3d axis(d->xaxis[3 * j], d->xaxis[3 * j + 1], d->xaxis[3 * j + 2]);
  if (model_->jnt_type[j] == mjJNT_HINGE) {
    // a hinged finger's pad moves round its axis: across it, at the tool centre point
    const Eigen::Vector3d r = Eigen::Vector3d(d->site_xpos + 3 * tcp_site_) - Eigen::Vector3d(d->xanchor + 3 * j);
    axis = axis.cross(r);
    if (axis.norm() < 1e-9) axis = Eigen::Vector3d::UnitX();
    axis.normalize();
  }
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> tcp(d->site_xmat + 9 * tcp_site_);
  const Eigen::Vector3d local = tcp.transpose() * axis;
  double yaw = std::atan2(local.y(), local.x());
  if (yaw > M_PI / 2) yaw -= M_PI;
  if (yaw <= -M_PI / 2) yaw += M_PI;
  // the shipped grippers open along x: exactly so
  finger_yaw_ = std::abs(yaw) < 1e-6 ? 0.0 : yaw;
}

void Arm::bindModelViews() {
  // the views of the model that solveIk and collisionAt compute on (see arm.hpp)
  const int own = model_->body_rootid[model_->site_bodyid[tcp_site_]];
  // solveIk's: no geoms, and no bodies after the arm's tree (bodies are numbered depth first, so the tree
  // is contiguous and its subtree centre of mass sums only its own bodies, in the same order), and the
  // sites up to the tcp
  kin_model_ = *model_;
  kin_model_.ngeom = 0;
  int last = own;
  for (int body = own; body < model_->nbody; ++body) {
    if (model_->body_rootid[body] == own) last = body;
  }
  kin_model_.nbody = last + 1;
  kin_model_.nsite = tcp_site_ + 1;
  // collisionAt's: an obstacle geom (not of this arm's tree, not of a part or a person) collides only
  // with the arm's geoms, by the bits both had, which move to the upper half for the conaffinity of the
  // arm and the contype of the obstacle; no other pair passes the filter
  coll_model_ = *model_;
  bool fits = true;
  for (int g = 0; g < model_->ngeom; ++g) {
    fits = fits && model_->geom_contype[g] >= 0 && model_->geom_contype[g] < (1 << 15) &&
           model_->geom_conaffinity[g] >= 0 && model_->geom_conaffinity[g] < (1 << 15);
  }
  if (!fits || model_->ngeom <= 0) return;
  coll_masks_ = std::make_shared<std::vector<int>>(2 * static_cast<std::size_t>(model_->ngeom), 0);
  int* contype = coll_masks_->data();
  int* conaffinity = contype + model_->ngeom;
  for (int g = 0; g < model_->ngeom; ++g) {
    const int root = model_->body_rootid[model_->geom_bodyid[g]];
    const int ct = model_->geom_contype[g], ca = model_->geom_conaffinity[g];
    if (root == own) {
      contype[g] = ct | (ca << 16);
    } else if (obstacleRoot(root)) {
      conaffinity[g] = ca | (ct << 16);
    }
  }
  coll_model_.geom_contype = contype;
  coll_model_.geom_conaffinity = conaffinity;
}

void Arm::bindTreeState(const Binding& b, const std::vector<int>& joints) {
  // what else of the arm's kinematic tree a solve reads (the fingers move the tree's centre of mass, which
  // the Jacobian is taken about): the cache keys on it
  const int root = model_->body_rootid[model_->site_bodyid[tcp_site_]];
  for (int j = 0; j < model_->njnt; ++j) {
    if (model_->body_rootid[model_->jnt_bodyid[j]] != root) continue;
    if (std::find(joints.begin(), joints.end(), j) != joints.end()) continue;
    const int size = model_->jnt_type[j] == mjJNT_FREE ? 7 : model_->jnt_type[j] == mjJNT_BALL ? 4 : 1;
    for (int k = 0; k < size; ++k) tree_qpos_.push_back(model_->jnt_qposadr[j] + k);
  }
  // the model's gravity compensation (MJCF gravcomp): bodies a gripper mode removed are gone
  for (const auto& [body, share] : b.gravcomp) {
    const int id = mj_name2id(model_, mjOBJ_BODY, body.c_str());
    if (id >= 0) gravcomp_.emplace_back(id, share);
  }
  if (!gravcomp_.empty()) {
    for (int v = 0; v < model_->nv; ++v) {
      if (model_->body_rootid[model_->dof_bodyid[v]] == root) tree_dofs_.push_back(v);
    }
  }
}

void Arm::bindReachEnvelope(const mjData* d, const std::vector<int>& joints) {
  const mjModel* m = model_;
  const int n = static_cast<int>(joints.size());
  // the envelope holds for a chain rigid between its joints: each joint alone on its body, the first
  // body fixed to the world, each later one below the previous joint's through bodies without joints,
  // and the tcp rigid on the last joint's body
  auto jointFree = [m](int body, int ancestor) {
    for (int b = body; b != ancestor; b = m->body_parentid[b]) {
      if (b == 0 || m->body_jntnum[b] != 0) return false;
    }
    return true;
  };
  std::vector<int> bodies;
  for (int j : joints) bodies.push_back(m->jnt_bodyid[j]);
  bool rigid = jointFree(m->body_parentid[bodies.front()], 0) && jointFree(m->site_bodyid[tcp_site_], bodies.back());
  for (int k = 0; k < n && rigid; ++k) {
    const std::size_t i = static_cast<std::size_t>(k);
    rigid = m->body_jntnum[bodies[i]] == 1 && (k == 0 || jointFree(m->body_parentid[bodies[i]], bodies[i - 1]));
  }
  if (!rigid) return;
  std::vector<Eigen::Vector3d> anchor, axis;
  for (int j : joints) {
    anchor.emplace_back(d->xanchor[3 * j], d->xanchor[3 * j + 1], d->xanchor[3 * j + 2]);
    axis.emplace_back(d->xaxis[3 * j], d->xaxis[3 * j + 1], d->xaxis[3 * j + 2]);
  }
  const Eigen::Vector3d tcp(d->site_xpos[3 * tcp_site_], d->site_xpos[3 * tcp_site_ + 1],
                            d->site_xpos[3 * tcp_site_ + 2]);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> tcp_rot(d->site_xmat + 9 * tcp_site_);
  // the origin: the last anchor on the axes of all joints before it, which no joint moves (a point on an
  // axis stays where it is when the joint turns); one a little off an axis moves by at most twice that
  // anchor k's slack on the axes of joints [from, to): twice the sum of its distances to them, or -1 when
  // it is off one of them
  auto slackOnAxes = [&](int k, int from, int to) {
    double off = 0;
    for (int j = from; j < to; ++j) {
      const double dist = distanceToAxis(anchor[k], anchor[j], axis[j]);
      if (dist > kOnAxis) return -1.0;
      off += 2 * dist;
    }
    return off;
  };
  int origin = 0;
  double origin_slack = 0;
  for (int k = 1; k < n; ++k) {
    if (const double slack = slackOnAxes(k, 0, k); slack >= 0) {
      origin = k;
      origin_slack = slack;
    }
  }
  // the wrist: the first anchor from the origin on the axes of all joints after it, which therefore sits
  // at a fixed place in the tool frame (the last joint's anchor always is one)
  int wrist = n - 1;
  double wrist_slack = 0;
  for (int k = n - 1; k >= origin; --k) {
    if (const double slack = slackOnAxes(k, k + 1, n); slack >= 0) {
      wrist = k;
      wrist_slack = slack;
    }
  }
  // the sums of the fixed distances between consecutive anchors bound the reach (triangle inequality)
  auto along = [&](int from, int to) {
    double sum = 0;
    for (std::size_t k = static_cast<std::size_t>(from); k < static_cast<std::size_t>(to); ++k) {
      sum += (anchor[k + 1] - anchor[k]).norm();
    }
    return sum;
  };
  const std::size_t o = static_cast<std::size_t>(origin), w = static_cast<std::size_t>(wrist);
  envelope_bound_ = true;
  envelope_origin_joint_ = mj_id2name(m, mjOBJ_JOINT, joints[o]);
  envelope_origin_ = anchor[o];
  envelope_reach_ = along(origin, n - 1) + (tcp - anchor.back()).norm();
  envelope_slack_ = origin_slack;
  has_wrist_ = true;
  wrist_joint_ = mj_id2name(m, mjOBJ_JOINT, joints[w]);
  wrist_in_tool_ = tcp_rot.transpose() * (anchor[w] - tcp);
  wrist_reach_ = along(origin, wrist);
  wrist_slack_ = origin_slack + wrist_slack;
}

std::optional<Arm::Refusal> Arm::refusal(const Pose& target, bool position_only) const {
  auto metres = [](double x) { return std::to_string(x) + " m"; };
  // beyond every pose of the arm, by more than the solver's position tolerance
  const double distance = (target.position - reach_origin_).norm();
  if (distance > reach_bound_ + kReachedPosition + 1e-9) {
    return Refusal{"no IK solution: the target is " + std::to_string(distance) +
                       " m from the first joint, beyond the arm's reach of " + std::to_string(reach_bound_) + " m",
                   distance - reach_bound_};
  }
  if (!envelope_on_ || !envelope_bound_) return std::nullopt;
  // the same from the last anchor no joint moves, with the solver's position tolerance
  const double from_origin = (target.position - envelope_origin_).norm();
  const double reach = envelope_reach_ + envelope_slack_ + kReachedPosition + 1e-9;
  if (from_origin > reach) {
    return Refusal{"no IK solution: the target is " + metres(from_origin) + " from joint '" + envelope_origin_joint_ +
                       "', beyond the arm's reach of " + metres(envelope_reach_) + " from there",
                   from_origin - envelope_reach_};
  }
  if (position_only || !has_wrist_) return std::nullopt;
  // where the target pose puts the wrist anchor; with the tool axis alone (fewer than 6 joints) the
  // anchor turns freely about it, on a circle whose nearest point counts
  const Eigen::Vector3d& c = wrist_in_tool_;
  double wrist_distance = 0, tolerance = 0;
  if (dofs() >= 6) {
    wrist_distance = (target.position + target.orientation * c - envelope_origin_).norm();
    tolerance = kReachedPosition + kReachedAngle * c.norm();
  } else {
    const Eigen::Vector3d axis = target.orientation * Eigen::Vector3d::UnitZ();
    wrist_distance = (target.position + c.z() * axis - envelope_origin_).norm() - std::hypot(c.x(), c.y());
    tolerance = kReachedPosition + kReachedAngle * std::abs(c.z());
  }
  if (wrist_distance > wrist_reach_ + wrist_slack_ + tolerance + 1e-9) {
    return Refusal{"no IK solution: with the tool so oriented, joint '" + wrist_joint_ + "' would be " +
                       metres(wrist_distance) + " from joint '" + envelope_origin_joint_ +
                       "', beyond the arm's reach of " + metres(wrist_reach_) + " between them",
                   wrist_distance - wrist_reach_};
  }
  return std::nullopt;
}

std::optional<std::string> Arm::outOfReach(const Pose& target, bool position_only) const {
  if (auto r = refusal(target, position_only)) return r->reason;
  return std::nullopt;
}

std::string Arm::name() const {
  if (!prefix_.empty() && prefix_.back() == '_') return prefix_.substr(0, prefix_.size() - 1);
  return prefix_;
}

std::vector<Eigen::Vector3d> Arm::linkChain(const mjData* d) const {
  std::vector<Eigen::Vector3d> out;
  out.reserve(chain_bodies_.size());
  for (int b : chain_bodies_) out.emplace_back(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]);
  return out;
}

Eigen::VectorXd Arm::jointPositions(const mjData* d) const {
  Eigen::VectorXd q(dofs());
  for (int k = 0; k < dofs(); ++k) q[k] = d->qpos[qpos_[static_cast<std::size_t>(k)]];
  return q;
}

void Arm::setJointPositions(mjData* d, const Eigen::VectorXd& q) const {
  for (int k = 0; k < dofs(); ++k) d->qpos[qpos_[static_cast<std::size_t>(k)]] = q[k];
}

Eigen::VectorXd Arm::jointVelocities(const mjData* d) const {
  Eigen::VectorXd qd(dofs());
  for (int k = 0; k < dofs(); ++k) qd[k] = d->qvel[dof_[static_cast<std::size_t>(k)]];
  return qd;
}

Pose Arm::forwardKinematics(mjData* scratch, const Eigen::VectorXd& q) const { return tcpPoseOn(model_, scratch, q); }

Pose Arm::tcpPose(mjData* scratch, const Eigen::VectorXd& q) const { return tcpPoseOn(&kin_model_, scratch, q); }

Pose Arm::tcpPoseOn(const mjModel* m, mjData* scratch, const Eigen::VectorXd& q) const {
  setJointPositions(scratch, q);
  mj_kinematics(m, scratch);
  Pose p;
  p.position = Eigen::Map<const Eigen::Vector3d>(scratch->site_xpos + 3 * tcp_site_);
  mjtNum quat[4];
  mju_mat2Quat(quat, scratch->site_xmat + 9 * tcp_site_);
  p.orientation = Eigen::Quaterniond(quat[0], quat[1], quat[2], quat[3]);
  return p;
}

IkResult Arm::inverseKinematics(mjData* scratch, const Pose& target, const Eigen::VectorXd& seed,
                                bool position_only, int attempts) const {
  if (seed.size() != dofs()) throw std::invalid_argument("inverseKinematics: the seed has the wrong size");
  if (ik_cache_ != nullptr) return ik_cache_->solve(*this, scratch, target, seed, position_only, attempts);
  return solve(scratch, target, seed, position_only, attempts);
}

namespace {

// why a solve that tried failed, with how close it came
std::string noSolution(double position_error, double orientation_error) {
  return "no IK solution within joint limits (closest: " + std::to_string(position_error * 1000) + " mm, " +
         std::to_string(orientation_error * 180 / M_PI) + " deg)";
}

// the posture task of a redundant arm: mid-range, and the gain per joint
void postureGoal(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper, double posture_gain, Eigen::VectorXd& mid,
                 Eigen::VectorXd& gain) {
  mid = 0.5 * (lower + upper);
  // gradient descent on the sum of squared distances to mid-range in units of each joint's range, scaled
  // so that the narrowest range moves by posture_gain of its distance per iteration
  const Eigen::VectorXd range = (upper - lower).cwiseMax(1e-3);
  gain = posture_gain * range.cwiseInverse().cwiseAbs2() * (range.minCoeff() * range.minCoeff());
}

// the pose error of tool pose p from the target: position, then the part of the orientation solved for
Eigen::Matrix<double, 6, 1> poseError(const Pose& target, const Pose& p, bool position_only, bool axis_only) {
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = target.position - p.position;
  if (position_only)
    e.tail<3>() = Eigen::Vector3d::Zero();
  else if (axis_only)
    e.tail<3>() = axisError(target.orientation, p.orientation);
  else
    e.tail<3>() = orientationError(target.orientation, p.orientation);
  return e;
}

// keeps the iterate q when it is the closest so far (best, once ok, is kept), and the closest of the
// restarts alone, as if attempt 0 had kept nothing
void keepClosest(IkResult& best, IkResult* restarts, bool restart, const Eigen::VectorXd& q, double pe, double re) {
  if (pe < best.position_error || (pe < 1e-3 && re < best.orientation_error)) {
    if (!best.ok) {
      best.q = q;
      best.position_error = pe;
      best.orientation_error = re;
    }
  }
  if (restarts != nullptr && restart &&
      (pe < restarts->position_error || (pe < 1e-3 && re < restarts->orientation_error))) {
    restarts->q = q;
    restarts->position_error = pe;
    restarts->orientation_error = re;
  }
}

// the tool Jacobian over the arm's joints, from mj_jacSite's rows (jacp, jacr: 3 x nv), in the rows the
// error has: none for orientation when position_only, only what moves the tool axis when axis_only
template <int Cols>
Eigen::Matrix<double, 6, Cols> toolJacobian(const std::vector<mjtNum>& jacp, const std::vector<mjtNum>& jacr,
                                            const std::vector<int>& dofs, int nv, bool position_only, bool axis_only,
                                            const Eigen::Quaterniond& orientation) {
  const int n = static_cast<int>(dofs.size());
  Eigen::Matrix<double, 6, Cols> j(6, n);
  for (int k = 0; k < n; ++k) {
    const std::size_t dof = static_cast<std::size_t>(dofs[static_cast<std::size_t>(k)]);
    for (int r = 0; r < 3; ++r) {
      j(r, k) = jacp[static_cast<std::size_t>(r * nv) + dof];
      j(r + 3, k) = position_only ? 0.0 : jacr[static_cast<std::size_t>(r * nv) + dof];
    }
  }
  if (axis_only && !position_only) {
    // turning about the tool axis does not move it: only the perpendicular part of the angular rows counts
    const Eigen::Vector3d z = orientation * Eigen::Vector3d::UnitZ();
    j.template bottomRows<3>() = (Eigen::Matrix3d::Identity() - z * z.transpose()) * j.template bottomRows<3>();
  }
  return j;
}

// damped least squares: dq = J^T (J J^T + lambda^2 I)^-1 e
template <int Cols>
Eigen::VectorXd dampedStep(const Eigen::Matrix<double, 6, Cols>& j, const Eigen::Matrix<double, 6, 1>& e,
                           double lambda) {
  Eigen::Matrix<double, 6, 6> jjt = j * j.transpose();
  jjt.diagonal().array() += lambda * lambda;
  Eigen::VectorXd dq = j.transpose() * jjt.ldlt().solve(e);
  return dq;
}

// one decomposition object for the whole solve: compute() reuses its buffers (the same arithmetic)
struct PostureSvd {
  Eigen::MatrixXd input, v;
  Eigen::VectorXd sigma;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd;
  Eigen::Matrix<double, 6, 7> input7;
  Eigen::JacobiSVD<Eigen::Matrix<double, 6, 7>> svd7;
};

// z projected onto the directions J leaves free: (I - J+ J) z. The projector is the exact one, from the
// SVD of J (a damped J+ would leak the posture into the pose near singularities); directions J barely
// moves (singular values up to free_singular_value) count as free
template <int Cols>
Eigen::VectorXd nullSpacePart(PostureSvd& s, const Eigen::Matrix<double, 6, Cols>& j, const Eigen::VectorXd& z,
                              double free_singular_value) {
  // (a 7-joint arm's on fixed-size matrices: the same decomposition, bit for bit, without the
  // dynamic-size overhead; its V and singular values are then used as before)
  bool fixed = false;
  if constexpr (Cols == Eigen::Dynamic) {
    if (j.cols() == 7) {
      s.input7 = j;
      s.svd7.compute(s.input7, Eigen::ComputeFullV);
      s.v = s.svd7.matrixV();
      s.sigma = s.svd7.singularValues();
      fixed = true;
    }
  }
  if (!fixed) {
    s.input = j;
    s.svd.compute(s.input, Eigen::ComputeFullV);
    s.v = s.svd.matrixV();
    s.sigma = s.svd.singularValues();
  }
  const Eigen::VectorXd& sigma = s.sigma;
  Eigen::VectorXd pz = z;
  for (Eigen::Index c = 0; c < sigma.size(); ++c) {
    if (sigma[c] <= free_singular_value) continue;
    pz -= s.v.col(c) * s.v.col(c).dot(z);
  }
  return pz;
}

}  // namespace

IkResult Arm::solve(mjData* scratch, const Pose& target, const Eigen::VectorXd& seed, bool position_only,
                    int attempts, IkResult* restarts) const {
  // out of reach: no solution, and no time spent looking for one
  if (auto refused = refusal(target, position_only)) {
    IkResult out;
    out.q = seed;
    out.position_error = refused->excess;
    out.reason = std::move(refused->reason);
    return out;
  }
  // the shipped 6-joint arm runs on fixed-size matrices, exactly as before arms had other sizes
  if (dofs() == 6) return solveIk<6>(scratch, target, seed, position_only, attempts, restarts);
  return solveIk<Eigen::Dynamic>(scratch, target, seed, position_only, attempts, restarts);
}

template <int Cols>
IkResult Arm::solveIk(mjData* scratch, const Pose& target, const Eigen::VectorXd& seed, bool position_only,
                      int attempts, IkResult* restarts) const {
  const int n = dofs();
  const int nv = model_->nv;
  // fewer than 6 joints: the tool axis instead of the full orientation; more: a posture task in the null space
  const bool axis_only = n < 6;
  const bool redundant = n > 6 && posture_gain_ > 0 && !position_only;
  std::vector<mjtNum> jacp(3 * static_cast<std::size_t>(nv)), jacr(3 * static_cast<std::size_t>(nv));
  Eigen::VectorXd mid, gain;
  if (redundant) postureGoal(lower_, upper_, posture_gain_, mid, gain);
  IkResult best;
  best.position_error = 1e9;
  if (restarts != nullptr) {
    *restarts = IkResult{};
    restarts->position_error = 1e9;
  }
  // a redundant arm keeps improving its posture after reaching the pose, for at most this many iterations
  constexpr int kPostureIterations = 100;
  // singular values of the Jacobian (metres or radians per radian) below which a direction is free
  constexpr double kFreeSingularValue = 1e-3;
  int converged_at = -1;
  int iterations = 0;
  auto done = [&]() -> IkResult {
    best.iterations = iterations;
    return best;
  };
  // restarts come from a fixed generator, so IK is deterministic
  std::mt19937 rng(12345);
  PostureSvd svd;
  // (the first 8 attempts are the ones the shipped arm always made, so what they solved is unchanged)
  for (int attempt = 0; attempt < std::clamp(attempts, 1, kIkAttempts); ++attempt) {
    Eigen::VectorXd q = seed;
    if (attempt > 0) {
      for (int k = 0; k < n; ++k) q[k] = std::uniform_real_distribution<double>(lower_[k], upper_[k])(rng);
    }
    // the first 8 attempts damp by 0.05 for 300 iterations; later ones, for the poses those miss, damp less
    // once close (slow convergence near a singularity is what they miss) and iterate longer
    const bool late = attempt >= 8;
    double checkpoint = 0;  // the error at the last check of progress (later attempts)
    for (int iter = 0; iter < (late ? 600 : 300); ++iter) {
      ++iterations;
      const Pose p = tcpPose(scratch, q);
      const Eigen::Matrix<double, 6, 1> e = poseError(target, p, position_only, axis_only);
      const double pe = e.head<3>().norm(), re = e.tail<3>().norm();
      const bool reached = pe < kReachedPosition && re < kReachedAngle;
      if (late && !reached && iter % 50 == 0) {
        // a later attempt that stopped getting closer is stuck in a basin that does not reach the target
        const double err = pe + re;
        if (iter > 0 && err > 0.99 * checkpoint) break;
        checkpoint = err;
      }
      if (redundant && reached) {
        // the latest posture within tolerance wins
        best.q = q;
        best.position_error = pe;
        best.orientation_error = re;
        best.ok = true;
        if (converged_at < 0) converged_at = iter;
      } else {
        keepClosest(best, restarts, attempt > 0, q, pe, re);
      }
      if (reached && !redundant) {
        best.ok = true;
        return done();
      }
      if (redundant && converged_at >= 0 && iter - converged_at >= kPostureIterations) return done();
      mj_comPos(&kin_model_, scratch);
      mj_jacSite(&kin_model_, scratch, jacp.data(), jacr.data(), tcp_site_);
      const Eigen::Matrix<double, 6, Cols> j =
          toolJacobian<Cols>(jacp, jacr, dof_, nv, position_only, axis_only, p.orientation);
      // steps capped for stability
      const double lambda = late ? std::clamp(e.norm(), 0.005, 0.05) : 0.05;
      Eigen::VectorXd dq = dampedStep<Cols>(j, e, lambda);
      if (redundant) {
        // posture: dq += (I - J+ J) k (q_mid - q)
        const Eigen::VectorXd pz = nullSpacePart<Cols>(svd, j, gain.cwiseProduct(mid - q), kFreeSingularValue);
        // the posture has settled: nothing left to gain
        if (converged_at >= 0 && pz.cwiseAbs().maxCoeff() < 1e-5) return done();
        dq += pz;
      }
      const double step = dq.cwiseAbs().maxCoeff();
      if (step > 0.2) dq *= 0.2 / step;
      q = (q + dq).cwiseMax(lower_).cwiseMin(upper_);
    }
    if (best.ok) return done();
  }
  best.ok = false;
  best.reason = noSolution(best.position_error, best.orientation_error);
  return done();
}

IkResult IkCache::solve(const Arm& arm, mjData* scratch, const Pose& target, const Eigen::VectorXd& seed,
                        bool position_only, int attempts) {
  ++counts_.requests;
  auto count = [&](const IkResult& r) {
    if (!r.ok && r.iterations == 0) ++counts_.refused;
    counts_.iterations += r.iterations;
  };
  if (!remember_) {
    IkResult r = arm.solve(scratch, target, seed, position_only, attempts);
    count(r);
    return r;
  }
  // every input of the solve, bit for bit: first all but the seed (the target's key), then the seed
  const int tries = std::clamp(attempts, 1, Arm::kIkAttempts);
  std::vector<std::uint64_t> key;
  key.reserve(12 + static_cast<std::size_t>(seed.size()) + arm.tree_qpos_.size());
  key.push_back(reinterpret_cast<std::uintptr_t>(&arm));
  key.push_back((position_only ? 1u : 0u) | (arm.envelope_on_ ? 2u : 0u));
  key.push_back(static_cast<std::uint64_t>(tries));
  key.push_back(bitsOf(arm.posture_gain_));
  for (int k = 0; k < 3; ++k) key.push_back(bitsOf(target.position[k]));
  for (int k = 0; k < 4; ++k) key.push_back(bitsOf(target.orientation.coeffs()[k]));
  for (int adr : arm.tree_qpos_) key.push_back(bitsOf(scratch->qpos[adr]));
  const std::size_t targetKeySize = key.size();
  for (Eigen::Index k = 0; k < seed.size(); ++k) key.push_back(bitsOf(seed[k]));
  if (auto it = entries_.find(key); it != entries_.end()) {
    ++counts_.hits;
    return it->second;
  }
  std::vector<std::uint64_t> targetKey(key.begin(), key.begin() + static_cast<std::ptrdiff_t>(targetKeySize));
  IkResult r;
  if (auto missed = tries > 1 ? missed_.find(targetKey) : missed_.end(); missed != missed_.end()) {
    // the budget: no restart reached this target before, and none will now, so only the seed's own
    // attempt runs
    ++counts_.restarts_skipped;
    r = arm.solve(scratch, target, seed, position_only, 1);
    const IkResult& closest = missed->second;
    if (!r.ok && r.iterations > 0) {
      if (closest.position_error < r.position_error ||
          (closest.position_error < 1e-3 && closest.orientation_error < r.orientation_error)) {
        r.q = closest.q;
        r.position_error = closest.position_error;
        r.orientation_error = closest.orientation_error;
      }
      r.reason = noSolution(r.position_error, r.orientation_error);
    }
  } else {
    IkResult restarts;
    r = arm.solve(scratch, target, seed, position_only, attempts, &restarts);
    // tried (not refused) and missed after restarts: remembered for other seeds
    if (!r.ok && r.iterations > 0 && tries > 1 && restarts.q.size() == seed.size()) {
      if (missed_.size() >= capacity_) missed_.clear();
      missed_.emplace(std::move(targetKey), std::move(restarts));
    }
  }
  count(r);
  if (entries_.size() >= capacity_) entries_.clear();
  entries_.emplace(std::move(key), r);
  return r;
}

bool Arm::obstacleRoot(int other) const {
  // parts (free bodies) and people (mocap bodies) are not obstacles
  if (other != 0 && model_->body_mocapid[other] >= 0) return false;
  if (other != 0 && model_->body_jntnum[other] > 0 && model_->jnt_type[model_->body_jntadr[other]] == mjJNT_FREE) {
    return false;
  }
  return true;
}

std::optional<std::string> Arm::collisionAt(mjData* scratch, const Eigen::VectorXd& q, bool* with_arm) const {
  const int root = model_->body_rootid[model_->site_bodyid[tcp_site_]];
  auto obstacle = [this, root](int geom) {
    const int other = model_->body_rootid[model_->geom_bodyid[geom]];
    return other != root && obstacleRoot(other);
  };
  for (int k = 0; k < dofs(); ++k) scratch->qpos[qpos_[static_cast<std::size_t>(k)]] = q[k];
  mj_kinematics(model_, scratch);
  mj_collision(&coll_model_, scratch);
  for (int c = 0; c < scratch->ncon; ++c) {
    const mjContact& con = scratch->contact[c];
    if (con.dist >= 0) continue;
    const bool mine1 = model_->body_rootid[model_->geom_bodyid[con.geom1]] == root;
    const bool mine2 = model_->body_rootid[model_->geom_bodyid[con.geom2]] == root;
    if (mine1 == mine2 || !obstacle(mine1 ? con.geom2 : con.geom1)) continue;
    if (with_arm != nullptr) *with_arm = model_->body_rootid[model_->geom_bodyid[mine1 ? con.geom2 : con.geom1]] != 0;
    return mujoco::geomLabel(model_, mine1 ? con.geom1 : con.geom2) + " into " +
           mujoco::geomLabel(model_, mine1 ? con.geom2 : con.geom1);
  }
  return std::nullopt;
}

std::optional<std::string> Arm::pathCollision(mjData* scratch, const JointPath& path, double step,
                                              bool* with_arm) const {
  if (path.points.empty()) return std::nullopt;
  const double duration = path.duration();
  Eigen::VectorXd q(dofs()), qd(dofs());
  for (double t = 0;; t = std::min(duration, t + step)) {
    path.sample(t, q, qd);
    if (auto hit = collisionAt(scratch, q, with_arm)) {
      std::ostringstream os;
      os << *hit << " at " << std::fixed << std::setprecision(2) << t << " s";
      return os.str();
    }
    if (t >= duration) break;
  }
  return std::nullopt;
}

JointPath Arm::planJointMove(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1) const {
  // one normalised trapezoid s(t) for all joints: joint i needs |d_i| <= v_i (T - ta) and
  // |d_i| <= a ta (T - ta); the shortest T meeting both for every joint
  const Eigen::VectorXd d = q1 - q0;
  const double dv = d.cwiseAbs().cwiseQuotient(velocity_limits_).maxCoeff();
  const double da = d.cwiseAbs().maxCoeff() / acceleration_limit_;
  double ta, total;
  if (dv <= 0 && da <= 0) {
    ta = 0;
    total = 0;
  } else if (da <= dv * dv) {
    ta = da / dv;
    total = ta + dv;
  } else {
    ta = std::sqrt(da);
    total = 2 * ta;
  }
  JointPath path;
  const int samples = std::max(2, static_cast<int>(std::ceil(total / 0.01)) + 1);
  for (int k = 0; k < samples; ++k) {
    const double t = total * k / (samples - 1);
    double s = 0;
    if (total <= 0) {
      s = 1;
    } else {
      const double peak = 1.0 / (total - ta);  // ds/dt at cruise
      if (t < ta) s = 0.5 * peak / ta * t * t;
      else if (t <= total - ta) s = 0.5 * peak * ta + peak * (t - ta);
      else {
        const double r = total - t;
        s = 1 - 0.5 * peak / ta * r * r;
      }
    }
    path.times.push_back(t);
    path.points.push_back(q0 + s * d);
  }
  return path;
}

std::optional<JointPath> Arm::planLinearMove(mjData* scratch, const Eigen::VectorXd& q0, const Pose& target,
                                             double speed, std::string* reason) const {
  const Pose start = forwardKinematics(scratch, q0);
  const double length = (target.position - start.position).norm();
  const double angle = Eigen::AngleAxisd(target.orientation * start.orientation.conjugate()).angle();
  const int steps = std::max(2, static_cast<int>(std::ceil(std::max(length / 0.005, angle / 0.02))));
  JointPath path;
  Eigen::VectorXd q = q0;
  path.times.push_back(0);
  path.points.push_back(q);
  const double dt = std::max(length / speed, 0.05) / steps;
  for (int k = 1; k <= steps; ++k) {
    // smooth the speed along the line (cosine ramp), so the move starts and stops at rest
    const double u = static_cast<double>(k) / steps;
    const double s = 0.5 - 0.5 * std::cos(M_PI * u);
    Pose p;
    p.position = start.position + s * (target.position - start.position);
    p.orientation = start.orientation.slerp(s, target.orientation);
    // each point of the line from the last one: a point the first attempts miss means the line is blocked,
    // and a far restart would leave the line anyway
    const IkResult ik = inverseKinematics(scratch, p, q, false, 8);
    if (!ik.ok) {
      if (reason != nullptr) *reason = "straight line blocked at " + std::to_string(static_cast<int>(s * 100)) + "%: " + ik.reason;
      return std::nullopt;
    }
    q = ik.q;
    path.times.push_back(k * dt);
    path.points.push_back(q);
  }
  // stretch time wherever a joint would be too fast
  const double ratio = path.velocityRatio(velocity_limits_);
  if (ratio > 1) {
    for (double& t : path.times) t *= ratio * 1.02;
  }
  return path;
}

void Arm::control(const mjModel* m, mjData* d, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const {
  // computed torque: tau = M (Kp e + Kd de) + bias, which cancels gravity and the arm's own dynamics
  constexpr double kp = 900, kd = 60;
  constexpr double kFrictionBand = 1e-3;  // rad of error over which the friction feed-forward fades out
  // this runs every physics step: reuse the buffers
  thread_local std::vector<mjtNum> acc, tau;
  acc.assign(static_cast<std::size_t>(m->nv), 0.0);
  tau.assign(static_cast<std::size_t>(m->nv), 0.0);
  for (std::size_t k = 0; k < dof_.size(); ++k) {
    const Eigen::Index i = static_cast<Eigen::Index>(k);
    acc[static_cast<std::size_t>(dof_[k])] = kp * (q[i] - d->qpos[qpos_[k]]) + kd * (qd[i] - d->qvel[dof_[k]]);
  }
  mj_mulM(m, d, tau.data(), acc.data());
  // the model's gravity compensation is a real force on its bodies (fingers included), as a newer MuJoCo
  // applies gravcomp; the motors then supply only the rest of the gravity torque
  thread_local std::vector<mjtNum> lift;
  if (!gravcomp_.empty()) {
    lift.assign(static_cast<std::size_t>(m->nv), 0.0);
    const mjtNum no_torque[3] = {0, 0, 0};
    for (const auto& [body, share] : gravcomp_) {
      mjtNum force[3];
      for (int r = 0; r < 3; ++r) force[r] = -share * m->body_mass[body] * m->opt.gravity[r];
      mj_applyFT(m, d, force, no_torque, d->xipos + 3 * body, body, lift.data());
    }
    for (int v : tree_dofs_) d->qfrc_applied[v] = lift[static_cast<std::size_t>(v)];
  }
  for (std::size_t k = 0; k < dof_.size(); ++k) {
    const int dof = dof_[k];
    double u = tau[static_cast<std::size_t>(dof)] + d->qfrc_bias[dof] + m->dof_damping[dof] * d->qvel[dof];
    if (!gravcomp_.empty()) u -= lift[static_cast<std::size_t>(dof)];
    // the model's dry friction (frictionloss) is pushed through in the direction of the commanded motion,
    // or of the position error once the command stands still: without it the arm stops short of its target
    if (const double friction = m->dof_frictionloss[dof]; friction > 0) {
      const Eigen::Index i = static_cast<Eigen::Index>(k);
      const double err = q[i] - d->qpos[qpos_[k]];
      const double push = std::abs(qd[i]) > 1e-3 ? (qd[i] > 0 ? 1.0 : -1.0) : std::clamp(err / kFrictionBand, -1.0, 1.0);
      u += friction * push;
    }
    const int a = actuator_[k];
    if (m->actuator_ctrllimited[a]) u = std::clamp(u, m->actuator_ctrlrange[2 * a], m->actuator_ctrlrange[2 * a + 1]);
    d->ctrl[a] = u;
  }
}

void Arm::addToolForce(const mjModel* m, mjData* d, const Eigen::Vector3d& force) const {
  thread_local std::vector<mjtNum> jacp;
  jacp.assign(3 * static_cast<std::size_t>(m->nv), 0.0);
  mj_jacSite(m, d, jacp.data(), nullptr, tcp_site_);
  for (std::size_t k = 0; k < dof_.size(); ++k) {
    double tau = 0;
    for (int r = 0; r < 3; ++r) tau += jacp[static_cast<std::size_t>(r * m->nv + dof_[k])] * force[r];
    const int a = actuator_[k];
    double u = d->ctrl[a] + tau;
    if (m->actuator_ctrllimited[a]) u = std::clamp(u, m->actuator_ctrlrange[2 * a], m->actuator_ctrlrange[2 * a + 1]);
    d->ctrl[a] = u;
  }
}

double Arm::maxOpening() const {
  if (fingers_.empty()) return 0;
  double widest = std::abs(fingers_.front().open - fingers_.front().closed) * fingers_.front().lever;
  for (const Finger& f : fingers_) widest = std::min(widest, std::abs(f.open - f.closed) * f.lever);
  return widest;
}

void Arm::commandGripper(mjData* d, double opening) const {
  for (const Finger& f : fingers_) {
    const double lo = std::min(f.closed, f.open), hi = std::max(f.closed, f.open);
    d->ctrl[f.actuator] = std::clamp(f.closed + f.direction * opening / f.lever, lo, hi);
  }
}

void Arm::setGripperOpening(mjData* d, double opening) const {
  for (const Finger& f : fingers_) {
    const double lo = std::min(f.closed, f.open), hi = std::max(f.closed, f.open);
    d->qpos[f.qpos] = std::clamp(f.closed + f.direction * opening / f.lever, lo, hi);
  }
}

double Arm::gripperCommand(const mjData* d) const {
  if (fingers_.empty()) return 0;
  const Finger& f = fingers_.front();
  return f.direction * (d->ctrl[f.actuator] - f.closed) * f.lever;
}

double Arm::gripperOpening(const mjData* d) const {
  if (fingers_.empty()) return 0;
  double sum = 0;
  for (const Finger& f : fingers_) sum += f.direction * (d->qpos[f.qpos] - f.closed) * f.lever;
  return sum / static_cast<double>(fingers_.size());
}

}  // namespace workcell::robot
