#pragma once

#include <array>
#include <functional>
#include <optional>
#include <vector>
#include <map>
#include <random>
#include <memory>
#include <string>

#include "workcell/exec/executor.hpp"
#include "workcell/exec/human_pace.hpp"
#include "workcell/mujoco/faults.hpp"
#include "workcell/mujoco/scene_source.hpp"
#include "workcell/job/job.hpp"
#include "workcell/robot/arm.hpp"
#include "workcell/human/human_proxy.hpp"
#include "workcell/sim/mujoco_handles.hpp"
#include "workcell/sim/primitives.hpp"
#include "workcell/sim/scene.hpp"
#include "workcell/sim/scene_cache.hpp"
#include "workcell/sim/contact_monitor.hpp"
#include "workcell/sim/separation.hpp"

namespace workcell::sim {

/// Where a part of the physics workcell ended.
struct PartOutcome {
  std::string part;
  std::string slot;  // the slot it was meant for ("" for none)
  bool placed = false;
  std::array<double, 3> position{};
};

/// What the physics executor measured of an episode, beyond the task times.
struct PhysicsFigures final : exec::FiguresExtension {
  std::optional<int> parts_placed;
  std::optional<int> parts_expected;
  std::optional<int> parts_lost;  // fell off the table, or ended outside every slot
  std::vector<PartOutcome> parts;
  long physics_steps = 0;
  /// Contacts per class of pair ("robot_robot", "robot_fixture", "robot_human", "human_human",
  /// "part_fixture", "robot_self"): the deepest penetration [m] and the steps with such a contact.
  struct Contacts {
    std::string pair_class;
    double max_penetration = 0;
    long steps = 0;
    std::optional<long> steps_while_moving;  // robot_human: steps at which the robot ran a task
  };
  std::vector<Contacts> contacts;

  void write(exec::FigureWriter& out) const override;
  std::vector<std::string> summaryLines() const override;
};

/// The physics figures of an episode's result; throws std::logic_error when its executor gave none.
const PhysicsFigures& physicsFigures(const exec::ExecutorFigures& figures);

/// The importer's gripper mode for a job's `gripper:`.
robot::GripperMode gripperMode(job::Gripper gripper);

/// The robot a job's worker asks for (job.yaml `model:` and `packages:`); the shipped arm without a model.
robot::RobotModelSpec robotModelSpec(const job::Job& job, const job::Worker& worker);

/// The scene an episode of the job simulates: the job's scene files, its robots at their mounts, its
/// people and its parts.
SceneSpec episodeSceneSpec(const job::Job& job, const std::string& models_dir = {});

/// A job's compiled model as MuJoCo saves it (mj_saveLastXML), with the job's physics settings, and the
/// mesh files it names (to sit beside it).
struct ExportedScene {
  std::string xml;
  std::vector<mujoco::VirtualFile> files;
};

/// Checks the job as an episode does (job::JobError at the job.yaml line) and exports its scene.
ExportedScene exportScene(const job::Job& job, const std::string& models_dir = {});

/// Settings of the physics executor.
struct PhysicsOptions {
  double tick_rate = 50;  // Hz of tree ticks, in simulation time
  std::uint64_t seed = 0; // the episode's seed: human paces are drawn from it
  std::string models_dir;  // empty: modelsDir()
  SceneCache* scenes = nullptr;  // where compiled scenes are shared; null: SceneCache::global()
  // planning shortcuts, on by default; off only to measure what they save (bench/sim/plan_bench.cpp): the plans
  // and estimates are the same either way, only the reasons of refused targets differ
  bool reach_envelope = true;  // refuse targets outside an arm's reach envelope before any solve (robot::Arm::outOfReach)
  bool ik_cache = true;        // solve each distinct IK problem once per episode (robot::IkCache)
};

/// Runs robot tasks as motion primitives in MuJoCo: steps the physics at the model's timestep, drives every
/// arm's primitives in parallel, and lets the tree tick at a fixed rate in simulation time. Durations are
/// what the physics took. Any MuJoCo instability warning fails the running tasks with a clear message,
/// instead of going on from the state MuJoCo silently reset.
class PhysicsExecutor final : public exec::Executor, public mujoco::SceneSource {
 public:
  /// Checks the job against the workcell first (job::JobError at the job.yaml line: mounts, part kinds,
  /// names, slots, targets), then builds it (its robots at their mounts, its parts, its people): the
  /// compiled scene comes from the scene cache, and the executor simulates its own copy of it, so
  /// executors on different threads share one compile and never each other's state.
  PhysicsExecutor(const job::Job& job, PhysicsOptions options = {});
  ~PhysicsExecutor() override;
  std::string_view name() const override { return "physics"; }
  const bt::Clock& clock() const override { return clock_; }
  /// The planned duration of the task's primitives on the robot from its starting pose (cached); NaN
  /// when the robot cannot do it (no IK solution, say).
  double estimate(const std::string& task, const std::string& worker) const override;
  std::string cannotDo(const std::string& task, const std::string& worker) const override;
  std::optional<std::string> start(const std::string& task, const std::string& worker) override;
  exec::TaskProgress progress(const std::string& task) const override;
  void halt(const std::string& task) override;
  double nextEventTime() const override;
  void advanceTo(double t) override;
  /// Parts placed, expected and lost, where each part ended, and the physics steps taken.
  exec::ExecutorFigures figures() const override;
  /// The first fault of the simulation (a buffer overflow, an instability, a MuJoCo error), as a sentence.
  std::string fault() const override { return fault_; }

  /// Called with the live data and the time after every physics step (and once at the start): what a
  /// recorder needs to take frames; it must only read.
  using StepObserver = std::function<void(const mjData*, double)>;
  void setStepObserver(StepObserver observer) { observers_.assign(1, std::move(observer)); }
  void addStepObserver(StepObserver observer) override { observers_.push_back(std::move(observer)); }
  const mjModel* sceneModel() const override { return model(); }
  const mjData* sceneData() const override { return data(); }
  double sceneTime() const override { return clock_.now(); }
  /// Points standing for the people in speed and separation monitoring, in place of their geometry
  /// (by default the separation is measured between the people's and the arms' collision geoms).
  using HumanPoints = std::function<std::vector<Eigen::Vector3d>(const mjData*)>;
  void setHumanPoints(HumanPoints points) { human_points_ = std::move(points); }
  /// The distances of speed and separation monitoring.
  void setSeparation(SeparationMonitor monitor) { monitor_ = monitor; }
  void takeEvents(exec::EventLog& log) override;
  /// What each worker is doing now, one line per worker ("left: kit_box"), for overlays.
  std::string activity() const override;

  /// This episode's model: a copy of the shared compiled scene (the people's welds change it).
  const mjModel* model() const { return model_.get(); }
  mjData* data() const { return data_.get(); }
  /// Physics steps taken so far.
  long steps() const { return steps_; }
  /// Wall time spent inside mj_step so far (for benchmarks; never part of an episode's results).
  double physicsSeconds() const { return physics_seconds_; }
  /// What inverse kinematics has cost so far: solves asked for, answered from the cache, refused (for benchmarks).
  const robot::IkCache::Counts& ikCounts() const { return ik_cache_.counts(); }

 private:
  struct Running {
    std::string worker;
    double start = 0;
    double expected = 0;
    std::unique_ptr<PrimitiveRunner> runner;
    std::unique_ptr<human::HumanSkillRunner> human;
    exec::TaskState state = exec::TaskState::kRunning;
    double end = 0;
    std::string reason;
    bool timed_out = false;  // failed on a time limit (its motion's, a zone wait's, a stop's)
  };
  PrimitiveWorld world() const;
  // the planned duration of the task's primitives from the ready pose (cached), NaN when it cannot be
  // planned; a person's nominal time
  double plannedDuration(const std::string& task, const std::string& worker) const;
  // the task the worker runs now, or null; the episode's worker board owns busy state, this is the
  // executor's own view of the tasks it runs
  const std::string* runningTask(const std::string& worker) const;
  // the steps of the constructor
  std::shared_ptr<const SharedScene> compileScene(const job::Job& job, const SceneSpec& spec) const;
  void setUpMonitors(const SceneSpec& spec, const SharedScene& scene);
  void findZones();
  // one physics step: the arms, the zones, the people, mj_step, the contacts; then the clock and the
  // observers
  void stepOnce();
  void stepIdleArm(const std::string& name, robot::Arm& arm, const PrimitiveWorld& w, const std::vector<Capsule>& people);
  void stepArmTask(const std::string& name, robot::Arm& arm, const PrimitiveWorld& w, const std::vector<Capsule>& people,
                   const std::string& task);
  void stepPeople();
  std::optional<mujoco::SimFault> stepPhysics();
  void measurePeopleOverlap();
  // ends the episode: the running tasks fail with why, and nothing more is simulated
  void fail(const std::string& why);

  const job::Job& job_;
  PhysicsOptions options_;
  ModelPtr model_;  // the episode's own copy: MuJoCo 2.2.2 keeps the welds' eq_active and eq_data here
  DataPtr data_;
  DataPtr scratch_;
  DataPtr planning_;  // the scene as estimates see it: the parts as they are, the other arms at home
  robot::IkCache ik_cache_;  // the arms' solves (with options_.ik_cache off it only counts them)
  std::map<std::string, std::unique_ptr<robot::Arm>> arms_;    // by worker name
  std::map<std::string, std::unique_ptr<human::HumanProxy>> humans_;  // by worker name
  std::map<std::string, double> worked_;                       // seconds each person has worked
  exec::HumanPace pace_;                                       // the people's pace, from the seed
  std::map<std::string, Eigen::VectorXd> home_;         // each arm's starting joint angles
  std::map<std::string, Running> tasks_;
  mutable std::map<std::pair<std::string, std::string>, double> estimates_;
  // why a robot's estimate found no plan, by (task, worker)
  mutable std::map<std::pair<std::string, std::string>, std::string> plan_failures_;
  // the planned steps behind each robot estimate, for the expected waits at shared zones
  mutable std::map<std::pair<std::string, std::string>, std::vector<PlannedStep>> schedules_;
  // when a schedule's tool is in zone k: [from, to) intervals, the exit motion included; a schedule
  // that ends inside adds the way home; `inside` says whether it starts inside
  std::vector<std::pair<double, double>> zoneIntervals(const std::vector<PlannedStep>& schedule, int k,
                                                       bool inside) const;
  bt::ManualClock clock_;
  long steps_ = 0;
  double physics_seconds_ = 0;
  std::vector<StepObserver> observers_;
  HumanPoints human_points_;  // in place of the people's geometry, when set
  std::vector<int> human_geoms_;                       // every collision geom of the people
  std::map<std::string, std::vector<int>> person_geoms_;  // the same, by person
  std::map<std::string, std::vector<int>> arm_geoms_;  // each arm's collision geoms
  std::map<std::string, std::vector<int>> part_geoms_;  // each part's geoms that bound it when carried
  // the people as capsules (their geoms and reaching arms, or the points given in their place)
  std::vector<Capsule> peopleCapsules(const mjData* d) const;
  // an arm's collision geoms as capsules, and the part it holds
  std::vector<Capsule> armCapsules(const std::string& arm, const mjData* d, const std::string& held = {}) const;
  std::string geomName(int geom) const;
  // a person who finished a task walks back to their station (step_back), so the arms near them resume
  void stepBack(const std::string& person, const std::string& task);
  std::map<std::string, std::unique_ptr<human::HumanSkillRunner>> stepping_back_;
  // a person's walks go round the fixtures and, from where they stand when a task starts, the others
  void planAroundOthers(const std::string& person);
  // puts every arm at its ready pose (home_): the job's ready:, the model's home keyframe, or a clear IK
  // answer for the tool in front of the base; a ready pose that collides is a job error at its line
  void placeArmsAtTheirReadyPoses(const SceneSpec& spec, const std::vector<robot::RobotMjcf>& arms);
  std::vector<human::Footprint> fixture_footprints_;
  SeparationMonitor monitor_;
  std::vector<std::string> arm_order_;  // the arms in ContactMonitor's order
  std::vector<bool> moving_;            // per arm of arm_order_: running a task this step
  std::unique_ptr<ContactMonitor> contacts_;
  // per arm: the speed scale last reported (1 full, 0 stopped)
  std::map<std::string, double> reported_scale_;
  // what happened since the last takeEvents, in time order: speed changes near a person, the shared
  // zones' waits, entries and exits, and people stepping back
  std::vector<exec::Event> pending_;

  // a shared zone: a box site "zone_NAME" of the scene, held by one worker at a time
  struct Zone {
    std::string name;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  // columns: the box's axes in the world
    Eigen::Vector3d half = Eigen::Vector3d::Zero();
    std::string holder;   // the worker holding it, or empty
    double since = 0;     // when it was taken
  };
  std::vector<Zone> zones_;
  std::map<std::string, std::pair<std::string, double>> waiting_;  // worker -> (zone waited for, since)
  std::map<std::string, double> stopped_since_;  // arm -> when a person stopped it (while stopped)
  // the first zone holding p (grown by margin on every side), or -1
  int zoneAt(const Eigen::Vector3d& p, double margin = 0) const;
  // lets worker's motion to target go when its zone is free or the worker's; else logs the wait
  bool passZone(const std::string& worker, const std::string& task, const Eigen::Vector3d& target);
  // frees the zones each arm has left (its tool outside, its motion not heading in)
  void releaseZones(const mjData* d);
  // the task's expected wait for the shared zones its motions go into, held by other workers now
  double expectedZoneWait(const job::Task& task, const std::string& worker) const;
  // the path of an idle arm back to its ready pose (home_) after a task
  struct Return {
    robot::JointPath path;
    double time = 0;
  };
  std::map<std::string, Return> returning_;
  // the path of an arm from where it is to its ready pose: direct, or up first when the direct one
  // collides (checked as motions are; when neither is clear, the direct one)
  robot::JointPath pathHome(const std::string& name);
  // MuJoCo's warnings since the last takeEvents, and the first fault (the episode ends on it)
  std::vector<std::pair<double, std::string>> warnings_;
  mujoco::WarningCounts seen_{};
  std::string fault_;
};

}  // namespace workcell::sim
