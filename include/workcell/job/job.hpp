#pragma once

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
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

/// Where an entry was written in the job file: its line, its key path, and the line of each of its keys,
/// so that a check made after parsing can still point at the text.
struct Source {
  int line = 0;                         ///< 1-based line of the entry (0: not from a file)
  std::string path;                     ///< key path, e.g. "tasks.kit_box.primitives[1]"
  std::map<std::string, int> key_lines; ///< line of each key written in the entry
  /// The source of one key of this entry: its path and line (this entry's line when the key is absent).
  Source at(const std::string& key) const;
};

/// A position in metres, x y z.
using Vec3 = std::array<double, 3>;

/// Which gripper a robot model uses (`gripper:`): workcell, the shipped gripper mounted on its tool;
/// own, the model's finger joints; none.
enum class Gripper { kWorkcell, kOwn, kNone };
std::string_view toString(Gripper gripper);

/// The robot a worker is, as its `model:` key writes it (paths resolved against the job folder).
struct RobotModel {
  std::filesystem::path urdf;          ///< a URDF file, or empty
  std::filesystem::path mjcf;          ///< a MuJoCo model file, or empty (exactly one of them is set)
  std::string tool;                    ///< the flange or hand link the tool centre point sits on
  std::optional<Vec3> tcp_offset;      ///< the tool centre point in the tool frame [m]
  std::optional<Vec3> tcp_rpy;         ///< the tool centre point's frame turned against the tool frame [deg]
  std::vector<double> ready;           ///< the arm's ready pose, one angle per arm joint [rad]; empty: the model's
  std::string base;                    ///< the first link of the chain; empty: the root link
  Gripper gripper = Gripper::kWorkcell;
  std::vector<std::string> fingers;    ///< gripper own: the model's finger joints
  Source source;                       ///< where the model was written
};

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
  /// How fast the human proxy walks, m/s (kMinWalkSpeed..kMaxWalkSpeed).
  double walk_speed = 1.2;
  /// A robot's own model; none: the shipped 6-DoF arm with its gripper.
  std::optional<RobotModel> model;
  /// Where the worker was written.
  Source source;
};

/// The range of a person's walking speed, m/s.
inline constexpr double kMinWalkSpeed = 0.1;
inline constexpr double kMaxWalkSpeed = 3.0;

/// A part of the physics workcell: its kind, where it starts, and the slot it must end in.
struct Part {
  std::string name;
  std::string kind;
  Vec3 at{};
  std::string slot;
  /// Where the part was written.
  Source source;
};

/// Robot primitive: a joint move of the tool (pointing down) to a named body or site plus a height above
/// it, or to a position.
struct MovePrimitive {
  std::string to{};               ///< a body or site of the scene; empty when position is set
  std::optional<Vec3> position{}; ///< world position of the tool
  double height = 0.12;         ///< metres above `to`
  double yaw_deg = 0;           ///< tool turn about the vertical
  Source source{};
};
/// Robot primitive: open, approach a part from above, descend, close on it and lift it.
struct PickPrimitive {
  std::string part{};
  double grasp_height = -0.012;  ///< fingertips relative to the part's centre, metres
  double yaw_deg = 0;
  Source source{};
};
/// Robot primitive: approach a slot (or a position) from above, descend to a height, open, retreat.
struct PlacePrimitive {
  std::string slot{};              ///< a site of the scene; empty when position is set
  std::optional<Vec3> position{};
  double height = 0.03;          ///< tool above the slot when it opens, metres
  double yaw_deg = 0;
  Source source{};
};
/// Robot primitive: close the gripper where it is, on a part.
struct GraspPrimitive {
  std::string part{};
  Source source{};
};
/// Robot primitive: open the gripper.
struct ReleasePrimitive {
  Source source{};
};
/// Robot primitive: keep still for a time.
struct HoldPrimitive {
  double duration = 1.0;  ///< seconds, > 0
  Source source{};
};
/// Robot primitive: keep the pose and push straight down with a force for a time.
struct PressPrimitive {
  double force = 10.0;    ///< newtons, > 0
  double duration = 1.0;  ///< seconds, > 0
  Source source{};
};
/// One step of a robot task (docs/method.md section 3).
using Primitive = std::variant<MovePrimitive, PickPrimitive, PlacePrimitive, GraspPrimitive, ReleasePrimitive,
                               HoldPrimitive, PressPrimitive>;

/// Human skill: walk round the table to a named site or body, or to a floor position (x y).
struct GotoSkill {
  std::string to{};                ///< empty when position is set
  std::optional<Vec3> position{};  ///< z is ignored
  Source source{};
};
/// Human skill: move the hand to a position.
struct ReachSkill {
  Vec3 position{};
  Source source{};
};
/// Human skill: walk near a part, take it in the hand and lift it.
struct PickSkill {
  std::string part{};
  Source source{};
};
/// Human skill: set the held part down in a slot or at a position (x y on the table top, or x y z).
struct PlaceSkill {
  std::string part{};
  std::string slot{};              ///< empty when position is set
  std::optional<Vec3> position{};
  bool on_table = false;         ///< the position gave x y only: the part goes on the table top
  Source source{};
};
/// Human skill: manual work in place for a time.
struct WorkSkill {
  double duration = 0;  ///< seconds, > 0
  Source source{};
};
/// One step of a human task (the human proxy).
using Skill = std::variant<GotoSkill, ReachSkill, PickSkill, PlaceSkill, WorkSkill>;

/// The type name of a step as written in job files ("move", "goto", ...).
std::string_view typeName(const Primitive& step);
std::string_view typeName(const Skill& step);
/// Where a step was written.
const Source& sourceOf(const Primitive& step);
const Source& sourceOf(const Skill& step);

/// A task of the job and what each capable worker needs for it.
struct Task {
  std::string name;
  std::string description;
  std::map<std::string, double> duration;  // nominal seconds per capable worker (T_ij); the keys are A_i
  std::map<std::string, double> cost;      // c_ij per capable worker; defaults to the duration
  std::vector<Primitive> primitives;       // for robot workers (physics executor)
  std::vector<Skill> skills;               // for human workers (the human proxy)
  std::optional<double> spread;            // overrides the human worker's spread for this task
  Source source;                           // where the task was written
  /// True when worker may do this task.
  bool capable(const std::string& worker) const { return duration.count(worker) != 0; }
};

/// A joint worker-task budget: sum of usage over chosen pairs <= limit (docs/method.md section 4).
struct Budget {
  std::string name;
  double limit = 0;
  std::map<std::pair<std::string, std::string>, double> usage;  // (worker, task) -> amount
};

/// MuJoCo's integrator, as `physics.integrator` names it: euler, implicit or rk4.
enum class Integrator { kEuler, kImplicit, kRk4 };
std::string_view toString(Integrator integrator);

/// Where robot costs c_ij come from (`costs:`): kJob, the job's cost and duration tables; kEstimate, the
/// physics executor's planned duration of the task's primitives.
enum class CostSource { kJob, kEstimate };
std::string_view toString(CostSource costs);

/// How the physics workcell steps (`physics:`); an unset field keeps the scene's own <option>.
struct Physics {
  std::optional<Integrator> integrator;  ///< unset: the scene's
  std::optional<double> timestep;   ///< seconds per step; unset: the scene's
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
  /// Where robot costs c_ij come from (`costs:`).
  CostSource costs = CostSource::kJob;
  /// Speed and separation monitoring: full robot speed at or beyond protective metres from a person,
  /// stopped at or within minimum metres.
  double separation_protective = 1.0;
  double separation_minimum = 0.3;
  /// The integrator and timestep of the physics workcell.
  Physics physics;
  /// Roots of package://NAME/... mesh and model URIs, by package name (resolved against the job folder).
  std::map<std::string, std::filesystem::path> packages;
  /// The scene's MJCF files in merge order (resolved against the job folder); empty: the shipped
  /// models/workcell.xml. scene_sources holds where each was written.
  std::vector<std::filesystem::path> scene;
  std::vector<Source> scene_sources;
  /// Where the top-level keys were written.
  Source source;

  /// Throws JobError "FILE:LINE: PATH: what" for an entry of this job's file.
  [[noreturn]] void fail(const Source& at, const std::string& what) const;

  /// The worker of that name, or nullptr.
  const Worker* findWorker(std::string_view name) const;
  /// The task of that name, or nullptr.
  const Task* findTask(std::string_view name) const;
  /// The index of the group holding the task, or -1.
  int groupOf(std::string_view task) const;
};

/// Throws JobError "FILE:LINE: PATH: what is wrong; what was expected" (the one format of job errors).
[[noreturn]] void failAt(const std::filesystem::path& file, const Source& at, const std::string& what);

/// The candidate closest to word by edit distance when it is close enough to be a likely typo.
std::optional<std::string> nearestName(std::string_view word, const std::vector<std::string>& candidates);

/// "unknown WHAT 'word'; did you mean 'x'?" or "unknown WHAT 'word'; expected one of: a, b, c" (or
/// "; expected EXPECTED" when given instead of the list).
std::string unknownName(std::string_view what, std::string_view word, const std::vector<std::string>& candidates,
                        std::string_view expected = {});

/// Loads jobs/NAME (a folder holding job.yaml) or a job.yaml itself; throws JobError.
Job loadJob(const std::filesystem::path& path);
/// Parses job.yaml text; file names it in errors.
Job parseJob(const std::string& yaml, const std::string& file);

}  // namespace workcell::job
