#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "workcell/job/job.hpp"
#include "workcell/robot/arm.hpp"

namespace workcell::sim {

/// What the primitives of one arm need from the workcell: the model, the live data, a scratch data for
/// planning, and where the named parts and slots are.
struct PrimitiveWorld {
  const mjModel* model = nullptr;
  mjData* data = nullptr;
  mjData* scratch = nullptr;
  /// Puts every arm but the one named at its ready pose in d: what a plan that another arm blocks is
  /// tried against, to tell a wait for that arm from a plan that cannot be made. Empty: no such wait.
  std::function<void(const std::string& arm, mjData* d)> others_at_rest;
  /// The world position of a part (its body) or a slot (its site); nullopt when there is no such name.
  std::optional<Eigen::Vector3d> positionOf(const std::string& name) const;
  /// The body id of a part, or -1.
  int partBody(const std::string& name) const;
};

/// One step of a planned sequence: when it starts and ends (seconds from the sequence's start, or from
/// now for what remains of a running one) and, for a motion, where it takes the tool centre point.
struct PlannedStep {
  double start = 0;
  double end = 0;
  bool motion = false;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
};

/// The outcome of a primitive that ended.
struct PrimitiveOutcome {
  bool ok = true;
  std::string reason;
  bool timed_out = false;  ///< it failed because the sequence ran past its timeout
};

/// Runs the typed primitives of one task on one arm (docs/method.md section 3): plans each from the arm's state when it starts, estimates
/// the whole sequence before running, steps the controller every physics step, and fails (as a value) on
/// no IK solution, a pick or grasp on an arm without a gripper, a grasp that closed on nothing, a part lost
/// while carrying, or a timeout. Works for arms of any supported number of joints (Arm::dofs()).
class PrimitiveRunner {
 public:
  PrimitiveRunner(const robot::Arm& arm, std::vector<job::Primitive> primitives);
  ~PrimitiveRunner();
  PrimitiveRunner(PrimitiveRunner&&) noexcept;
  PrimitiveRunner& operator=(PrimitiveRunner&&) noexcept;

  /// The planned duration of the whole sequence from joint angles q0 with the gripper at opening0;
  /// nullopt (with the reason) when some primitive cannot be planned.
  std::optional<double> estimate(const PrimitiveWorld& world, const Eigen::VectorXd& q0,
                                 std::string* reason = nullptr, std::vector<PlannedStep>* schedule = nullptr) const;
  /// What remains of the running sequence, its times from now; nullopt before its first step (nothing
  /// planned yet).
  std::optional<std::vector<PlannedStep>> remaining(double now) const;
  /// Advances by one physics step of dt at time now: writes the arm's controls. speed scales the motion
  /// along planned paths (1 full, 0 stopped: speed and separation monitoring). Returns the outcome when
  /// the sequence ended (all done, or one failed), nullopt while it runs.
  std::optional<PrimitiveOutcome> step(const PrimitiveWorld& world, double now, double dt, double speed = 1.0);
  /// Holds the arm still at its last command (used while no task runs).
  void hold(const PrimitiveWorld& world) const;
  /// Asked before each motion of the sequence starts, with where it takes the tool centre point: true
  /// lets it go, false holds the arm where it is and asks again at the next step (a shared zone that
  /// another worker holds). No gate: every motion goes.
  using MotionGate = std::function<bool(const Eigen::Vector3d& target)>;
  void setGate(MotionGate gate);
  /// Seconds of simulation time the sequence was held back (waiting at its gate, or slowed and stopped
  /// by speed and separation monitoring); they do not count to its timeout.
  double waited() const;
  /// The part the gripper holds now, or empty.
  const std::string& held() const;
  /// Where the current motion takes the tool, once it has passed the gate; null between motions.
  const Eigen::Vector3d* heading() const;
  /// The estimate made when the sequence started.
  double startEstimate() const { return start_estimate_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double start_estimate_ = 0;
};

/// Holds an idle arm at joint angles q with gravity compensation.
void holdArm(const robot::Arm& arm, const PrimitiveWorld& world, const Eigen::VectorXd& q, double opening);

}  // namespace workcell::sim
