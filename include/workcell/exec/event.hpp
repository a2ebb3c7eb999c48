// What happens in an episode, as typed values in time order; report writes them as events.jsonl.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace workcell::exec {

/// "episode_start": the first event of every episode.
struct EpisodeStarted {
  std::string job, policy, executor, solver;
  std::uint64_t seed = 0;
};

/// "episode_end": the last event; reason is the first failure's sentence when it failed.
struct EpisodeEnded {
  bool success = false;
  double makespan = 0;
  std::string reason;
};

/// "start": a task began on a worker; node is the tree node that started it.
struct TaskStarted {
  std::string task, worker;
  double estimated = 0;
  std::string node;
};

/// "finish": a task succeeded after measured seconds.
struct TaskFinished {
  std::string task, worker;
  double measured = 0;
};

/// "fail": a task failed after measured seconds, or could not start (no measured time then).
struct TaskFailed {
  std::string task, worker;
  std::optional<double> measured;
  std::string reason;
};

/// "message": what a person is told to do.
struct Message {
  std::string worker, task, text;
};

/// "group_start" and "group_end": a RoleAllocator began and ended its group of tasks.
struct GroupStarted {
  std::string allocator;
  std::vector<std::string> tasks;
};
struct GroupEnded {
  std::string allocator;
};

/// "allocator_fail": a RoleAllocator gave up, with the reason.
struct AllocatorFailed {
  std::string allocator, reason;
};

/// "allocate": a RoleAllocator solved its problem. On "infeasible" only reason is set; otherwise
/// ("optimal", "partial") the chosen pairs with their cost terms, the tasks left waiting for a busy
/// worker, how many tasks got no worker, each busy worker's availability term, and the objective.
struct Allocated {
  struct Pair {
    std::string task, worker;
    double c = 0, g = 0;
    bool busy = false;
  };
  std::string allocator;
  std::string status;
  std::string reason;
  std::vector<Pair> pairs;
  std::vector<std::string> waiting;
  int unassigned = 0;
  std::vector<std::pair<std::string, double>> availability;
  double objective = 0;
};

/// "mujoco_warning": a warning MuJoCo raised during the episode.
struct MujocoWarning {
  std::string text;
};

/// "slowdown", "stop", "resume": a robot changed speed near a person (speed and separation monitoring);
/// the closest pair of geoms and their distance at that moment.
struct SpeedChanged {
  enum class Kind { kSlowdown, kStop, kResume };
  Kind kind = Kind::kSlowdown;
  std::string worker, task;
  double speed = 1, separation = 0;
  std::string human_geom, robot_geom;
};

/// "wait_zone", "enter_zone", "leave_zone": a worker waited for, entered or left a shared zone; holder
/// is who held it (waits), waited the seconds waited (entries).
struct ZoneChanged {
  enum class Kind { kWait, kEnter, kLeave };
  Kind kind = Kind::kWait;
  std::string worker, task, zone, holder;
  double waited = 0;
};

/// "step_back": a person stepped back out of a robot's way.
struct SteppedBack {
  std::string worker, task;
};

/// One event: its simulated time and what happened.
struct Event {
  double t = 0;
  std::variant<EpisodeStarted, EpisodeEnded, TaskStarted, TaskFinished, TaskFailed, Message, GroupStarted, GroupEnded,
               AllocatorFailed, Allocated, MujocoWarning, SpeedChanged, ZoneChanged, SteppedBack>
      what;
};

/// The "type" an event is written with ("start", "allocate", "slowdown", ...).
std::string_view typeName(const Event& event);

/// The events of one episode in time order.
class EventLog {
 public:
  template <typename T>
  void add(double t, T&& what) {
    events_.push_back(Event{t, std::forward<T>(what)});
  }
  void add(Event event) { events_.push_back(std::move(event)); }
  const std::vector<Event>& events() const { return events_; }
  std::size_t size() const { return events_.size(); }
  bool empty() const { return events_.empty(); }
  auto begin() const { return events_.begin(); }
  auto end() const { return events_.end(); }

 private:
  std::vector<Event> events_;
};

/// The alternative of an event when it holds a T, else null.
template <typename T>
const T* as(const Event& event) {
  return std::get_if<T>(&event.what);
}

}  // namespace workcell::exec
