#include "workcell/human/skill_runner.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "geometry.hpp"
#include "workcell/human/walk_planner.hpp"

namespace workcell::human {

using namespace detail;

namespace {

// motion limits: leaning reach from the right shoulder, turning and hand speeds
constexpr double kReach = 1.1;
constexpr double kTurnRate = 1.2;
constexpr double kMinTurn = 0.3;
constexpr double kHandSpeed = 0.5;
constexpr double kMinReach = 0.4;
constexpr double kNearDistance = 0.6;
// the hand rests this far into the part's top when it takes it: in contact, as the hold requires,
// and too little to push a part on a surface
constexpr double kGraspGap = -0.0005;
constexpr double kTouchSpeed = 0.05;   // m/s: the hand going on down to a part it has not touched yet
constexpr double kTouchTravel = 0.01;  // m: how far it goes before the pick fails
constexpr double kPlaceGap = 0.002;
constexpr double kLift = 0.1;
constexpr double kWorkRadius = 0.05;
constexpr double kWorkPeriod = 1.0;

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
  std::vector<job::Skill> skills;
  double pace;

  bool started = false;
  bool finished = false;
  size_t next_skill = 0;
  std::vector<Phase> phases;  // of the current skill
  size_t phase = 0;
  double phase_start = 0;
  PlanState state;
  HumanSkillRunner::ReachGate gate;  // asked before each reach
  bool gate_passed = false;          // the current phase's reach was let go
  double lowered = 0;                // how far the hand went on down to touch a part it takes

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

  const FloorMap& floor() const { return proxy->floorMap(); }

  // appends the walk (turn, straight, turn, ...) to goal and the final turn to face face_at (if any);
  // the failure reason when no path leads there
  std::optional<std::string> addWalk(std::vector<Phase>& out, PlanState& st, const Eigen::Vector2d& goal,
                                     const std::optional<Eigen::Vector2d>& face_at) const {
    const auto path = floor().planPath(st.pose.root.head<2>(), goal);
    if (!path) {
      std::ostringstream os;
      os << std::setprecision(3) << "no walkable path to (" << goal.x() << ", " << goal.y()
         << "): the fixtures' clearances close it off";
      return os.str();
    }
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
    for (const auto& wp : *path) {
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
    if (!face_at) return std::nullopt;
    const Eigen::Vector2d f = *face_at - st.pose.root.head<2>();
    if (f.norm() > 1e-6) turnTo(std::atan2(f.y(), f.x()));
    return std::nullopt;
  }

  // walks next to a target on a fixture when it is farther than the near distance
  std::optional<std::string> walkNear(std::vector<Phase>& out, PlanState& st, const Eigen::Vector3d& target) const {
    const Eigen::Vector2d t = target.head<2>();
    if ((t - st.pose.root.head<2>()).norm() <= kNearDistance) return std::nullopt;
    Eigen::Vector2d goal = floor().projectOut(t);
    // off every fixture: stop short of it
    if (!floor().blocked(t)) {
      const Eigen::Vector2d dir = (t - st.pose.root.head<2>()).normalized();
      goal = t - 0.4 * dir;
    }
    return addWalk(out, st, goal, t);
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

  Eigen::Vector3d toEigen(const job::Vec3& v) const { return {v[0], v[1], v[2]}; }

  // expands one skill into phases from the plan state, advancing it; returns the failure reason
  std::optional<std::string> expand(const job::Skill& skill, const mjData* d, PlanState& st,
                                    std::vector<Phase>& out) const {
    const std::string where = "human '" + proxy->name() + "' " + std::string(job::typeName(skill)) + ": ";
    if (const auto* s = std::get_if<job::GotoSkill>(&skill)) {
      std::optional<Eigen::Vector3d> target;
      if (!s->to.empty()) {
        target = positionOf(d, s->to, st);
        if (!target) return where + "unknown site or body '" + s->to + "'";
      } else if (s->position) {
        target = toEigen(*s->position);
      } else {
        return where + "needs 'to' or 'position'";
      }
      const Eigen::Vector2d t = target->head<2>();
      const Eigen::Vector2d goal = floor().projectOut(t);
      // targets on a fixture are faced, floor targets face the nearest fixture
      if (auto r = addWalk(out, st, goal, floor().blocked(t) ? std::optional(t) : floor().nearestFixturePoint(goal))) {
        return where + *r;
      }
      return std::nullopt;
    }
    if (const auto* s = std::get_if<job::ReachSkill>(&skill)) {
      const Eigen::Vector3d pos = toEigen(s->position);
      if (auto r = checkReach(st, pos, "position")) return where + *r;
      addReach(out, st, pos);
      return std::nullopt;
    }
    if (const auto* s = std::get_if<job::PickSkill>(&skill)) {
      const std::string& part = s->part;
      if (part.empty()) return where + "needs 'part'";
      if (!st.held.empty()) return where + "already holds '" + st.held + "'";
      if (proxy->weldFor(part) < 0) return where + "no weld '" + proxy->name() + "_holds_" + part + "'";
      const auto p = positionOf(d, part, st);
      const auto hh = halfHeight(part);
      if (!p || !hh) return where + "unknown part '" + part + "'";
      if (auto r = walkNear(out, st, *p)) return where + *r;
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
      // and in to the body: a part is carried in front of the person, not at arm's length
      addReach(out, st, st.pose.root + rotZ(st.pose.yaw, kHandRest));
      return std::nullopt;
    }
    if (const auto* s = std::get_if<job::PlaceSkill>(&skill)) {
      const std::string& part = s->part;
      if (part.empty()) return where + "needs 'part'";
      if (st.held != part) return where + "does not hold '" + part + "'";
      std::optional<Eigen::Vector3d> slot;
      if (!s->slot.empty()) {
        slot = positionOf(d, s->slot, st);
        if (!slot) return where + "unknown slot '" + s->slot + "'";
      } else if (s->position) {
        // "x y" sets the part on the top of the fixture under that point
        slot = toEigen(*s->position);
        if (s->on_table) {
          const auto top = floor().surfaceTop(slot->head<2>());
          if (!top) {
            std::ostringstream os;
            os << std::setprecision(3) << "no surface under (" << slot->x() << ", " << slot->y()
               << ") to set '" << part << "' on";
            return where + os.str();
          }
          slot->z() = *top;
        }
      } else {
        return where + "needs 'slot' or 'position'";
      }
      const auto hh = halfHeight(part);
      if (!hh) return where + "unknown part '" + part + "'";
      if (auto r = walkNear(out, st, *slot)) return where + *r;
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
    const auto& work = std::get<job::WorkSkill>(skill);
    if (!(work.duration >= 0) || !std::isfinite(work.duration)) return where + "needs a non-negative 'duration'";
    Phase ph;
    ph.kind = Phase::Kind::Work;
    ph.from = st.pose;
    ph.nominal = work.duration;
    out.push_back(ph);
    st.pose = endPose(ph, 0);
    return std::nullopt;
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

  // whether the hand's geom is in contact with the part (the contacts of the last step)
  bool touching(const mjModel* mm, const mjData* d, const std::string& part) const {
    const int b = mj_name2id(mm, mjOBJ_BODY, part.c_str());
    const int hand = proxy->handBody();
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& con = d->contact[c];
      if (con.dist > 0) continue;
      const int b1 = mm->geom_bodyid[con.geom1], b2 = mm->geom_bodyid[con.geom2];
      if ((b1 == hand && b2 == b) || (b1 == b && b2 == hand)) return true;
    }
    return false;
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

HumanSkillRunner::HumanSkillRunner(HumanProxy& proxy, std::vector<job::Skill> skills, double pace)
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

void HumanSkillRunner::setGate(ReachGate gate) { impl_->gate = std::move(gate); }

const Eigen::Vector3d* HumanSkillRunner::heading() const {
  const Impl& im = *impl_;
  if (im.finished || im.phase >= im.phases.size()) return nullptr;
  const Phase& ph = im.phases[im.phase];
  return ph.kind == Phase::Kind::Reach && im.gate_passed ? &ph.to_hand : nullptr;
}

std::optional<SkillOutcome> HumanSkillRunner::step(mjModel* m, mjData* d, double now, double dt) {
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
      im.gate_passed = false;
      if (auto err = im.expand(im.skills[im.next_skill++], d, st, im.phases)) {
        im.finished = true;
        return SkillOutcome{false, *err};
      }
      continue;
    }
    const Phase& ph = im.phases[im.phase];
    const double dur = ph.nominal * im.pace;
    if (ph.kind == Phase::Kind::Attach) {
      // the hold starts only when the hand touches the part: short of it (the part settled lower than
      // planned), the hand goes on down slowly, up to 1 cm
      if (!im.touching(m, d, ph.part)) {
        if (im.lowered >= kTouchTravel) {
          im.finished = true;
          return SkillOutcome{false, "pick: the hand did not touch '" + ph.part + "' within 1 cm below where it was planned"};
        }
        HumanPose lower = im.proxy->pose(d);
        const double step = std::min(kTouchSpeed * dt, kTouchTravel - im.lowered);
        lower.hand.z() -= step;
        im.lowered += step;
        im.proxy->setPose(d, lower);
        im.phase_start = now;
        return std::nullopt;
      }
      im.lowered = 0;
      im.attach(m, d, ph.part);
      ++im.phase;
      continue;
    }
    if (ph.kind == Phase::Kind::Detach) {
      im.detach(m, ph.part);
      ++im.phase;
      continue;
    }
    // a reach into a shared zone waits, the person still, until the zone is theirs
    if (ph.kind == Phase::Kind::Reach && !im.gate_passed && im.gate) {
      if (!im.gate(ph.to_hand)) {
        im.phase_start = now;
        return std::nullopt;
      }
      im.gate_passed = true;
    }
    const double t = now - im.phase_start;
    if (t >= dur - eps) {
      // finished phases leave the pose at their exact end so events see it
      im.proxy->setPose(d, endPose(ph, im.proxy->walkSpeed()));
      im.phase_start += dur;
      ++im.phase;
      im.gate_passed = false;
      continue;
    }
    im.proxy->setPose(d, evaluate(ph, t / im.pace, im.proxy->walkSpeed()));
    return std::nullopt;
  }
}

}  // namespace workcell::human

