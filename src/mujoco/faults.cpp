#include "workcell/mujoco/faults.hpp"

#include <cstdio>
#include <string>
#include <vector>

namespace workcell::mujoco {
namespace {

std::string seconds(double t) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3f", t);
  return buf;
}

// 'name', or #id when the object has none (appended piecewise: GCC 12 warns falsely on "x" + string&&)
std::string objectName(const mjModel* m, mjtObj type, int id) {
  const char* name = mj_id2name(m, type, id);
  std::string out;
  if (name != nullptr && *name != '\0') {
    out.append("'").append(name).append("'");
  } else {
    out.append("#").append(std::to_string(id));
  }
  return out;
}

std::string jointName(const mjModel* m, int joint) {
  if (joint < 0 || joint >= m->njnt) return "?";
  return objectName(m, mjOBJ_JOINT, joint);
}

// the joint whose qpos block holds address `adr`
int jointOfQpos(const mjModel* m, int adr) {
  int found = -1;
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_qposadr[j] <= adr) found = j;
  }
  return found;
}

std::string where(const mjModel* m, int warning, int info) {
  switch (warning) {
    case mjWARN_BADQPOS:
      return "bad qpos[" + std::to_string(info) + "], joint " + jointName(m, jointOfQpos(m, info));
    case mjWARN_BADQVEL:
    case mjWARN_BADQACC: {
      const int joint = info >= 0 && info < m->nv ? m->dof_jntid[info] : -1;
      return std::string(warning == mjWARN_BADQVEL ? "bad qvel" : "bad qacc") + " at dof " +
             std::to_string(info) + ", joint " + jointName(m, joint);
    }
    default:
      return "";
  }
}

SimFault describe(const mjModel* m, int warning, int info, double t) {
  const std::string at = " at t = " + seconds(t) + " s";
  switch (warning) {
    case mjWARN_CONTACTFULL:
      return {FaultKind::contact_buffer, t,
              "the contact buffer overflowed" + at + " (nconmax = " + std::to_string(m->nconmax) +
                  " contacts; the scene needs more)"};
    case mjWARN_CNSTRFULL:
      return {FaultKind::constraint_buffer, t,
              "the constraint buffer overflowed" + at + " (njmax = " + std::to_string(m->njmax) +
                  " rows; the scene needs more)"};
    case mjWARN_BADCTRL: {
      const std::string actuator = info >= 0 && info < m->nu ? objectName(m, mjOBJ_ACTUATOR, info) : "?";
      return {FaultKind::bad_control, t,
              std::string("a control was NaN or huge").append(at).append(" (actuator ").append(actuator).append(
                  "); MuJoCo zeroed the controls")};
    }
    case mjWARN_INERTIA:
      return {FaultKind::inertia, t,
              "the inertia matrix became (near) singular" + at + " (dof " + std::to_string(info) + ")"};
    default:
      return {FaultKind::instability, t,
              "the simulation became unstable" + at + " (" + where(m, warning, info) +
                  "); MuJoCo reset the state"};
  }
}

// most telling first: a dropped contact explains the instability it causes
constexpr int kPriority[] = {mjWARN_CONTACTFULL, mjWARN_CNSTRFULL, mjWARN_BADQACC, mjWARN_BADQVEL,
                             mjWARN_BADQPOS,     mjWARN_BADCTRL,   mjWARN_INERTIA};

}  // namespace

std::string_view faultKindName(FaultKind kind) noexcept {
  switch (kind) {
    case FaultKind::contact_buffer: return "contact_buffer";
    case FaultKind::constraint_buffer: return "constraint_buffer";
    case FaultKind::stack: return "stack";
    case FaultKind::instability: return "instability";
    case FaultKind::bad_control: return "bad_control";
    case FaultKind::inertia: return "inertia";
  }
  return "unknown";
}

WarningCounts snapshot(const mjData* d) noexcept {
  WarningCounts c;
  for (int i = 0; i < mjNWARNING; ++i) c.number[i] = d->warning[i].number;
  c.time = d->time;
  return c;
}

namespace detail {

std::optional<SimFault> describeNewWarnings(const mjModel* m, const mjData* d, WarningCounts& seen) {
  // a reset (MuJoCo's own after a bad state, or the caller's) clears the counters and the clock
  const bool reset = d->time < seen.time;
  const double t = reset ? seen.time : d->time;
  std::vector<int> fresh;
  for (int w : kPriority) {
    const int before = reset ? 0 : seen.number[w];
    if (d->warning[w].number > before) fresh.push_back(w);
  }
  seen = snapshot(d);
  // visual-geom overflow is a rendering matter, not a fault of the simulation
  if (fresh.empty()) return std::nullopt;
  SimFault fault = describe(m, fresh.front(), d->warning[fresh.front()].lastinfo, t);
  if (fresh.size() > 1) {
    std::string also;
    for (std::size_t i = 1; i < fresh.size(); ++i) {
      const auto name = faultKindName(describe(m, fresh[i], d->warning[fresh[i]].lastinfo, t).kind);
      if (also.find(name) == std::string::npos) also += (also.empty() ? "" : ", ") + std::string(name);
    }
    if (!also.empty() && also != faultKindName(fault.kind)) fault.message += " (also: " + also + ")";
  }
  return fault;
}

}  // namespace detail

std::optional<SimFault> faultFromError(const mjModel* m, const mjData* d, const Error& error) {
  // MuJoCo 2.2.2's only stack message is mj_stackAlloc's "Stack overflow"
  if (error.message().find("Stack overflow") == std::string::npos &&
      error.message().find("stack overflow") == std::string::npos) {
    return std::nullopt;
  }
  const double t = d != nullptr ? d->time : 0.0;
  return SimFault{FaultKind::stack, t,
                  "the mjData stack overflowed at t = " + seconds(t) + " s (nstack = " +
                      std::to_string(m->nstack) + " mjtNums; the scene needs more)"};
}

}  // namespace workcell::mujoco
