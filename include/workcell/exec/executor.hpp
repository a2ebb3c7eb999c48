#pragma once

#include <cstdint>
#include <memory>
#include <vector>
#include <optional>
#include <string>
#include <string_view>

#include "workcell/bt/clock.hpp"
#include "workcell/exec/event.hpp"

// The interface between an episode and what runs its tasks.
namespace workcell::exec {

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

/// Writes an executor's own figures as named fields. report writes summary.json through it, so that
/// neither exec nor report needs the executor's types.
class FigureWriter {
 public:
  virtual ~FigureWriter() = default;
  virtual void number(std::string_view key, double value) = 0;
  virtual void integer(std::string_view key, long long value) = 0;
  virtual void text(std::string_view key, std::string_view value) = 0;
  virtual void flag(std::string_view key, bool value) = 0;
  virtual void numbers(std::string_view key, const std::vector<double>& values) = 0;
  /// Opens a list of records under key; each record in it is opened with beginRecord("").
  virtual void beginList(std::string_view key) = 0;
  /// Opens a record under key (or the next record of the open list when key is "").
  virtual void beginRecord(std::string_view key) = 0;
  /// Closes the innermost open list or record.
  virtual void end() = 0;
};

/// What an executor measured of its own kind, in its own type (sim::PhysicsFigures: the parts, the
/// physics steps, the contacts).
class FiguresExtension {
 public:
  virtual ~FiguresExtension() = default;
  /// The fields of summary.json, in their order.
  virtual void write(FigureWriter& out) const = 0;
  /// The lines the printed summary adds ("parts placed 4 of 4, lost 0").
  virtual std::vector<std::string> summaryLines() const { return {}; }
};

/// What an executor measured beyond the task times: the fault that ended the episode, if one did, and
/// the executor's own figures.
struct ExecutorFigures {
  std::string fault;  // the simulation fault that ended the episode, when one did
  std::shared_ptr<const FiguresExtension> extension;
  /// The extension as its type, or null when the executor gave none of that type.
  template <typename T>
  const T* as() const {
    return dynamic_cast<const T*>(extension.get());
  }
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
  /// What this executor measured of the episode (the physics executor: parts placed, physics steps).
  virtual ExecutorFigures figures() const { return {}; }
  /// A fault of the executor itself that ends the episode (an overflowing contact buffer, an
  /// unstable simulation), as a sentence; "" while there is none.
  virtual std::string fault() const { return {}; }
};

}  // namespace workcell::exec
