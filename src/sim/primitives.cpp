#include "workcell/sim/primitives.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <variant>

#include "workcell/mujoco/geometry.hpp"
#include "workcell/robot/joint_planner.hpp"

namespace workcell::sim {

namespace {

constexpr double kApproachHeight = 0.12;  // metres above a part or slot before going straight down
constexpr double kOpenWidth = 0.04;       // finger opening when open, unless the fingers open less wide
constexpr double kLinearSpeed = 0.15;     // m/s for straight-line approach and retreat
constexpr double kLostDistance = 0.02;    // a carried part that drifts this far from its grasp has slipped
constexpr double kClearance = 0.15;       // metres the tool rises above both ends to go round a collision
constexpr double kPalmMargin = 0.005;     // metres between a grasped part's top and the palm
constexpr double kReplanInterval = 0.1;  // seconds between looks while another arm is in the way
constexpr double kBlockedLimit = 30;      // seconds an arm waits for another arm to clear its way

// the tool pointing straight down, turned by yaw about the vertical
Eigen::Quaterniond toolDown(double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())) *
         Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
}

// how wide an arm's fingers open to take or let go of a part
double openWidth(const robot::Arm& arm) { return std::min(kOpenWidth, arm.maxOpening()); }

Eigen::Vector3d toEigen(const job::Vec3& v) { return {v[0], v[1], v[2]}; }

constexpr double kDegrees = M_PI / 180;

struct Step {
  enum Kind { kPath, kClose, kOpen, kWait, kPress } kind = kWait;
  robot::JointPath path;
  double duration = 0;  // planned (kWait, kPress: exact)
  double force = 0;     // kPress: newtons, pushing down
  std::string part;     // kClose: the part to hold
  double raise = 0;     // kClose: how much higher than the job says the part is taken
  std::string what;     // for messages
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  // kPath: where the tool centre point ends
  bool gate_passed = false;                          // kPath: the gate let it go
};

// the tool poses of a move, false when it names no target (an unknown name is the caller's to report)
bool moveTarget(const PrimitiveWorld& w, const job::MovePrimitive& mv, robot::Pose& target) {
  target.orientation = toolDown(mv.yaw_deg * kDegrees);
  if (!mv.to.empty()) {
    const auto at = w.positionOf(mv.to);
    if (!at) return false;
    target.position = *at + Eigen::Vector3d(0, 0, mv.height);
    return true;
  }
  if (!mv.position) return false;
  target.position = toEigen(*mv.position);
  return true;
}

// above the part, and where the fingertips take it: a little below the part's centre, so that its centre
// of mass sits between the pads
std::pair<robot::Pose, robot::Pose> pickPoses(const Eigen::Vector3d& at, const job::PickPrimitive& pk, double finger_yaw) {
  const double yaw = pk.yaw_deg * kDegrees + finger_yaw;
  return {robot::Pose{at + Eigen::Vector3d(0, 0, kApproachHeight), toolDown(yaw)},
          robot::Pose{at + Eigen::Vector3d(0, 0, pk.grasp_height), toolDown(yaw)}};
}

// above the slot or position, and where the part is let go
std::pair<robot::Pose, robot::Pose> placePoses(const Eigen::Vector3d& at, const job::PlacePrimitive& pl, double finger_yaw) {
  const double yaw = pl.yaw_deg * kDegrees + finger_yaw;
  return {robot::Pose{at + Eigen::Vector3d(0, 0, kApproachHeight + pl.height), toolDown(yaw)},
          robot::Pose{at + Eigen::Vector3d(0, 0, pl.height), toolDown(yaw)}};
}

}  // namespace

std::optional<Eigen::Vector3d> PrimitiveWorld::positionOf(const std::string& name) const {
  const int body = mj_name2id(model, mjOBJ_BODY, name.c_str());
  if (body >= 0) return Eigen::Vector3d(data->xpos[3 * body], data->xpos[3 * body + 1], data->xpos[3 * body + 2]);
  const int site = mj_name2id(model, mjOBJ_SITE, name.c_str());
  if (site >= 0) {
    return Eigen::Vector3d(data->site_xpos[3 * site], data->site_xpos[3 * site + 1], data->site_xpos[3 * site + 2]);
  }
  return std::nullopt;
}

int PrimitiveWorld::partBody(const std::string& name) const { return mj_name2id(model, mjOBJ_BODY, name.c_str()); }

namespace {

// How starting the sequence went: started, holding while another arm blocks it, or failed.
enum class Start { kStarted, kHolding, kFailed };
// How far one physics step took the current step: still running, done, or failed.
enum class Progress { kRunning, kDone, kFailed };

// Where a body sits in the tool frame of the arm's tcp.
Eigen::Vector3d inToolFrame(const PrimitiveWorld& world, const robot::Arm& arm, int body) {
  const int site = arm.tcpSite();
  Eigen::Map<const Eigen::Vector3d> tcp(world.data->site_xpos + 3 * site);
  Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rot(world.data->site_xmat + 9 * site);
  return rot.transpose() * (Eigen::Vector3d(world.data->xpos + 3 * body) - tcp);
}

// the highest point of a part's geoms as they are now (-infinity for an unknown part)
double partTop(const PrimitiveWorld& w, const std::string& part) {
  const int body = w.partBody(part);
  double top = -std::numeric_limits<double>::infinity();
  const double up[3] = {0, 0, 1};
  for (int g = 0; body >= 0 && g < w.model->ngeom; ++g) {
    if (w.model->geom_bodyid[g] == body) top = std::max(top, mujoco::geomSupport(w.model, w.data, g, up));
  }
  return top;
}

// One plan in progress: the steps so far and the joint angles the last one ends at. A primitive that
// cannot be planned says why in *reason, when reason is given.
struct SequencePlanner {
  const robot::Arm& arm;
  const PrimitiveWorld& w;
  Eigen::VectorXd q;
  std::string* reason;
  std::vector<Step> out;
  double held_raise;  // how much higher than its job says the part held was taken

  // false, with why as the reason
  bool refuse(const std::string& why) {
    if (reason != nullptr) *reason = why;
    return false;
  }

  // a joint-space motion along path, ending with the tool at target
  void motion(robot::JointPath path, const Eigen::Vector3d& target, const std::string& what) {
    Step s;
    s.kind = Step::kPath;
    s.path = std::move(path);
    s.duration = s.path.duration();
    s.what = what;
    s.target = target;
    out.push_back(std::move(s));
  }

  // a motion to target, in joint space; round a collision when the direct path has one
  bool jointMoveTo(const robot::Pose& target, const std::string& what) {
    // an answer that puts a link into a fixture is no answer when another one is clear
    robot::IkResult ik = robot::clearInverseKinematics(arm, w.scratch, target, q);
    if (!ik.ok) return refuse(what + ": " + ik.reason);
    robot::JointPath path = arm.planJointMove(q, ik.q);
    bool with_arm = false;
    const std::optional<std::string> hit = arm.pathCollision(w.scratch, path, 0.04, &with_arm);
    if (!hit) {
      motion(std::move(path), target.position, what);
      q = ik.q;
      return true;
    }
    if (roundAbove(target, what)) return true;
    // another arm in the way while arms move: the sequence waits for it (PrimitiveRunner::step)
    if (with_arm && w.others_at_rest) {
      return refuse(what + ": the path collides (" + *hit + ") and no way round above it is clear");
    }
    // neither: a sampling-based planner looks for a way round in joint space
    std::string planner_reason;
    if (roundByPlanner(ik.q, target, what, planner_reason)) return true;
    return refuse(what + ": the path collides (" + *hit + "), no way round above it is clear, and the planner found " +
                  "none (" + planner_reason + ")");
  }

  // the direct path collides: go round above, the tool raised clear of both ends: over to above the
  // target and straight down onto it, else first straight up from where it is
  bool roundAbove(const robot::Pose& target, const std::string& what) {
    const robot::Pose from = arm.forwardKinematics(w.scratch, q);
    const double clear = std::max(from.position.z(), target.position.z()) + kClearance;
    robot::Pose over = target, up = from;
    over.position.z() = clear;
    up.position.z() = clear;
    for (const std::vector<robot::Pose>& route :
         {std::vector<robot::Pose>{over, target}, std::vector<robot::Pose>{up, over, target}}) {
      std::vector<std::pair<robot::JointPath, Eigen::Vector3d>> legs;
      Eigen::VectorXd at = q;
      bool ok = true;
      for (const robot::Pose& via : route) {
        const robot::IkResult leg = arm.inverseKinematics(w.scratch, via, at);
        if (!leg.ok) {
          ok = false;
          break;
        }
        robot::JointPath p = arm.planJointMove(at, leg.q);
        if (arm.pathCollision(w.scratch, p)) {
          ok = false;
          break;
        }
        legs.emplace_back(std::move(p), via.position);
        at = leg.q;
      }
      if (!ok) continue;
      for (std::size_t k = 0; k < legs.size(); ++k) {
        motion(std::move(legs[k].first), legs[k].second, k + 1 < legs.size() ? what + " (round a collision)" : what);
      }
      q = at;
      return true;
    }
    return false;
  }

  // a way round to goal (the joint angles of target) from the sampling-based planner, when it finds one
  // whose legs are clear; planner_reason receives why it found none
  bool roundByPlanner(const Eigen::VectorXd& goal, const robot::Pose& target, const std::string& what,
                      std::string& planner_reason) {
    const robot::JointPlan round = robot::planCollisionFree(arm, w.scratch, q, goal);
    if (round.ok()) {
      std::vector<robot::JointPath> legs;
      for (std::size_t k = 1; k < round.waypoints.size(); ++k) {
        legs.push_back(arm.planJointMove(round.waypoints[k - 1], round.waypoints[k]));
        if (arm.pathCollision(w.scratch, legs.back())) {
          legs.clear();
          break;
        }
      }
      if (!legs.empty()) {
        for (std::size_t k = 0; k < legs.size(); ++k) {
          const Eigen::Vector3d at = arm.forwardKinematics(w.scratch, round.waypoints[k + 1]).position;
          motion(std::move(legs[k]), k + 1 < legs.size() ? at : target.position,
                 k + 1 < legs.size() ? what + " (round a collision)" : what);
        }
        q = goal;
        return true;
      }
    }
    planner_reason = round.reason;
    return false;
  }

  // a straight-line motion of the tool to target
  bool lineTo(const robot::Pose& target, const std::string& what) {
    std::string why;
    auto path = arm.planLinearMove(w.scratch, q, target, kLinearSpeed, &why);
    if (!path) return refuse(what + ": " + why);
    // a straight approach or retreat has no way round: one that collides fails
    if (const auto hit = arm.pathCollision(w.scratch, *path))
      return refuse(what + ": the path collides (" + *hit + ")");
    Step s;
    s.kind = Step::kPath;
    s.path = std::move(*path);
    s.duration = s.path.duration();
    s.what = what;
    s.target = target.position;
    q = s.path.points.back();
    out.push_back(std::move(s));
    return true;
  }

  // a gripper step: kClose on part, or kOpen
  void gripper(Step::Kind kind, const std::string& part, const std::string& what) {
    Step s;
    s.kind = kind;
    s.duration = kind == Step::kClose ? 0.6 : 0.4;
    s.part = part;
    s.what = what;
    out.push_back(std::move(s));
  }

  // a step that keeps the pose for a time: kWait, or kPress pushing down with force
  void keepPose(Step::Kind kind, double duration, double force, const std::string& what) {
    Step s;
    s.kind = kind;
    s.duration = duration;
    s.force = force;
    s.what = what;
    out.push_back(std::move(s));
  }

  // why a gripper primitive cannot be planned for an arm without one
  std::string noGripper() const { return "robot '" + arm.name() + "' has no gripper"; }

  // a pick: open, above the part, down to the grasp, close on it, and lift it
  bool pick(const job::PickPrimitive& pk) {
    if (!arm.hasGripper()) return refuse("pick " + pk.part + ": " + noGripper());
    const auto at = w.positionOf(pk.part);
    if (!at) return refuse("pick: unknown part '" + pk.part + "'");
    // the open fingers must reach round the part: when they would go into a fixture at the grasp, the
    // grasp turned a quarter about the tool axis is taken if its fingers are clear
    auto [above, grasp] = pickPoses(*at, pk, arm.fingerYaw());
    // a part taller than the fingers reach up from the grasp is taken higher, the palm clear of its top
    const double top = partTop(w, pk.part);
    const double raised = std::max(0.0, top + kPalmMargin - arm.palmClearance() - grasp.position.z());
    grasp.position.z() += raised;
    gripper(Step::kOpen, "", "open");
    if (!jointMoveTo(above, "pick: approach " + pk.part)) return false;
    if (!lineTo(grasp, "pick: descend to " + pk.part)) return false;
    gripper(Step::kClose, pk.part, "grasp " + pk.part);
    out.back().raise = raised;
    if (!lineTo(above, "pick: lift " + pk.part)) return false;
    held_raise = raised;
    return true;
  }

  // a place: above the slot, down into it, let go, and retreat
  bool place(const job::PlacePrimitive& pl) {
    std::optional<Eigen::Vector3d> at;
    if (!pl.slot.empty()) {
      at = w.positionOf(pl.slot);
      if (!at) return refuse("place: unknown slot '" + pl.slot + "'");
    } else if (pl.position) {
      at = toEigen(*pl.position);
    }
    if (!at) return refuse("place: expected 'slot: NAME' or 'position: \"x y z\"'");
    auto [above, down] = placePoses(*at, pl, arm.fingerYaw());
    // a part taken higher up is let go as much higher, so that it meets the slot as planned
    above.position.z() += held_raise;
    down.position.z() += held_raise;
    if (!jointMoveTo(above, "place: approach slot")) return false;
    if (!lineTo(down, "place: descend into slot")) return false;
    gripper(Step::kOpen, "", "release");
    return lineTo(above, "place: retreat");
  }

  // the steps of one primitive
  bool add(const job::Primitive& step) {
    if (const auto* mv = std::get_if<job::MovePrimitive>(&step)) {
      robot::Pose target;
      if (!mv->to.empty() && !w.positionOf(mv->to)) return refuse("move: unknown body or site '" + mv->to + "'");
      if (!moveTarget(w, *mv, target)) return refuse("move: expected 'to: NAME' or 'position: \"x y z\"'");
      return jointMoveTo(target, "move");
    }
    if (const auto* pk = std::get_if<job::PickPrimitive>(&step)) return pick(*pk);
    if (const auto* pl = std::get_if<job::PlacePrimitive>(&step)) return place(*pl);
    if (const auto* gr = std::get_if<job::GraspPrimitive>(&step)) {
      if (!arm.hasGripper()) return refuse("grasp " + gr->part + ": " + noGripper());
      gripper(Step::kClose, gr->part, "grasp " + gr->part);
    } else if (std::holds_alternative<job::ReleasePrimitive>(step)) {
      gripper(Step::kOpen, "", "release");
    } else if (const auto* hd = std::get_if<job::HoldPrimitive>(&step)) {
      keepPose(Step::kWait, hd->duration, 0, "hold");
    } else if (const auto* pr = std::get_if<job::PressPrimitive>(&step)) {
      // keep the pose and push straight down with a force, for a time
      keepPose(Step::kPress, pr->duration, pr->force, "press");
    }
    return true;
  }
};

}  // namespace

struct PrimitiveRunner::Impl {
  const robot::Arm& arm;
  std::vector<job::Primitive> specs;
  std::vector<Step> steps;
  std::size_t current = 0;
  double step_start = -1;
  double sequence_start = -1;
  double timeout = 0;
  Eigen::VectorXd last_q;
  double open_width;
  double last_opening;
  // the part held, and where it sat in the tool frame when grasped
  std::string held;
  double held_raise = 0;  // how much higher than its job says the held part was taken (kPalmMargin)
  Eigen::Vector3d held_offset = Eigen::Vector3d::Zero();
  double stable_since = -1;
  double previous_opening = -1;
  double open_from = -1;
  double path_time = 0;  // time along the current path, advanced by dt x speed
  MotionGate gate;       // asked before each motion
  double waited = 0;     // seconds held back: at the gate, or slowed and stopped near a person
  double blocked_since = -1;  // when another arm's pose first kept the sequence from being planned
  double replan_at = -1;      // when to look again while blocked
  std::vector<Step> blocked_plan;  // the plan with the other arms at rest, started once it is clear
  std::string blocked_why;         // why the plan against the scene as it was failed

  explicit Impl(const robot::Arm& a, std::vector<job::Primitive> s)
      : arm(a), specs(std::move(s)), open_width(openWidth(a)), last_opening(open_width) {}

  // the first pose of the primitives the arm's reach envelope refuses, as the plan would say it; up to a
  // step the plan fails for another reason (no gripper, an unknown name), which the plan reports
  std::optional<std::string> outOfReach(const PrimitiveWorld& w) const {
    for (const job::Primitive& step : specs) {
      std::vector<std::pair<robot::Pose, std::string>> poses;
      if (const auto* mv = std::get_if<job::MovePrimitive>(&step)) {
        robot::Pose target;
        if (!moveTarget(w, *mv, target)) return std::nullopt;
        poses.emplace_back(target, "move");
      } else if (const auto* pk = std::get_if<job::PickPrimitive>(&step)) {
        const auto at = w.positionOf(pk->part);
        if (!arm.hasGripper() || !at) return std::nullopt;
        const auto [above, grasp] = pickPoses(*at, *pk, arm.fingerYaw());
        poses.emplace_back(above, "pick: approach " + pk->part);
        poses.emplace_back(grasp, "pick: descend to " + pk->part);
      } else if (std::holds_alternative<job::GraspPrimitive>(step)) {
        if (!arm.hasGripper()) return std::nullopt;
      } else if (const auto* pl = std::get_if<job::PlacePrimitive>(&step)) {
        std::optional<Eigen::Vector3d> at;
        if (!pl->slot.empty()) at = w.positionOf(pl->slot);
        else if (pl->position) at = toEigen(*pl->position);
        if (!at) return std::nullopt;
        const auto [above, down] = placePoses(*at, *pl, arm.fingerYaw());
        poses.emplace_back(above, "place: approach slot");
        poses.emplace_back(down, "place: descend into slot");
      }
      for (const auto& [pose, what] : poses) {
        if (auto why = arm.outOfReach(pose)) return what + ": " + *why;
      }
    }
    return std::nullopt;
  }

  // expands the primitives into steps from q0; nullopt with a reason when one cannot be planned
  std::optional<std::vector<Step>> plan(const PrimitiveWorld& w, Eigen::VectorXd q, std::string* reason) const {
    // every pose the plan goes through must be within the arm's reach envelope: one that is not fails the
    // plan before any solve (a plan that would have failed at a pose before it fails here instead)
    if (arm.reachEnvelope()) {
      if (auto why = outOfReach(w)) {
        if (reason != nullptr) *reason = *why;
        return std::nullopt;
      }
    }
    SequencePlanner planner{arm, w, std::move(q), reason, {}, held_raise};
    for (const job::Primitive& step : specs) {
      if (!planner.add(step)) return std::nullopt;
    }
    return std::move(planner.out);
  }

  // step()'s parts. Starts the sequence: plans it from where the arm is, or waits while another arm's
  // pose blocks it; total receives the planned duration once it has started
  Start start(const PrimitiveWorld& world, double now, double dt, std::string& why, double& total);
  // the plan from the arm's pose, or, when another arm's pose alone blocks it, nullopt with the plan
  // against the arms at rest kept to start once its paths are clear
  std::optional<std::vector<Step>> planOrWait(const PrimitiveWorld& world, double now, std::string& why);
  // the plan kept while blocked, when its paths are now clear
  std::optional<std::vector<Step>> blockedPlanIfClear(const PrimitiveWorld& world);
  // holds the arm where it was told to, a step that does not count to the sequence's own time
  void holdAndWait(const PrimitiveWorld& world, double dt);
  // the current step's part of one physics step, by its kind
  Progress followPath(Step& s, const PrimitiveWorld& world, double now, double dt, double speed, std::string& why);
  Progress moveFingers(const Step& s, const PrimitiveWorld& world, double now, double t, std::string& why);
  Progress holdStill(const Step& s, const PrimitiveWorld& world, double t);
  // on to the next step, with its own clock and finger watch
  void nextStep(double now);
};

PrimitiveRunner::PrimitiveRunner(const robot::Arm& arm, std::vector<job::Primitive> primitives)
    : impl_(std::make_unique<Impl>(arm, std::move(primitives))) {}
PrimitiveRunner::~PrimitiveRunner() = default;
PrimitiveRunner::PrimitiveRunner(PrimitiveRunner&&) noexcept = default;
PrimitiveRunner& PrimitiveRunner::operator=(PrimitiveRunner&&) noexcept = default;

std::optional<double> PrimitiveRunner::estimate(const PrimitiveWorld& world, const Eigen::VectorXd& q0,
                                                std::string* reason, std::vector<PlannedStep>* schedule) const {
  mj_copyData(world.scratch, world.model, world.data);
  const auto started = std::chrono::steady_clock::now();
  auto steps = impl_->plan(world, q0, reason);
  robot::addSequencePlanningTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  if (!steps) return std::nullopt;
  double total = 0;
  for (const Step& s : *steps) {
    if (schedule != nullptr) schedule->push_back({total, total + s.duration, s.kind == Step::kPath, s.target});
    total += s.duration;
  }
  return total;
}

std::optional<std::vector<PlannedStep>> PrimitiveRunner::remaining(double now) const {
  const Impl& m = *impl_;
  if (m.sequence_start < 0) return std::nullopt;
  std::vector<PlannedStep> out;
  double t = 0;
  for (std::size_t k = m.current; k < m.steps.size(); ++k) {
    const Step& s = m.steps[k];
    double left = s.duration;
    if (k == m.current) left = std::max(0.0, s.duration - (s.kind == Step::kPath ? m.path_time : now - m.step_start));
    out.push_back({t, t + left, s.kind == Step::kPath, s.target});
    t += left;
  }
  return out;
}

void holdArm(const robot::Arm& arm, const PrimitiveWorld& world, const Eigen::VectorXd& q, double opening) {
  arm.control(world.model, world.data, q, Eigen::VectorXd::Zero(arm.dofs()));
  arm.commandGripper(world.data, opening);
}

void PrimitiveRunner::setGate(MotionGate gate) { impl_->gate = std::move(gate); }

double PrimitiveRunner::waited() const { return impl_->waited; }

const std::string& PrimitiveRunner::held() const { return impl_->held; }

const Eigen::Vector3d* PrimitiveRunner::heading() const {
  const Impl& m = *impl_;
  if (m.current >= m.steps.size()) return nullptr;
  const Step& s = m.steps[m.current];
  return s.kind == Step::kPath && s.gate_passed ? &s.target : nullptr;
}

void PrimitiveRunner::hold(const PrimitiveWorld& world) const {
  Impl& m = *impl_;
  if (m.last_q.size() == 0) m.last_q = m.arm.jointPositions(world.data);
  holdArm(m.arm, world, m.last_q, m.last_opening);
}

Start PrimitiveRunner::Impl::start(const PrimitiveWorld& world, double now, double dt, std::string& why,
                                   double& total) {
  // the wall time of planning, for the benchmarks only
  struct Tally {
    std::chrono::steady_clock::time_point from = std::chrono::steady_clock::now();
    ~Tally() {
      robot::addSequencePlanningTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - from).count());
    }
  } tally;
  if (blocked_since >= 0 && now < replan_at) {
    holdAndWait(world, dt);
    return Start::kHolding;
  }
  // plan everything now, from where the arm is (while blocked, from where it was told to hold: the same
  // plan is asked again until the way is clear)
  if (blocked_since < 0) {
    last_q = arm.jointPositions(world.data);
    // keep squeezing what the fingers hold: the command stays, not the measured opening
    last_opening = arm.gripperCommand(world.data);
  }
  mj_copyData(world.scratch, world.model, world.data);
  std::optional<std::vector<Step>> planned =
      blocked_since < 0 ? planOrWait(world, now, why) : blockedPlanIfClear(world);
  if (!planned && blocked_since >= 0) {
    if (now - blocked_since < kBlockedLimit) {
      replan_at = now + kReplanInterval;
      holdAndWait(world, dt);
      return Start::kHolding;
    }
    why = blocked_why + " (another arm kept it from moving for " + std::to_string(static_cast<int>(kBlockedLimit)) +
          " s)";
  }
  sequence_start = blocked_since >= 0 ? blocked_since : now;
  blocked_since = -1;
  if (!planned) return Start::kFailed;
  steps = std::move(*planned);
  total = 0;
  for (const Step& s : steps) total += s.duration;
  timeout = 3 * total + 3;
  current = 0;
  step_start = now;
  return Start::kStarted;
}

std::optional<std::vector<Step>> PrimitiveRunner::Impl::planOrWait(const PrimitiveWorld& world, double now,
                                                                   std::string& why) {
  std::optional<std::vector<Step>> planned = plan(world, last_q, &why);
  if (!planned && world.others_at_rest) {
    // a sequence that only another arm's pose of the moment blocks waits for it to move, as a shared
    // zone's does: planned with the other arms at rest it goes, and it starts once its paths are clear
    world.others_at_rest(arm.name(), world.scratch);
    // planned as an estimate is: the arms at rest are obstacles to plan round
    PrimitiveWorld resting = world;
    resting.others_at_rest = nullptr;
    std::string ignored;
    if (auto at_rest = plan(resting, last_q, &ignored)) {
      blocked_since = now;
      blocked_plan = std::move(*at_rest);
      blocked_why = why;
    }
  }
  return planned;
}

std::optional<std::vector<Step>> PrimitiveRunner::Impl::blockedPlanIfClear(const PrimitiveWorld& world) {
  for (const Step& s : blocked_plan) {
    if (s.kind == Step::kPath && arm.pathCollision(world.scratch, s.path)) return std::nullopt;
  }
  return std::move(blocked_plan);
}

void PrimitiveRunner::Impl::holdAndWait(const PrimitiveWorld& world, double dt) {
  holdArm(arm, world, last_q, last_opening);
  waited += dt;
}

Progress PrimitiveRunner::Impl::followPath(Step& s, const PrimitiveWorld& world, double now, double dt, double speed,
                                           std::string& why) {
  // a motion starts when its gate lets it (a shared zone is free); until then the arm holds
  if (!s.gate_passed && gate && !gate(s.target)) {
    holdAndWait(world, dt);
    step_start = now;
    return Progress::kRunning;
  }
  s.gate_passed = true;
  // a path runs on its own clock, which slows and stops with the speed scale
  Eigen::VectorXd q(arm.dofs()), qd(arm.dofs());
  const double path_t = path_time;
  path_time += dt * speed;
  waited += dt * (1 - speed);  // held back by a person nearby: not the sequence's own time
  s.path.sample(path_t, q, qd);
  arm.control(world.model, world.data, q, qd * speed);
  arm.commandGripper(world.data, last_opening);
  last_q = s.path.points.back();
  if (path_t < s.duration) return Progress::kRunning;
  const Eigen::VectorXd err = arm.jointPositions(world.data) - last_q;
  // settle at the end before the next step: on target, or at rest as close as the load lets the
  // controller get; a move that does neither fails
  const double moving = arm.jointVelocities(world.data).cwiseAbs().maxCoeff();
  if (err.cwiseAbs().maxCoeff() < 2e-3 || (err.cwiseAbs().maxCoeff() < 2e-2 && moving < 5e-3)) return Progress::kDone;
  if (path_t > s.duration + 1.5) {
    why = s.what + ": did not settle at its target";
    return Progress::kFailed;
  }
  return Progress::kRunning;
}

Progress PrimitiveRunner::Impl::moveFingers(const Step& s, const PrimitiveWorld& world, double now, double t,
                                            std::string& why) {
  const double opening = arm.gripperOpening(world.data);
  if (open_from < 0) open_from = opening;
  // open by ramping the command up from where the fingers are: both let go together, gently,
  // instead of one pad kicking the part while the other still squeezes
  const double target = s.kind == Step::kClose ? 0.0 : std::min(open_width, open_from + 0.08 * t);
  arm.control(world.model, world.data, last_q, Eigen::VectorXd::Zero(arm.dofs()));
  arm.commandGripper(world.data, target);
  last_opening = s.kind == Step::kClose ? 0.0 : open_width;
  // the fingers have stopped: closed on the part (or on nothing), or open
  if (previous_opening >= 0 && std::abs(opening - previous_opening) < 1e-5) {
    if (stable_since < 0) stable_since = now;
  } else {
    stable_since = -1;
  }
  previous_opening = opening;
  auto failed = [&](const std::string& reason) {
    why = s.what + ": " + reason;
    return Progress::kFailed;
  };
  if (stable_since < 0 || now - stable_since < 0.1 || t < 0.15) {
    return t > 3 ? failed("the fingers did not stop moving") : Progress::kRunning;
  }
  if (s.kind != Step::kClose) {
    held.clear();
    held_raise = 0;
    return Progress::kDone;
  }
  if (opening < 0.003) return failed("the gripper closed on nothing");
  const int body = world.partBody(s.part);
  if (body < 0) return failed("no such part");
  const Eigen::Vector3d offset = inToolFrame(world, arm, body);
  if (offset.norm() > 0.05) return failed("the gripper closed on something else");
  held = s.part;
  held_offset = offset;
  held_raise = s.raise;
  return Progress::kDone;
}

Progress PrimitiveRunner::Impl::holdStill(const Step& s, const PrimitiveWorld& world, double t) {
  arm.control(world.model, world.data, last_q, Eigen::VectorXd::Zero(arm.dofs()));
  if (s.kind == Step::kPress) arm.addToolForce(world.model, world.data, Eigen::Vector3d(0, 0, -s.force));
  arm.commandGripper(world.data, last_opening);
  return t >= s.duration ? Progress::kDone : Progress::kRunning;
}

void PrimitiveRunner::Impl::nextStep(double now) {
  ++current;
  step_start = now;
  stable_since = -1;
  previous_opening = -1;
  open_from = -1;
  path_time = 0;
}

std::optional<PrimitiveOutcome> PrimitiveRunner::step(const PrimitiveWorld& world, double now, double dt,
                                                      double speed) {
  Impl& m = *impl_;
  auto failed = [&](const std::string& why) { return std::optional<PrimitiveOutcome>(PrimitiveOutcome{false, why}); };
  if (m.sequence_start < 0) {
    std::string why;
    double total = 0;
    switch (m.start(world, now, dt, why, total)) {
      case Start::kHolding:
        return std::nullopt;
      case Start::kFailed:
        return failed(why);
      case Start::kStarted:
        start_estimate_ = total;
        break;
    }
  }
  if (now - m.sequence_start - m.waited > m.timeout) {
    return PrimitiveOutcome{false, "timeout after " + std::to_string(m.timeout) + " s of simulation time", true};
  }
  // a carried part must stay where it was grasped, in the tool frame
  if (!m.held.empty()) {
    const Eigen::Vector3d offset = inToolFrame(world, m.arm, world.partBody(m.held));
    if ((offset - m.held_offset).norm() > kLostDistance) return failed("part " + m.held + " lost from the gripper");
  }
  while (m.current < m.steps.size()) {
    Step& s = m.steps[m.current];
    const double t = now - m.step_start;
    std::string why;
    Progress progress = Progress::kRunning;
    switch (s.kind) {
      case Step::kPath:
        progress = m.followPath(s, world, now, dt, speed, why);
        break;
      case Step::kClose:
      case Step::kOpen:
        progress = m.moveFingers(s, world, now, t, why);
        break;
      case Step::kWait:
      case Step::kPress:
        progress = m.holdStill(s, world, t);
        break;
    }
    if (progress == Progress::kFailed) return failed(why);
    if (progress == Progress::kRunning) return std::nullopt;
    m.nextStep(now);
  }
  return PrimitiveOutcome{true, ""};
}

}  // namespace workcell::sim
