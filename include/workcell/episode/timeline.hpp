// What happened inside and before each task's span: speed changes near people and waits.
#pragma once

#include <string>
#include <vector>

#include "workcell/episode/episode_context.hpp"
#include "workcell/exec/event.hpp"

namespace workcell::episode {

/// What a worker was doing in a stretch of time other than plain work on its task.
enum class IntervalKind {
  kSlowdown,    ///< a robot moved slower because a person was near (speed and separation monitoring)
  kStop,        ///< a robot stood still because a person was too near
  kZoneWait,    ///< the worker waited for a shared zone another worker held, inside its task
  kWorkerWait,  ///< the task was allocated to this worker while it was busy, and waited for it to be free
};

/// "slowdown", "stop", "zone_wait" or "worker_wait".
std::string_view toString(IntervalKind kind);

/// One stretch of a task's story, in simulation seconds.
struct TaskInterval {
  IntervalKind kind = IntervalKind::kSlowdown;
  std::string worker;
  std::string task;
  double start = 0;
  double end = 0;
  double speed = 1;  ///< the lowest speed scale in the stretch (slowdown, stop); 1 for waits
  std::string zone;  ///< the zone waited for (zone waits)
};

/// The intervals of an episode, read back from its event log (the executors report speed changes and
/// zone waits there only) and cut to the tasks' records: a slowdown or stop runs to the worker's next
/// resume or the task's end, whichever comes first; a zone wait from wait_zone to enter_zone; a worker
/// wait from the first allocation that left the task waiting for its busy worker to the task's start.
/// In start order.
std::vector<TaskInterval> taskIntervals(const exec::EventLog& events, const std::vector<TaskRecord>& tasks);

}  // namespace workcell::episode
