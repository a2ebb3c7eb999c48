#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "workcell/robot/import.hpp"

namespace workcell::robot {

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
  /// Damped least squares iterations run; 0 when the target was refused before solving (the reach envelope).
  int iterations = 0;
};

class IkCache;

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

/// One arm of a compiled scene with 4 to 7 hinge joints: kinematics, planning, joint control and its gripper.
///
/// Inverse kinematics solves, by the number of joints N:
///  - N = 6: the full tool pose (position and orientation);
///  - N = 7: the full tool pose, and in the null space of that task a posture task that pulls each joint
///    towards the middle of its range (see setPostureGain());
///  - N = 4 or 5: the tool position and the direction of the tool axis (the tcp site's z axis); the
///    rotation about the tool axis is left free, and IkResult::orientation_error is the angle between the
///    tool axes. A 5-joint arm can usually meet both; a 4-joint arm only the axes its structure allows
///    (e.g. pointing down for a base yaw and three pitch joints).
/// Restarts are drawn from a fixed generator (see kIkAttempts), so a solve is a function of its inputs. A
/// joint without limits is kept within -pi..pi.
class Arm {
 public:
  /// Binds to the joints, actuators, tcp site, chain bodies and fingers that meta names (see RobotMjcf);
  /// throws std::runtime_error naming what is missing, or when the arm has fewer than 4 or more than 7
  /// joints.
  Arm(const mjModel* model, const RobotMjcf& meta, double acceleration_limit = 4.0);

  const std::string& prefix() const { return prefix_; }
  /// The robot's name: the prefix without its trailing '_'.
  std::string name() const;
  /// The number of arm joints (4 to 7).
  int dofs() const { return static_cast<int>(qpos_.size()); }
  const Eigen::VectorXd& velocityLimits() const { return velocity_limits_; }
  double accelerationLimit() const { return acceleration_limit_; }
  Eigen::VectorXd lowerLimits() const { return lower_; }
  Eigen::VectorXd upperLimits() const { return upper_; }

  /// The gain of the null-space posture task of redundant arms (N > 6), per iteration; 0 turns it off.
  void setPostureGain(double gain) { posture_gain_ = gain; }
  double postureGain() const { return posture_gain_; }

  /// The arm's joint angles in d.
  Eigen::VectorXd jointPositions(const mjData* d) const;
  /// Writes the arm joints' positions into d (the rest of d is left as it is; no kinematics is run).
  void setJointPositions(mjData* d, const Eigen::VectorXd& q) const;
  /// The arm's joint velocities in d.
  Eigen::VectorXd jointVelocities(const mjData* d) const;
  /// The tool pose for joint angles q (computed on the scratch data, which it overwrites).
  Pose forwardKinematics(mjData* scratch, const Eigen::VectorXd& q) const;
  /// Attempts of inverseKinematics(): from the seed, then seeded restarts. The first 8 damp by 0.05 for
  /// 300 iterations; later ones damp less near the target for 600, which poses near the joint limits need.
  static constexpr int kIkAttempts = 32;
  /// No tool centre point is ever farther than this from the first joint's anchor [m]: the sum of the fixed
  /// distances along the chain. inverseKinematics() refuses a target beyond it (by more than the solver's
  /// 0.2 mm tolerance) at once.
  double reachBound() const { return reach_bound_; }
  /// Why inverseKinematics() cannot solve target, decided without solving, or nullopt when it may: the reach
  /// bound, then (unless turned off) the reach envelope, which also bounds the wrist: the anchor of the joint
  /// nearest the tool that no later joint moves relative to the tool sits where the target pose puts it, so
  /// it must be within the summed link lengths of the last anchor no joint moves. Conservative: a target
  /// the solver could reach within its tolerances is never refused.
  std::optional<std::string> outOfReach(const Pose& target, bool position_only = false) const;
  /// Turns the reach envelope (the tests of outOfReach() beyond reachBound()) on or off; on by default,
  /// off only to measure what it saves. Results are the same either way but for the reasons of refusals.
  void setReachEnvelope(bool on) { envelope_on_ = on; }
  bool reachEnvelope() const { return envelope_on_; }
  /// Solves go through cache, which answers a solve it has seen (the same inputs bit for bit) with the
  /// same result; null (the default): every solve is solved. Not owned; it must outlive its use here.
  void setIkCache(IkCache* cache) { ik_cache_ = cache; }
  IkCache* ikCache() const { return ik_cache_; }
  /// Damped least squares on the site Jacobian, within joint limits, from a seed (then seeded restarts,
  /// attempts in all, at most kIkAttempts); what is solved depends on dofs() (see the class comment).
  /// position_only solves the position alone. A target outOfReach() refuses is not solved, and through
  /// an IkCache (setIkCache()) a solve seen before is not solved again.
  IkResult inverseKinematics(mjData* scratch, const Pose& target, const Eigen::VectorXd& seed,
                             bool position_only = false, int attempts = kIkAttempts) const;

  /// A joint-space move from q0 to q1 with one synchronised trapezoidal profile within the velocity and
  /// acceleration limits.
  JointPath planJointMove(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1) const;
  /// Where the arm's collision geometry, moved along the path (sampled every `step` seconds and at its
  /// end), first goes into a fixture or another arm as scratch holds them: "GEOM into OTHER at T s";
  /// nullopt when the path is clear. Parts and people are not obstacles here (parts are what the arm
  /// handles; people are kept clear by speed and separation monitoring). Writes the arm's joints of scratch.
  /// When with_arm is given, it is set to whether what the path goes into is another arm.
  std::optional<std::string> pathCollision(mjData* scratch, const JointPath& path, double step = 0.04,
                                           bool* with_arm = nullptr) const;
  /// Where the arm's collision geometry at joint angles q goes into a fixture or another arm as scratch
  /// holds them ("GEOM into OTHER"), as pathCollision() judges it; nullopt when clear. Writes scratch.
  /// When with_arm is given, it is set to whether that is another arm.
  std::optional<std::string> collisionAt(mjData* scratch, const Eigen::VectorXd& q, bool* with_arm = nullptr) const;
  /// A straight-line move of the tool from the pose at q0 to target at a tool speed (m/s), solved by IK
  /// along the line and slowed down wherever a joint would exceed its velocity limit. Empty on IK failure.
  std::optional<JointPath> planLinearMove(mjData* scratch, const Eigen::VectorXd& q0, const Pose& target,
                                          double speed, std::string* reason = nullptr) const;

  /// Computed-torque control with gravity compensation towards (q, qd) commanded; writes the arm's ctrl.
  void control(const mjModel* m, mjData* d, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const;
  /// Adds the joint torques J^T f that make the tool push with force f (world frame, newtons) to the ctrl
  /// that control() wrote; d must hold the current kinematics.
  void addToolForce(const mjModel* m, mjData* d, const Eigen::Vector3d& force) const;

  /// True when the arm has driven fingers.
  bool hasGripper() const { return !fingers_.empty(); }
  /// The widest opening every driven finger can reach (metres from closed); 0 without a gripper.
  double maxOpening() const;
  /// Commands each driven finger to an opening in metres from its closed position (0 closed), clamped to
  /// its range; force-limited by the model. Does nothing without a gripper.
  void commandGripper(mjData* d, double opening) const;
  /// Puts each driven finger's joint at an opening in metres from closed, clamped to its range (for
  /// planning on scratch data; no kinematics is run). Does nothing without a gripper.
  void setGripperOpening(mjData* d, double opening) const;
  /// The opening the fingers are commanded to now (of the first driven finger); 0 without a gripper.
  double gripperCommand(const mjData* d) const;
  /// The current opening of the fingers: the mean over the driven fingers; 0 without a gripper.
  double gripperOpening(const mjData* d) const;

  /// The angle [rad] about the tool axis from the tool frame's x axis to the direction the fingers open
  /// in, within a half turn of 0 (0 for the shipped grippers and without fingers): a grasp at yaw y turns
  /// the tool by y + fingerYaw(), so that its fingers open along the world direction at y.
  double fingerYaw() const { return finger_yaw_; }
  /// How far behind the tcp, along the approach axis, the hand begins [m]: the collision geometry fixed
  /// to the last arm joint's body, fingers excepted (+infinity when there is none). A part taller than
  /// this above the grasp point would be pressed by the palm.
  double palmClearance() const { return palm_clearance_; }
  /// The tcp site's id.
  int tcpSite() const { return tcp_site_; }
  /// The world positions of the arm's link frames from the base to the tool, for separation monitoring.
  std::vector<Eigen::Vector3d> linkChain(const mjData* d) const;

 private:
  friend class IkCache;
  // the MuJoCo names to bind to
  struct Binding {
    std::vector<std::string> joints, actuators;
    std::string tcp_site;
    std::vector<std::string> chain_bodies;
    std::vector<std::string> finger_joints, finger_actuators;
    std::vector<double> finger_closed, finger_open;  // empty: the joint ranges
    std::vector<double> lower, upper;                // for joints without limits; empty: -pi..pi
    std::vector<std::pair<std::string, double>> gravcomp;  // bodies and their share (RobotMjcf::gravcomp)
    std::string source;                              // for messages
  };
  struct Finger {
    int qpos = -1;
    int actuator = -1;
    double closed = 0;     // joint value when closed
    double open = 0;       // joint value when fully open
    double direction = 1;  // +1 when opening increases the joint value
    int joint = -1;
    double lever = 1;      // metres the pad travels per unit of the joint: 1 for a slide, the pad's radius for a hinge
  };
  void bind(const Binding& b);
  // bind()'s steps, in order. The arm's joints: their addresses, actuators and limits
  void bindJoints(const Binding& b);
  // the fingers: their addresses, actuators and closed and open values
  void bindFingers(const Binding& b);
  // the reach ball and envelope from the reference pose d; joints receives the arm's joint ids
  void bindReach(const Binding& b, const mjData* d, std::vector<int>& joints);
  // how far behind the tcp the hand's own geometry begins (palm_clearance_)
  void bindPalmClearance(const Binding& b, const mjData* d);
  // each hinged finger's lever, and which of its ends closes
  void bindFingerGeometry(const mjData* d);
  // the direction the fingers open in about the tool axis (finger_yaw_)
  void bindFingerYaw(const mjData* d);
  // kin_model_ and coll_model_, the views of the model solveIk and collisionAt compute on
  void bindModelViews();
  // the rest of the arm's kinematic tree a solve reads, and its gravity compensation
  void bindTreeState(const Binding& b, const std::vector<int>& joints);
  // the reach envelope's geometry, from the chain at its reference pose
  void bindReachEnvelope(const mjData* d, const std::vector<int>& joints);
  // why target cannot be solved (the reason, and how far beyond reach it is), or nullopt
  struct Refusal {
    std::string reason;
    double excess = 0;  // metres
  };
  std::optional<Refusal> refusal(const Pose& target, bool position_only) const;
  // inverseKinematics() without the cache; restarts, when given, receives the closest result of the
  // restarts alone (attempts 1 on), as a solve that kept no result of attempt 0 would have it
  IkResult solve(mjData* scratch, const Pose& target, const Eigen::VectorXd& seed, bool position_only,
                 int attempts, IkResult* restarts = nullptr) const;
  template <int Cols>
  IkResult solveIk(mjData* scratch, const Pose& target, const Eigen::VectorXd& seed, bool position_only,
                   int attempts, IkResult* restarts) const;

  // forwardKinematics() on kin_model_: the same tool pose, bit for bit (solveIk's loop)
  Pose tcpPose(mjData* scratch, const Eigen::VectorXd& q) const;
  // the tcp's pose at q, the arm's joints set and mj_kinematics run on m (model_ or a view of it)
  Pose tcpPoseOn(const mjModel* m, mjData* scratch, const Eigen::VectorXd& q) const;
  // whether a body of this root (not the arm's own) is an obstacle for collisionAt: not a part, not a person
  bool obstacleRoot(int root) const;

  const mjModel* model_;
  // a shallow copy of *model_ (the same arrays) without its geoms, the bodies after the arm's tree and the
  // sites after the tcp: mj_kinematics and mj_comPos then compute the arm's bodies, its tcp and its
  // subtree centre of mass exactly as on *model_ (nothing of them depends on what is left out). Only for
  // solveIk (mj_kinematics, mj_comPos, mj_jacSite); never freed, it owns nothing
  mjModel kin_model_{};
  // a shallow copy of *model_ whose contact bitmasks keep only the pairs of one of this arm's geoms and an
  // obstacle (what collisionAt looks for; the other contacts it skips), with their bits unchanged: those
  // pairs are collided as on *model_, in the same order. Its bitmask arrays are in coll_masks_
  mjModel coll_model_{};
  std::shared_ptr<std::vector<int>> coll_masks_;
  std::string prefix_;
  std::vector<int> qpos_;
  std::vector<int> dof_;
  std::vector<int> actuator_;
  std::vector<Finger> fingers_;
  double finger_yaw_ = 0;
  double palm_clearance_ = 0;
  int tcp_site_ = -1;
  std::vector<int> chain_bodies_;
  Eigen::Vector3d reach_origin_ = Eigen::Vector3d::Zero();  // the first joint's anchor in the world
  double reach_bound_ = 0;  // no tcp position is farther from reach_origin_ [m]
  // the reach envelope (see outOfReach()); without a wrist (a chain it cannot bound) only the ball
  bool envelope_on_ = true;
  bool envelope_bound_ = false;        // the chain is one the envelope holds for
  std::string envelope_origin_joint_;  // the last joint whose anchor no joint moves
  Eigen::Vector3d envelope_origin_ = Eigen::Vector3d::Zero();
  double envelope_reach_ = 0;  // of the tcp from envelope_origin_ [m]
  double envelope_slack_ = 0;  // for anchors almost, but not exactly, on the axes [m]
  bool has_wrist_ = false;
  std::string wrist_joint_;
  Eigen::Vector3d wrist_in_tool_ = Eigen::Vector3d::Zero();  // its anchor in the tcp frame
  double wrist_reach_ = 0;  // of the wrist anchor from envelope_origin_ [m]
  double wrist_slack_ = 0;
  std::vector<int> tree_qpos_;  // the other joints of the arm's kinematic tree (fingers): IK depends on them
  std::vector<std::pair<int, double>> gravcomp_;  // bodies whose gravity the model compensates, and the share
  std::vector<int> tree_dofs_;  // every dof of the arm's kinematic tree, when gravcomp_ is not empty
  IkCache* ik_cache_ = nullptr;
  Eigen::VectorXd lower_, upper_;
  Eigen::VectorXd velocity_limits_;
  double acceleration_limit_;
  double posture_gain_ = 0.5;
};

/// Inverse kinematics solutions by everything a solve depends on: the arm, the target, the seed, the
/// position_only flag, the attempts, the posture gain, the reach envelope setting and the joints of the
/// arm's kinematic tree in the scratch data (its fingers); the arm's own joints do not count, a solve
/// sets them first. A solve seen before, bit for bit, is answered with its result. It also counts
/// solves, for benchmarks. Used by one thread at a time; the arms it has served must outlive it (or
/// clear() it).
///
/// The restart budget: restarts do not depend on the seed (they come from a fixed generator), so when
/// no restart reached a target, none will from another seed. Such a target is then solved from a new
/// seed by the seed's own attempt alone. Whether a solve succeeds is therefore never changed, and a
/// success is the full solve's, bit for bit. A failure answered so is the closer (by the solver's own
/// rule) of that attempt and the restarts' closest result seen the first time: its q, errors, reason
/// and iterations may differ from a full solve's, and which seed was solved first decides them.
/// Restarts are thus paid once per target and not once per seed.
class IkCache {
 public:
  /// What the solves through a cache cost.
  struct Counts {
    long requests = 0;    // solves asked for
    long hits = 0;        // answered from the cache
    long refused = 0;     // of those solved, refused before solving (outOfReach())
    long iterations = 0;  // damped least squares iterations run
    long restarts_skipped = 0;  // solves of a target no restart had reached, from a new seed (the budget)
  };
  /// remember false only counts (for benchmarks: what the cache saves); beyond capacity entries the
  /// cache starts again empty.
  explicit IkCache(bool remember = true, std::size_t capacity = 20000) : remember_(remember), capacity_(capacity) {}
  /// arm.inverseKinematics(...) through the cache.
  IkResult solve(const Arm& arm, mjData* scratch, const Pose& target, const Eigen::VectorXd& seed, bool position_only,
                 int attempts);
  const Counts& counts() const { return counts_; }
  std::size_t size() const { return entries_.size(); }
  /// Forgets every solution and every missed target; the counts stay.
  void clear() {
    entries_.clear();
    missed_.clear();
  }

 private:
  bool remember_;
  std::size_t capacity_;
  std::map<std::vector<std::uint64_t>, IkResult> entries_;  // by the bits of the inputs
  // targets no restart reached, by the bits of every input but the seed: the restarts' closest result
  std::map<std::vector<std::uint64_t>, IkResult> missed_;
  Counts counts_;
};

}  // namespace workcell::robot
