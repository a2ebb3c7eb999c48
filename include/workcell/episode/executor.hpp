#pragma once

#include <array>
#include <cstdint>
#include <vector>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "workcell/bt/clock.hpp"
#include "workcell/episode/event_log.hpp"

namespace workcell::episode {

/// Where a started task is.
enum class TaskState { kRunning, kSucceeded, kFailed };

/// What an executor reports of a started task.
struct TaskProgress {
  TaskState state = TaskState::kRunning;
  double elapsed = 0;   // t_ij: time spent so far (simulation seconds)
  double expected = 0;  // T_ij: the nominal (estimated) duration
  double measured = 0;  // the duration it took, once ended
  std::string reason;   // why it failed
  bool timed_out = false;  // it failed because a time limit ran out (a motion's timeout, a wait for a zone)
};

/// Where a part of the physics workcell ended.
struct PartOutcome {
  std::string part;
  std::string slot;  // the slot it was meant for ("" for none)
  bool placed = false;
  std::array<double, 3> position{};
};

/// What an executor measured beyond the task times; the physics executor fills it in.
struct ExecutorFigures {
  std::optional<int> parts_placed;
  std::optional<int> parts_expected;
  std::optional<int> parts_lost;  // fell off the table, or ended outside every slot
  std::vector<PartOutcome> parts;
  std::optional<long> physics_steps;
  std::string fault;              // the simulation fault that ended the episode, when one did
  /// Contacts per class of pair ("robot_robot", "robot_fixture", "robot_human", "human_human",
  /// "part_fixture", "robot_self"): the deepest penetration [m] and the steps with such a contact.
  struct Contacts {
    std::string pair_class;
    double max_penetration = 0;
    long steps = 0;
    std::optional<long> steps_while_moving;  // robot_human: steps at which the robot ran a task
  };
  std::vector<Contacts> contacts;
};

/// Runs tasks on workers in simulated time; the BT's action nodes talk to it. Implementations: the
/// nominal executor (durations from the job) and, later, the physics executor (MuJoCo).
class Executor {
 public:
  virtual ~Executor() = default;
  /// "nominal", "physics", ...
  virtual std::string_view name() const = 0;
  /// The simulation clock, which is also the tree's clock.
  virtual const bt::Clock& clock() const = 0;
  /// The duration the executor expects for task on worker (T_ij), before running it.
  virtual double estimate(const std::string& task, const std::string& worker) const = 0;
  /// Why estimate() found no way for worker to do task (its value is not finite): "out of reach by 0.12 m",
  /// "the path collides ..."; empty when the executor gives no reason.
  virtual std::string cannotDo(const std::string& task, const std::string& worker) const {
    (void)task;
    (void)worker;
    return {};
  }
  /// Starts task on worker now; an error message when it cannot start.
  virtual std::optional<std::string> start(const std::string& task, const std::string& worker) = 0;
  /// The progress of a started task; asserts the task was started.
  virtual TaskProgress progress(const std::string& task) const = 0;
  /// Stops a running task (its worker is then free).
  virtual void halt(const std::string& task) = 0;
  /// The earliest time something will change (a task ending); kNever when nothing runs.
  virtual double nextEventTime() const = 0;
  /// Moves simulated time to t (>= now), completing what ends by then.
  virtual void advanceTo(double t) = 0;
  /// Moves what happened inside the executor since the last call (robots slowing for a person, say) into
  /// the episode's log; called after each advanceTo, so the log stays in time order.
  virtual void takeEvents(EventLog& log) { (void)log; }
  /// What this executor measured of the episode (parts placed, physics steps).
  virtual ExecutorFigures figures() const { return {}; }
  /// A fault of the executor itself that ends the episode (an overflowing contact buffer, an
  /// unstable simulation), as a sentence; "" while there is none.
  virtual std::string fault() const { return {}; }
};

}  // namespace workcell::episode
