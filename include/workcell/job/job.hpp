#pragma once

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace workcell::job {

/// A job file is wrong; what() reads "FILE:LINE: key path: what is wrong, what was expected".
class JobError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Robots run motion primitives; humans are told what to do.
enum class WorkerKind { kRobot, kHuman };

/// "robot" or "human".
std::string_view toString(WorkerKind kind);

/// A member of the team.
struct Worker {
  std::string name;
  WorkerKind kind = WorkerKind::kRobot;
  /// Where a robot stands in the physics workcell: x, y, z (metres) and yaw (degrees).
  std::optional<std::array<double, 4>> mount;
  /// How a human's durations vary: each task takes nominal x a lognormal factor of median 1 and this
  /// spread (the sigma of its log); 0 is exact. Humans default to 0.2, robots are exact.
  double spread = 0;
  /// Slowing with accumulated work: durations grow by this fraction per hour worked (0: off).
  double fatigue = 0;
  /// Speeding with repetition: the n-th repetition of a task takes n^-learning of its time (0: off).
  double learning = 0;
  /// How fast the human proxy walks, m/s.
  double walk_speed = 1.2;
};

/// A part of the physics workcell: its kind, where it starts, and the slot it must end in.
struct Part {
  std::string name;
  std::string kind;
  std::array<double, 3> at{};
  std::string slot;
};

/// One step of a robot task, kept as written for the executors that run primitives.
struct Primitive {
  std::string type;                              // move, grasp, release, place, hold, press
  std::map<std::string, std::string> arguments;  // everything else in the entry, as text
};

/// A task of the job and what each capable worker needs for it.
struct Task {
  std::string name;
  std::string description;
  std::map<std::string, double> duration;  // nominal seconds per capable worker (T_ij); the keys are A_i
  std::map<std::string, double> cost;      // c_ij per capable worker; defaults to the duration
  std::vector<Primitive> primitives;       // for robot workers (physics executor)
  std::vector<Primitive> skills;           // for human workers (the human proxy): goto, reach, pick, place, work
  std::optional<double> spread;            // overrides the human worker's spread for this task
  /// True when worker may do this task.
  bool capable(const std::string& worker) const { return duration.count(worker) != 0; }
};

/// A joint worker-task budget: sum of usage over chosen pairs <= limit (docs/method.md section 3).
struct Budget {
  std::string name;
  double limit = 0;
  std::map<std::pair<std::string, std::string>, double> usage;  // (worker, task) -> amount
};

/// A job: workers, tasks, the groups of parallel tasks run in sequence, and budgets.
struct Job {
  std::string name;
  std::string description;
  std::filesystem::path dir;   // the job folder
  std::filesystem::path file;  // its job.yaml
  std::vector<Worker> workers;
  std::vector<Task> tasks;
  std::vector<std::vector<std::string>> groups;
  std::vector<Budget> budgets;
  /// The parts of the physics workcell (empty for jobs run only nominally).
  std::vector<Part> parts;
  /// Where robot costs c_ij come from: "job" (the cost/duration tables) or "estimate" (the physics
  /// executor's planned duration of the task's primitives).
  std::string costs = "job";
  /// Speed and separation monitoring: full robot speed at or beyond protective metres from a person,
  /// stopped at or within minimum metres.
  double separation_protective = 1.0;
  double separation_minimum = 0.3;

  /// The worker of that name, or nullptr.
  const Worker* findWorker(std::string_view name) const;
  /// The task of that name, or nullptr.
  const Task* findTask(std::string_view name) const;
  /// The index of the group holding the task, or -1.
  int groupOf(std::string_view task) const;
};

/// Loads jobs/NAME (a folder holding job.yaml) or a job.yaml itself; throws JobError.
Job loadJob(const std::filesystem::path& path);
/// Parses job.yaml text; file names it in errors.
Job parseJob(const std::string& yaml, const std::string& file);

}  // namespace workcell::job
