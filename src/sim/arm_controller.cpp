#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "workcell/sim/arm.hpp"

namespace workcell::sim {

namespace {

int require(const mjModel* m, mjtObj type, const std::string& name, const char* what) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw std::runtime_error("the scene has no " + std::string(what) + " '" + name + "'");
  return id;
}

// the world-frame rotation that takes the current orientation to the target, as a rotation vector
Eigen::Vector3d orientationError(const Eigen::Quaterniond& target, const Eigen::Quaterniond& current) {
  Eigen::Quaterniond e = target * current.conjugate();
  if (e.w() < 0) e.coeffs() *= -1;
  const Eigen::AngleAxisd aa(e);
  return aa.axis() * aa.angle();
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

Arm::Arm(const mjModel* model, const std::string& prefix, std::vector<double> velocity_limits,
         double acceleration_limit)
    : model_(model), prefix_(prefix), lower_(6), upper_(6), velocity_limits_(6), acceleration_limit_(acceleration_limit) {
  if (velocity_limits.size() != 6) throw std::runtime_error("an arm needs 6 velocity limits");
  for (int k = 0; k < 6; ++k) {
    const std::string joint = prefix + "joint" + std::to_string(k + 1);
    const int j = require(model, mjOBJ_JOINT, joint, "joint");
    qpos_[k] = model->jnt_qposadr[j];
    dof_[k] = model->jnt_dofadr[j];
    actuator_[k] = require(model, mjOBJ_ACTUATOR, joint, "actuator");
    lower_[k] = model->jnt_range[2 * j];
    upper_[k] = model->jnt_range[2 * j + 1];
    velocity_limits_[k] = velocity_limits[static_cast<std::size_t>(k)];
  }
  const char* fingers[2] = {"finger_left", "finger_right"};
  for (int k = 0; k < 2; ++k) {
    const int j = require(model, mjOBJ_JOINT, prefix + fingers[k] + "_joint", "joint");
    finger_qpos_[k] = model->jnt_qposadr[j];
    finger_actuator_[k] = require(model, mjOBJ_ACTUATOR, prefix + fingers[k], "actuator");
  }
  tcp_site_ = require(model, mjOBJ_SITE, prefix + "tcp", "site");
  for (const char* link : {"base_link", "shoulder_link", "upper_arm_link", "forearm_link", "wrist1_link",
                           "wrist2_link", "wrist3_link", "gripper_base", "tcp"}) {
    const int b = mj_name2id(model, mjOBJ_BODY, (prefix + link).c_str());
    if (b >= 0) chain_bodies_.push_back(b);
  }
}

std::vector<Eigen::Vector3d> Arm::linkChain(const mjData* d) const {
  std::vector<Eigen::Vector3d> out;
  out.reserve(chain_bodies_.size());
  for (int b : chain_bodies_) out.emplace_back(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]);
  return out;
}

Eigen::VectorXd Arm::jointPositions(const mjData* d) const {
  Eigen::VectorXd q(6);
  for (int k = 0; k < 6; ++k) q[k] = d->qpos[qpos_[k]];
  return q;
}

Eigen::VectorXd Arm::jointVelocities(const mjData* d) const {
  Eigen::VectorXd qd(6);
  for (int k = 0; k < 6; ++k) qd[k] = d->qvel[dof_[k]];
  return qd;
}

Pose Arm::forwardKinematics(mjData* scratch, const Eigen::VectorXd& q) const {
  for (int k = 0; k < 6; ++k) scratch->qpos[qpos_[k]] = q[k];
  mj_kinematics(model_, scratch);
  Pose p;
  p.position = Eigen::Map<const Eigen::Vector3d>(scratch->site_xpos + 3 * tcp_site_);
  mjtNum quat[4];
  mju_mat2Quat(quat, scratch->site_xmat + 9 * tcp_site_);
  p.orientation = Eigen::Quaterniond(quat[0], quat[1], quat[2], quat[3]);
  return p;
}

IkResult Arm::inverseKinematics(mjData* scratch, const Pose& target, const Eigen::VectorXd& seed,
                                bool position_only) const {
  const int nv = model_->nv;
  std::vector<mjtNum> jacp(3 * static_cast<std::size_t>(nv)), jacr(3 * static_cast<std::size_t>(nv));
  IkResult best;
  best.position_error = 1e9;
  // restarts come from a fixed generator, so IK is deterministic
  std::mt19937 rng(12345);
  for (int attempt = 0; attempt < 8; ++attempt) {
    Eigen::VectorXd q = seed;
    if (attempt > 0) {
      for (int k = 0; k < 6; ++k) q[k] = std::uniform_real_distribution<double>(lower_[k], upper_[k])(rng);
    }
    for (int iter = 0; iter < 300; ++iter) {
      const Pose p = forwardKinematics(scratch, q);
      Eigen::Matrix<double, 6, 1> e;
      e.head<3>() = target.position - p.position;
      e.tail<3>() = position_only ? Eigen::Vector3d::Zero() : orientationError(target.orientation, p.orientation);
      const double pe = e.head<3>().norm(), re = e.tail<3>().norm();
      if (pe < best.position_error || (pe < 1e-3 && re < best.orientation_error)) {
        best.q = q;
        best.position_error = pe;
        best.orientation_error = re;
      }
      if (pe < 2e-4 && re < 1e-3) {
        best.ok = true;
        return best;
      }
      mj_comPos(model_, scratch);
      mj_jacSite(model_, scratch, jacp.data(), jacr.data(), tcp_site_);
      Eigen::Matrix<double, 6, 6> j;
      for (int k = 0; k < 6; ++k) {
        for (int r = 0; r < 3; ++r) {
          j(r, k) = jacp[static_cast<std::size_t>(r * nv + dof_[k])];
          j(r + 3, k) = position_only ? 0.0 : jacr[static_cast<std::size_t>(r * nv + dof_[k])];
        }
      }
      // damped least squares: dq = J^T (J J^T + lambda^2 I)^-1 e, with steps capped for stability
      const double lambda = 0.05;
      Eigen::Matrix<double, 6, 6> jjt = j * j.transpose();
      jjt.diagonal().array() += lambda * lambda;
      Eigen::VectorXd dq = j.transpose() * jjt.ldlt().solve(e);
      const double step = dq.cwiseAbs().maxCoeff();
      if (step > 0.2) dq *= 0.2 / step;
      q = (q + dq).cwiseMax(lower_).cwiseMin(upper_);
    }
  }
  best.ok = false;
  best.reason = "no IK solution within joint limits (closest: " + std::to_string(best.position_error * 1000) +
                " mm, " + std::to_string(best.orientation_error * 180 / M_PI) + " deg)";
  return best;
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
    const IkResult ik = inverseKinematics(scratch, p, q);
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
  // this runs every physics step: reuse the buffers
  thread_local std::vector<mjtNum> acc, tau;
  acc.assign(static_cast<std::size_t>(m->nv), 0.0);
  tau.assign(static_cast<std::size_t>(m->nv), 0.0);
  for (int k = 0; k < 6; ++k) {
    acc[static_cast<std::size_t>(dof_[k])] = kp * (q[k] - d->qpos[qpos_[k]]) + kd * (qd[k] - d->qvel[dof_[k]]);
  }
  mj_mulM(m, d, tau.data(), acc.data());
  for (int k = 0; k < 6; ++k) {
    const int dof = dof_[k];
    double u = tau[static_cast<std::size_t>(dof)] + d->qfrc_bias[dof] + m->dof_damping[dof] * d->qvel[dof];
    const int a = actuator_[k];
    if (m->actuator_ctrllimited[a]) u = std::clamp(u, m->actuator_ctrlrange[2 * a], m->actuator_ctrlrange[2 * a + 1]);
    d->ctrl[a] = u;
  }
}

void Arm::addToolForce(const mjModel* m, mjData* d, const Eigen::Vector3d& force) const {
  thread_local std::vector<mjtNum> jacp;
  jacp.assign(3 * static_cast<std::size_t>(m->nv), 0.0);
  mj_jacSite(m, d, jacp.data(), nullptr, tcp_site_);
  for (int k = 0; k < 6; ++k) {
    double tau = 0;
    for (int r = 0; r < 3; ++r) tau += jacp[static_cast<std::size_t>(r * m->nv + dof_[k])] * force[r];
    const int a = actuator_[k];
    double u = d->ctrl[a] + tau;
    if (m->actuator_ctrllimited[a]) u = std::clamp(u, m->actuator_ctrlrange[2 * a], m->actuator_ctrlrange[2 * a + 1]);
    d->ctrl[a] = u;
  }
}

void Arm::commandGripper(mjData* d, double opening) const {
  for (int k = 0; k < 2; ++k) d->ctrl[finger_actuator_[k]] = opening;
}

double Arm::gripperOpening(const mjData* d) const {
  return 0.5 * (d->qpos[finger_qpos_[0]] + d->qpos[finger_qpos_[1]]);
}

}  // namespace workcell::sim
