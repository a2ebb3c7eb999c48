#pragma once

// Simulation faults read from mjData's warning counters: a full contact or constraint buffer, a
// stack overflow, a state MuJoCo had to reset. MuJoCo 2.2.2 only counts these and goes on, so a
// part that falls through the floor looks like a failed grasp unless someone checks after each step.
#include <array>
#include <optional>
#include <string>
#include <string_view>

#include <mujoco/mujoco.h>

#include "workcell/mujoco/messages.hpp"

namespace workcell::mujoco {

/// What went wrong in the simulation.
enum class FaultKind {
  contact_buffer,     ///< more contacts than nconmax; the extra ones were dropped
  constraint_buffer,  ///< more constraint rows than njmax; contacts were dropped
  stack,              ///< the mjData stack (nstack) was too small
  instability,        ///< a NaN or huge value in qpos, qvel or qacc; MuJoCo reset the state
  bad_control,        ///< a NaN or huge value in ctrl; MuJoCo zeroed the controls
  inertia,            ///< a (near) singular inertia matrix
};

/// The snake_case name of a kind, e.g. "contact_buffer".
std::string_view faultKindName(FaultKind kind) noexcept;

/// One fault, with a message naming the buffer and its size.
struct SimFault {
  FaultKind kind = FaultKind::contact_buffer;  ///< what went wrong
  double time = 0;                             ///< simulated time of the step that saw it [s]
  std::string message;  ///< e.g. "the contact buffer overflowed at t = 1.250 s (nconmax = ...)"
};

/// The warning counters of an mjData as last seen by checkData().
struct WarningCounts {
  std::array<int, mjNWARNING> number{};  ///< mjData::warning[i].number
  double time = 0;                       ///< mjData::time; a smaller time means the data was reset
};

/// The counters of d now, to check later steps against.
WarningCounts snapshot(const mjData* d) noexcept;

namespace detail {
/// The slow path of checkData(): describes what changed and updates `seen`.
std::optional<SimFault> describeNewWarnings(const mjModel* m, const mjData* d, WarningCounts& seen);
}  // namespace detail

/// The first new fault since `seen` (updated to d's counters), or nothing. Meant for every step:
/// without news it costs mjNWARNING integer compares and one double compare.
inline std::optional<SimFault> checkData(const mjModel* m, const mjData* d, WarningCounts& seen) {
  bool changed = d->time < seen.time;
  for (int i = 0; i < mjNWARNING; ++i) changed = changed || d->warning[i].number != seen.number[i];
  if (!changed) {
    seen.time = d->time;
    return std::nullopt;
  }
  return detail::describeNewWarnings(m, d, seen);
}

/// Turns an Error caught around mj_step into a fault: a stack overflow gives a `stack` fault
/// naming nstack; any other error gives nothing (rethrow it).
std::optional<SimFault> faultFromError(const mjModel* m, const mjData* d, const Error& error);

}  // namespace workcell::mujoco
