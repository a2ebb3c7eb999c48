#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

namespace workcell::sim {

/// A target for the tool centre point (site "<prefix>tcp"), in world coordinates.
struct Pose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

/// The answer of inverse kinematics: joint angles, or why there are none.
struct IkResult {
  bool ok = false;
  Eigen::VectorXd q;
  double position_error = 0;     // metres
  double orientation_error = 0;  // radians
  std::string reason;
};

/// A joint-space path sampled in time; joints move linearly between samples.
struct JointPath {
  std::vector<double> times;          // seconds from the start, increasing, first 0
  std::vector<Eigen::VectorXd> points;
  /// The planned duration.
  double duration() const { return times.empty() ? 0 : times.back(); }
  /// The commanded joint angles and velocities at time t (clamped to the ends).
  void sample(double t, Eigen::VectorXd& q, Eigen::VectorXd& qd) const;
  /// The largest |joint velocity| / limit along the path (<= 1 when the limits hold).
  double velocityRatio(const Eigen::VectorXd& limits) const;
};

/// One 6-DoF arm of a compiled scene, by its name prefix: kinematics, planning and joint control.
class Arm {
 public:
  /// Binds to joints "<prefix>joint1".."<prefix>joint6", actuators of the same names, site "<prefix>tcp"
  /// and the finger joints/actuators; throws std::runtime_error naming what is missing.
  Arm(const mjModel* model, const std::string& prefix, std::vector<double> velocity_limits,
      double acceleration_limit = 4.0);

  const std::string& prefix() const { return prefix_; }
  int dofs() const { return 6; }
  const Eigen::VectorXd& velocityLimits() const { return velocity_limits_; }
  double accelerationLimit() const { return acceleration_limit_; }
  Eigen::VectorXd lowerLimits() const { return lower_; }
  Eigen::VectorXd upperLimits() const { return upper_; }

  /// The arm's joint angles in d.
  Eigen::VectorXd jointPositions(const mjData* d) const;
  /// The arm's joint velocities in d.
  Eigen::VectorXd jointVelocities(const mjData* d) const;
  /// The tool pose for joint angles q (computed on the scratch data, which it overwrites).
  Pose forwardKinematics(mjData* scratch, const Eigen::VectorXd& q) const;
  /// Damped least squares on the site Jacobian, within joint limits, from a seed (then seeded restarts).
  IkResult inverseKinematics(mjData* scratch, const Pose& target, const Eigen::VectorXd& seed,
                             bool position_only = false) const;

  /// A joint-space move from q0 to q1 with one synchronised trapezoidal profile within the velocity and
  /// acceleration limits.
  JointPath planJointMove(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1) const;
  /// A straight-line move of the tool from the pose at q0 to target at a tool speed (m/s), solved by IK
  /// along the line and slowed down wherever a joint would exceed its velocity limit. Empty on IK failure.
  std::optional<JointPath> planLinearMove(mjData* scratch, const Eigen::VectorXd& q0, const Pose& target,
                                          double speed, std::string* reason = nullptr) const;

  /// Computed-torque control with gravity compensation towards (q, qd) commanded; writes the arm's ctrl.
  void control(const mjModel* m, mjData* d, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const;
  /// Adds the joint torques J^T f that make the tool push with force f (world frame, newtons) to the ctrl
  /// that control() wrote; d must hold the current kinematics.
  void addToolForce(const mjModel* m, mjData* d, const Eigen::Vector3d& force) const;
  /// Commands both fingers to an opening per finger (0 closed .. 0.04 open), force-limited by the model.
  void commandGripper(mjData* d, double opening) const;
  /// The opening the fingers are commanded to now.
  double gripperCommand(const mjData* d) const { return d->ctrl[finger_actuator_[0]]; }
  /// The current opening of the fingers (mean of both).
  double gripperOpening(const mjData* d) const;

  /// The tcp site's id.
  int tcpSite() const { return tcp_site_; }
  /// The world positions of the arm's link frames from the base to the tool, for separation monitoring.
  std::vector<Eigen::Vector3d> linkChain(const mjData* d) const;

 private:
  const mjModel* model_;
  std::string prefix_;
  int qpos_[6];
  int dof_[6];
  int actuator_[6];
  int finger_qpos_[2];
  int finger_actuator_[2];
  int tcp_site_;
  std::vector<int> chain_bodies_;
  Eigen::VectorXd lower_, upper_;
  Eigen::VectorXd velocity_limits_;
  double acceleration_limit_;
};

}  // namespace workcell::sim
