#pragma once

// A collision-free joint-space path between two configurations of an arm, for the moves that neither the
// direct path nor the way round above can make: RRT-Connect (OMPL) and a shortcut pass of our own.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

namespace workcell::robot {

class Arm;
struct IkResult;
struct Pose;

/// How hard the planner tries.
struct JointPlannerOptions {
  int max_iterations = 3000;  ///< RRT-Connect iterations before giving up (no wall clock: deterministic)
  double resolution = 0.02;   ///< the largest joint step [rad] between collision checks along a segment
};

/// The answer of planCollisionFree(): waypoints from q0 to q1 (both included) with straight joint-space
/// segments between them, or why there are none.
struct JointPlan {
  std::vector<Eigen::VectorXd> waypoints;
  std::string reason;      ///< empty on success
  int iterations = 0;      ///< RRT-Connect iterations used
  bool ok() const { return reason.empty(); }
};

/// Plans a joint-space path from q0 to q1 along which the arm's collision geometry stays clear of the
/// fixtures and the other arms as scratch holds them (Arm::collisionAt()), within the joint limits. The
/// random draws come from a generator seeded with the query itself, so the same query gives the same
/// path on every run and thread. Writes scratch.
JointPlan planCollisionFree(const Arm& arm, mjData* scratch, const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
                            const JointPlannerOptions& options = {});

/// Inverse kinematics for target whose answer leaves the arm clear of the fixtures and the other arms
/// (Arm::collisionAt()): the solve from seed when it is clear, else solves from seeds spread over the
/// joint ranges by a generator seeded with the target, `tries` of them at most. The first clear answer,
/// else the solve from seed as it was (ok, but colliding; or failed). Writes scratch.
IkResult clearInverseKinematics(const Arm& arm, mjData* scratch, const Pose& target, const Eigen::VectorXd& seed,
                                int tries = 12);

/// Wall time spent planning in this process, for benchmarks only (nothing in an episode reads it).
struct PlanningTime {
  double sequence_seconds = 0;  ///< planning primitive sequences (estimates and task starts), planner included
  double planner_seconds = 0;   ///< in planCollisionFree
  long planner_queries = 0;
};
/// The totals so far; thread-safe.
PlanningTime planningTime();
/// Adds to the sequence-planning total (PrimitiveRunner); thread-safe.
void addSequencePlanningTime(double seconds);

}  // namespace workcell::robot
