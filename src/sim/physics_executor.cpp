#include "workcell/sim/physics_executor.hpp"

#include <set>

#include "workcell/mujoco/names.hpp"
#include "workcell/robot/joint_planner.hpp"
#include "workcell/sim/scene_check.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace workcell::sim {

namespace {

constexpr double kSlotTolerance = 0.025;  // a part within this horizontal distance of its slot is in it
constexpr std::string_view kZonePrefix = "zone_";  // box sites of this name are shared zones
constexpr double kZoneWaitLimit = 60;  // seconds a motion may wait for a shared zone before its task fails
constexpr double kStopLimit = 60;  // seconds an arm may be held stopped by a person before its task fails
constexpr double kHomeClearance = 0.15;  // metres an arm rises first when its direct way home collides
// seconds an arm whose task ends in a shared zone is expected to take to leave it on its way home
constexpr double kReturnAllowance = 1.0;
constexpr double kAtStation = 0.05;  // metres: a person this close to their mount is at their station
// metres: another person on the floor map, a square this half size that the map's clearance (0.35 m)
// grows: 0.6 m from their root, room for both bodies and a hand carried in front
constexpr double kPersonHalf = 0.25;
constexpr double kReachRadius = 0.04;  // metres: the person's reaching arm, shoulder to hand

std::size_t armIndex(const SceneSpec& spec, const std::string& name) {
  for (std::size_t k = 0; k < spec.arms.size(); ++k) {
    if (spec.arms[k].name == name) return k;
  }
  throw std::logic_error("no arm '" + name + "' in the scene");
}

// an idle arm keeps its gripper open if it is more than half open, else closed
double heldOpening(const robot::Arm& arm, const mjData* d) {
  const double open = std::min(0.04, arm.maxOpening());
  return arm.gripperOpening(d) > open / 2 ? open : 0.0;
}

}  // namespace

robot::GripperMode gripperMode(job::Gripper gripper) {
  switch (gripper) {
    case job::Gripper::kOwn: return robot::GripperMode::kOwn;
    case job::Gripper::kNone: return robot::GripperMode::kNone;
    case job::Gripper::kWorkcell: break;
  }
  return robot::GripperMode::kWorkcell;
}

robot::RobotModelSpec robotModelSpec(const job::Job& job, const job::Worker& worker) {
  robot::RobotModelSpec spec;
  if (!worker.model) return spec;  // the shipped arm
  const job::RobotModel& m = *worker.model;
  spec.urdf = m.urdf.string();
  spec.mjcf = m.mjcf.string();
  spec.tool = m.tool;
  spec.base = m.base;
  if (m.tcp_offset) spec.tcp_offset = *m.tcp_offset;
  if (m.tcp_rpy) spec.tcp_rpy = *m.tcp_rpy;
  spec.gripper = gripperMode(m.gripper);
  spec.fingers = m.fingers;
  for (const auto& [name, dir] : job.packages) spec.packages[name] = dir.string();
  return spec;
}

SceneSpec episodeSceneSpec(const job::Job& job, const std::string& models_dir) {
  SceneSpec spec = sceneSpecOf(job, models_dir);
  for (const auto& w : job.workers) {
    if (w.kind == job::WorkerKind::kHuman) {
      // a person stands on the floor: the mount's z is ignored
      spec.humans.push_back({w.name, {(*w.mount)[0], (*w.mount)[1], 0.0}, (*w.mount)[3] * M_PI / 180});
      continue;
    }
    spec.arms.push_back({w.name, {(*w.mount)[0], (*w.mount)[1], (*w.mount)[2]}, (*w.mount)[3] * M_PI / 180,
                         robotModelSpec(job, w)});
  }
  for (const auto& p : job.parts) spec.parts.push_back({p.kind, p.name, p.at});
  return spec;
}

ExportedScene exportScene(const job::Job& job, const std::string& models_dir) {
  PhysicsOptions options;
  options.models_dir = models_dir;
  // the episode's own checks and errors, and its compile: what is exported is what an episode simulates
  const PhysicsExecutor episode(job, options);
  SceneText text = generateScene(episodeSceneSpec(job, models_dir));
  ExportedScene out;
  out.files = text.files;
  const std::string template_path = text.template_path;
  // compileScene writes the buffer sizes computed from the scene into the text's <size>
  const Scene scene = compileScene(std::move(text));
  out.xml = mujoco::savedModelXml(scene.xml, template_path, out.files,
                                  [&job](mjModel* m) { applyPhysics(job.physics, m); });
  return out;
}

PhysicsExecutor::PhysicsExecutor(const job::Job& job, PhysicsOptions options)
    : job_(job), options_(std::move(options)), ik_cache_(options_.ik_cache), pace_(options_.seed) {
  // every problem of the job is a job error at its line, found before any scene is built
  try {
    checkJobBeforeScene(job, options_.models_dir, options_.scenes);
  } catch (const job::JobError&) {
    throw;
  } catch (const std::runtime_error& e) {
    // a scene file that cannot be read or merged
    job.fail(job.source.at("scene"), e.what());
  }
  const SceneSpec spec = episodeSceneSpec(job, options_.models_dir);
  std::shared_ptr<const SharedScene> scene = compileScene(job, spec);
  model_ = scene->copyModel();
  applyPhysics(job.physics, model_.get());
  const mjModel* m = model_.get();
  checkJobAgainstScene(job, m);
  data_.reset(mj_makeData(m));
  scratch_.reset(mj_makeData(m));
  planning_.reset(mj_makeData(m));
  for (std::size_t k = 0; k < spec.arms.size(); ++k) {
    const std::string& name = spec.arms[k].name;
    arms_[name] = std::make_unique<robot::Arm>(m, scene->arms()[k]);
    // a solve seen before (the same arm, target, seed and fingers: an estimate's pick repeated by another
    // task, a plan repeated when its task starts) is answered from the cache, bit for bit the same
    arms_[name]->setIkCache(&ik_cache_);
    arms_[name]->setReachEnvelope(options_.reach_envelope);
  }
  for (const auto& h : spec.humans) {
    humans_[h.name] = std::make_unique<human::HumanProxy>(m, h.name, job.findWorker(h.name)->walk_speed);
  }
  setUpMonitors(spec, *scene);
  placeArmsAtTheirReadyPoses(spec, scene->arms());
  findZones();
  clock_.set(data_->time);
}

PhysicsExecutor::~PhysicsExecutor() = default;

const std::string* PhysicsExecutor::runningTask(const std::string& worker) const {
  for (const auto& [task, r] : tasks_) {
    if (r.worker == worker && r.state == exec::TaskState::kRunning) return &task;
  }
  return nullptr;
}

// the job's scene, compiled once per distinct scene in the process (this episode simulates a private
// copy of it); what MuJoCo or the importer refuses is a job error at the line that brought it in
std::shared_ptr<const SharedScene> PhysicsExecutor::compileScene(const job::Job& job, const SceneSpec& spec) const {
  SceneCache& scenes = options_.scenes != nullptr ? *options_.scenes : SceneCache::global();
  try {
    return scenes.get(spec);
  } catch (const ArmImportError& e) {
    // a robot model that cannot be imported is an error of the worker that names it
    const job::Worker* w = job.findWorker(e.arm());
    job.fail(w != nullptr && w->model ? w->model->source : job.source, std::string(e.what()) +
                                                                        "; expected a model workcell can import");
  } catch (const std::runtime_error& e) {
    // MuJoCo refused the assembled scene: the fault is in a robot model when MuJoCo names one of its
    // elements (they carry the worker's prefix), else in the scene files; either way bad input
    const std::string what = e.what();
    for (const auto& w : job.workers) {
      if (w.kind != job::WorkerKind::kRobot) continue;
      if (what.find("'" + w.name + "_") != std::string::npos || what.find("= " + w.name + "_") != std::string::npos) {
        job.fail(w.model ? w.model->source : w.source, what + "; expected a model MuJoCo accepts");
      }
    }
    job.fail(job.scene.empty() ? job.source : job.source.at("scene"), what + "; expected scene files MuJoCo accepts");
  }
}

// the contact tally per class of pair, separation monitoring, and the geoms both measure
void PhysicsExecutor::setUpMonitors(const SceneSpec& spec, const SharedScene& scene) {
  const mjModel* m = model_.get();
  const job::Job& job = job_;
  // contacts are tallied per class of pair: each arm's tree, each person's bodies, each part
  {
    std::vector<int> robots, people, parts;
    for (std::size_t k = 0; k < spec.arms.size(); ++k) {
      arm_order_.push_back(spec.arms[k].name);
      robots.push_back(m->body_rootid[mj_name2id(m, mjOBJ_BODY, scene.arms()[k].base_body.c_str())]);
    }
    for (const auto& [name, proxy] : humans_) {
      for (int body : proxy->bodies()) people.push_back(body);
    }
    for (const auto& p : job.parts) parts.push_back(mj_name2id(m, mjOBJ_BODY, p.name.c_str()));
    moving_.assign(arm_order_.size(), false);
    contacts_ = std::make_unique<ContactMonitor>(m, robots, people, parts);
  }
  monitor_.protective = job.separation_protective;
  monitor_.minimum = job.separation_minimum;
  if (!humans_.empty()) fixture_footprints_ = humans_.begin()->second->floorMap().footprints();
  // a carried part's geoms, but for a cylinder's rim spheres (its cylinder covers them)
  for (const auto& p : job.parts) {
    const int body = mj_name2id(m, mjOBJ_BODY, p.name.c_str());
    for (int g = 0; body >= 0 && g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] == body && m->geom_type[g] != mjGEOM_SPHERE) part_geoms_[p.name].push_back(g);
    }
  }
  // separation is measured on geometry: every collision geom of the people and of each arm
  for (int g = 0; g < m->ngeom; ++g) {
    if ((m->geom_contype[g] | m->geom_conaffinity[g]) == 0) continue;
    if (contacts_->role(g) == ContactMonitor::Role::kHuman) {
      human_geoms_.push_back(g);
      const int root = m->body_rootid[m->geom_bodyid[g]];
      for (const auto& [name, proxy] : humans_) {
        const std::vector<int> own = proxy->bodies();
        if (std::find(own.begin(), own.end(), root) != own.end()) person_geoms_[name].push_back(g);
      }
    }
    if (contacts_->role(g) == ContactMonitor::Role::kRobot) arm_geoms_[arm_order_[static_cast<std::size_t>(contacts_->armOf(g))]].push_back(g);
  }
}

// shared zones: box sites named zone_NAME, fixed in the world
void PhysicsExecutor::findZones() {
  const mjModel* m = model_.get();
  for (int site = 0; site < m->nsite; ++site) {
    const char* name = mj_id2name(m, mjOBJ_SITE, site);
    if (name == nullptr || std::string_view(name).rfind(kZonePrefix, 0) != 0 || m->site_type[site] != mjGEOM_BOX) continue;
    Zone z;
    z.name = std::string(name).substr(std::string_view(kZonePrefix).size());
    z.centre = Eigen::Vector3d(data_->site_xpos + 3 * site);
    z.axes = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(data_->site_xmat + 9 * site);
    z.half = Eigen::Vector3d(m->site_size + 3 * site);
    zones_.push_back(std::move(z));
  }
}

void PhysicsExecutor::placeArmsAtTheirReadyPoses(const SceneSpec& spec, const std::vector<robot::RobotMjcf>& arms) {
  const mjModel* m = model_.get();
  mj_forward(m, data_.get());
  for (const auto& [name, arm] : arms_) {
    const job::Worker* w = job_.findWorker(name);
    const robot::RobotMjcf& meta = arms[armIndex(spec, name)];
    Eigen::VectorXd q;
    // the job's ready pose, else the tool 0.35 m above the table and 0.4 m in front of the base, pointing
    // down, solved from the model's home keyframe (its posture: elbow up, wrist turned) when it has one.
    // The keyframe itself is a pose for the arm alone, not for a cell: as the ready pose, the Menagerie
    // UR5e's pressed the other arm and the iiwa14's reached into the person's way
    const bool given = w->model && !w->model->ready.empty();
    if (given) {
      const std::vector<double>& ready = w->model->ready;
      const job::Source at = w->model->source.at("ready");
      const std::string what = "ready";
      if (static_cast<int>(ready.size()) != arm->dofs()) {
        job_.fail(at, "robot '" + name + "': " + what + " has " + std::to_string(ready.size()) + " angles; expected " +
                          std::to_string(arm->dofs()) + ", one per arm joint");
      }
      q = Eigen::Map<const Eigen::VectorXd>(ready.data(), static_cast<Eigen::Index>(ready.size()));
      for (int k = 0; k < arm->dofs(); ++k) {
        if (q[k] < arm->lowerLimits()[k] - 1e-9 || q[k] > arm->upperLimits()[k] + 1e-9) {
          job_.fail(at, "robot '" + name + "': " + what + " puts joint " +
                            meta.arm_joints[static_cast<std::size_t>(k)].substr(meta.prefix.size()) +
                            " outside its limits");
        }
      }
    } else {
      const double yaw = (*w->mount)[3] * M_PI / 180;
      robot::Pose ready;
      ready.position = Eigen::Vector3d((*w->mount)[0] + 0.4 * std::cos(yaw), (*w->mount)[1] + 0.4 * std::sin(yaw),
                                       (*w->mount)[2] + 0.35);
      ready.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
      mj_copyData(scratch_.get(), m, data_.get());
      Eigen::VectorXd seed = arm->jointPositions(data_.get());
      if (static_cast<int>(meta.home.size()) == arm->dofs()) {
        seed = Eigen::Map<const Eigen::VectorXd>(meta.home.data(), static_cast<Eigen::Index>(meta.home.size()));
      }
      const robot::IkResult ik = arm->inverseKinematics(scratch_.get(), ready, seed, true);
      if (!ik.ok) {
        job_.fail(w->source.at("mount"), "robot '" + name + "' cannot reach its ready pose from this mount (" +
                                             ik.reason + "); expected a mount from which the tool reaches 0.4 m in front of the base");
      }
      q = ik.q;
      // a ready pose with a link in the table or a fixture is searched for a clear one near it
      mj_copyData(scratch_.get(), m, data_.get());
      if (arm->collisionAt(scratch_.get(), q)) {
        const robot::IkResult clear = robot::clearInverseKinematics(*arm, scratch_.get(), ready, q, 24);
        if (clear.ok && !arm->collisionAt(scratch_.get(), clear.q)) q = clear.q;
      }
    }
    arm->setJointPositions(data_.get(), q);
    home_[name] = q;
  }
  mj_forward(m, data_.get());
  // a ready pose must be clear of the fixtures and of the other arms at theirs
  for (const auto& [name, arm] : arms_) {
    mj_copyData(scratch_.get(), m, data_.get());
    if (auto hit = arm->collisionAt(scratch_.get(), home_.at(name))) {
      const job::Worker* w = job_.findWorker(name);
      const bool ready = w->model && !w->model->ready.empty();
      job_.fail(ready ? w->model->source.at("ready") : w->source.at("mount"),
                "robot '" + name + "': its ready pose collides (" + *hit + "); expected " +
                    (ready ? "a ready pose" : "a mount, or a model ready: pose,") + " with every link clear of the cell");
    }
  }
}

void PhysicsExecutor::planAroundOthers(const std::string& person) {
  if (humans_.size() < 2) return;
  std::vector<human::Footprint> floor = fixture_footprints_;
  for (const auto& [other, proxy] : humans_) {
    if (other == person) continue;
    // where the other person stands, a square the floor map's clearance keeps this one's root away from
    const Eigen::Vector3d at = proxy->rootPosition(data_.get());
    human::Footprint f;
    f.corners = human::convexHull({{at.x() + kPersonHalf, at.y() - kPersonHalf}, {at.x() + kPersonHalf, at.y() + kPersonHalf},
                                   {at.x() - kPersonHalf, at.y() + kPersonHalf}, {at.x() - kPersonHalf, at.y() - kPersonHalf}});
    f.name = "person '" + other + "'";
    floor.push_back(std::move(f));
  }
  humans_.at(person)->setFloorMap(human::FloorMap(std::move(floor)));
}

void PhysicsExecutor::stepBack(const std::string& person, const std::string& task) {
  const job::Worker& w = *job_.findWorker(person);
  human::HumanProxy& proxy = *humans_.at(person);
  planAroundOthers(person);
  const Eigen::Vector3d at = proxy.rootPosition(data_.get());
  if (std::hypot(at.x() - (*w.mount)[0], at.y() - (*w.mount)[1]) < kAtStation) return;
  job::GotoSkill home;
  home.position = job::Vec3{(*w.mount)[0], (*w.mount)[1], 0.0};
  stepping_back_[person] = std::make_unique<human::HumanSkillRunner>(proxy, std::vector<job::Skill>{home});
  pending_.push_back({clock_.now(), exec::SteppedBack{person, task}});
}

robot::JointPath PhysicsExecutor::pathHome(const std::string& name) {
  const robot::Arm& arm = *arms_.at(name);
  const Eigen::VectorXd q = arm.jointPositions(data_.get());
  mj_copyData(scratch_.get(), model_.get(), data_.get());
  robot::JointPath direct = arm.planJointMove(q, home_.at(name));
  if (!arm.pathCollision(scratch_.get(), direct)) return direct;
  // the way home would go through a fixture or another arm: straight up first, then home
  robot::Pose up = arm.forwardKinematics(scratch_.get(), q);
  up.position.z() += kHomeClearance;
  const robot::IkResult lift = arm.inverseKinematics(scratch_.get(), up, q);
  if (!lift.ok) return direct;
  robot::JointPath first = arm.planJointMove(q, lift.q);
  const robot::JointPath second = arm.planJointMove(lift.q, home_.at(name));
  if (arm.pathCollision(scratch_.get(), first) || arm.pathCollision(scratch_.get(), second)) return direct;
  const double offset = first.duration();
  for (std::size_t k = 1; k < second.points.size(); ++k) {
    first.times.push_back(offset + second.times[k]);
    first.points.push_back(second.points[k]);
  }
  return first;
}

std::string PhysicsExecutor::geomName(int geom) const {
  if (geom < 0) return "point";
  return mujoco::geomLabel(model_.get(), geom);
}

std::vector<Capsule> PhysicsExecutor::peopleCapsules(const mjData* d) const {
  std::vector<Capsule> out;
  if (human_points_) {
    // points given in place of the people (tests, other proxies): spheres of no size
    for (const Eigen::Vector3d& p : human_points_(d)) out.push_back({p, p, 0.0, -1});
    return out;
  }
  for (int g : human_geoms_) out.push_back(boundingCapsule(model_.get(), d, g));
  // a reach beyond the working arm's length leaves a gap at the elbow: the reach from the shoulder to
  // the hand stands for the leaning body
  for (const auto& [name, proxy] : humans_) {
    const human::HumanPose pose = proxy->pose(d);
    const Eigen::Vector3d shoulder = human::HumanProxy::shoulder(pose);
    if ((pose.hand - shoulder).norm() <= human::HumanProxy::kUpperArm + human::HumanProxy::kForearm) continue;
    out.push_back({shoulder, pose.hand, kReachRadius, mj_name2id(model_.get(), mjOBJ_GEOM, (name + "_hand").c_str())});
  }
  return out;
}

std::vector<Capsule> PhysicsExecutor::armCapsules(const std::string& arm, const mjData* d, const std::string& held) const {
  std::vector<Capsule> out;
  auto geoms = arm_geoms_.find(arm);
  if (geoms != arm_geoms_.end()) {
    for (int g : geoms->second) out.push_back(boundingCapsule(model_.get(), d, g));
  } else {
    // a model without collision geometry: the line through its links' origins
    const std::vector<Eigen::Vector3d> chain = arms_.at(arm)->linkChain(d);
    for (std::size_t k = 1; k < chain.size(); ++k) out.push_back({chain[k - 1], chain[k], 0.0, -1});
  }
  // what it carries is part of it
  if (!held.empty()) {
    if (auto payload = part_geoms_.find(held); payload != part_geoms_.end()) {
      for (int g : payload->second) out.push_back(boundingCapsule(model_.get(), d, g));
    }
  }
  return out;
}

int PhysicsExecutor::zoneAt(const Eigen::Vector3d& p, double margin) const {
  for (std::size_t k = 0; k < zones_.size(); ++k) {
    const Eigen::Vector3d local = zones_[k].axes.transpose() * (p - zones_[k].centre);
    if ((local.cwiseAbs() - zones_[k].half).maxCoeff() <= margin) return static_cast<int>(k);
  }
  return -1;
}

bool PhysicsExecutor::passZone(const std::string& worker, const std::string& task, const Eigen::Vector3d& target) {
  const int k = zoneAt(target);
  auto waiting = waiting_.find(worker);
  if (k < 0) {
    if (waiting != waiting_.end()) waiting_.erase(waiting);
    return true;
  }
  Zone& z = zones_[static_cast<std::size_t>(k)];
  if (z.holder.empty() || z.holder == worker) {
    if (z.holder.empty()) {
      z.holder = worker;
      z.since = clock_.now();
      const double waited = waiting != waiting_.end() ? clock_.now() - waiting->second.second : 0.0;
      pending_.push_back({clock_.now(), exec::ZoneChanged{exec::ZoneChanged::Kind::kEnter, worker, task, z.name, {}, waited}});
    }
    if (waiting != waiting_.end()) waiting_.erase(waiting);
    return true;
  }
  if (waiting == waiting_.end() || waiting->second.first != z.name) {
    waiting_[worker] = {z.name, clock_.now()};
    pending_.push_back({clock_.now(), exec::ZoneChanged{exec::ZoneChanged::Kind::kWait, worker, task, z.name, z.holder, 0}});
  }
  return false;
}

void PhysicsExecutor::releaseZones(const mjData* d) {
  for (Zone& z : zones_) {
    if (z.holder.empty()) continue;
    const int k = static_cast<int>(&z - zones_.data());
    // where the holder's tool (an arm) or hand (a person) is, and where its current motion goes
    auto arm = arms_.find(z.holder);
    auto person = humans_.find(z.holder);
    const Eigen::Vector3d at = arm != arms_.end() ? Eigen::Vector3d(d->site_xpos + 3 * arm->second->tcpSite())
                                                  : person->second->pose(d).hand;
    // a person with nothing to do (no task, not walking back) holds no zone, wherever the hand rests
    const std::string* busy = runningTask(z.holder);
    const bool idle_person = person != humans_.end() && busy == nullptr && stepping_back_.count(z.holder) == 0;
    if (zoneAt(at) == k && !idle_person) continue;
    // the tool or hand is out; still held while the current motion heads into it
    if (busy != nullptr) {
      const Running& r = tasks_.at(*busy);
      const Eigen::Vector3d* heading = r.runner ? r.runner->heading() : r.human->heading();
      if (heading != nullptr && zoneAt(*heading) == k) continue;
    }
    pending_.push_back({clock_.now(), exec::ZoneChanged{exec::ZoneChanged::Kind::kLeave, z.holder,
                                                        busy != nullptr ? *busy : std::string(), z.name, {}, 0}});
    z.holder.clear();
  }
}

std::vector<std::pair<double, double>> PhysicsExecutor::zoneIntervals(const std::vector<PlannedStep>& schedule, int k,
                                                                     bool inside) const {
  std::vector<std::pair<double, double>> out;
  double from = 0;
  for (const PlannedStep& s : schedule) {
    if (!s.motion) continue;
    const bool ends_inside = zoneAt(s.target) == k;
    if (!inside && ends_inside) from = s.start;
    if (inside && !ends_inside) out.emplace_back(from, s.end);
    inside = ends_inside;
  }
  if (inside) out.emplace_back(from, (schedule.empty() ? 0.0 : schedule.back().end) + kReturnAllowance);
  return out;
}

double PhysicsExecutor::expectedZoneWait(const job::Task& task, const std::string& worker) const {
  if (zones_.empty()) return 0;
  auto own = schedules_.find({task.name, worker});
  if (own == schedules_.end()) return 0;
  // first come, first served: the worker waits when its motion into a zone would start while another
  // robot's task is in it (as planned, or as it runs now), until that one is out
  double wait = 0;
  std::set<int> seen;
  for (const PlannedStep& s : own->second) {
    const int k = s.motion ? zoneAt(s.target) : -1;
    if (k < 0 || !seen.insert(k).second) continue;
    const double arrive = s.start;
    for (const auto& [running, r] : tasks_) {
      const std::string& other = r.worker;
      if (r.state != exec::TaskState::kRunning || other == worker || arms_.count(other) == 0) continue;
      std::optional<std::vector<PlannedStep>> rest = r.runner->remaining(clock_.now());
      if (!rest) {
        auto planned = schedules_.find({running, other});
        if (planned == schedules_.end()) continue;
        rest = planned->second;
      }
      const bool holds = zones_[static_cast<std::size_t>(k)].holder == other;
      for (const auto& [a, b] : zoneIntervals(*rest, k, holds)) {
        if (a <= arrive && arrive < b) wait = std::max(wait, b - arrive);
      }
    }
    // an idle arm on its way home out of the zone
    const std::string& holder = zones_[static_cast<std::size_t>(k)].holder;
    if (!holder.empty() && holder != worker && runningTask(holder) == nullptr) {
      if (auto back = returning_.find(holder); back != returning_.end()) {
        wait = std::max(wait, back->second.path.duration() - back->second.time - arrive);
      }
    }
  }
  return wait;
}

PrimitiveWorld PhysicsExecutor::world() const {
  PrimitiveWorld w{model_.get(), data_.get(), scratch_.get(), {}};
  if (arms_.size() > 1) {
    w.others_at_rest = [this](const std::string& arm, mjData* d) {
      for (const auto& [other, other_arm] : arms_) {
        if (other != arm) other_arm->setJointPositions(d, home_.at(other));
      }
    };
  }
  return w;
}

double PhysicsExecutor::estimate(const std::string& task, const std::string& worker) const {
  // the planned duration, and for a robot the wait for a shared zone another worker holds now
  const double planned = plannedDuration(task, worker);
  if (arms_.count(worker) == 0 || !std::isfinite(planned)) return planned;
  return planned + expectedZoneWait(*job_.findTask(task), worker);
}

double PhysicsExecutor::plannedDuration(const std::string& task, const std::string& worker) const {
  const auto key = std::make_pair(task, worker);
  if (auto it = estimates_.find(key); it != estimates_.end()) return it->second;
  const job::Task* t = job_.findTask(task);
  double value = std::numeric_limits<double>::quiet_NaN();
  auto arm = arms_.find(worker);
  if (t != nullptr && arm != arms_.end()) {
    // planned from the arm's ready pose with the parts as they are now and every other arm at its ready
    // pose: the estimate is cached for the episode, so it must not depend on where another arm happens
    // to be passing
    PrimitiveRunner runner(*arm->second, t->primitives);
    try {
      const mjModel* m = model_.get();
      mjData* at_home = planning_.get();
      mj_copyData(at_home, m, data_.get());
      for (const auto& [other, other_arm] : arms_) {
        if (other != worker) other_arm->setJointPositions(at_home, home_.at(other));
      }
      mj_kinematics(m, at_home);
      std::vector<PlannedStep> schedule;
      const PrimitiveWorld planning{m, at_home, scratch_.get(), {}};
      std::string why;
      if (auto e = runner.estimate(planning, home_.at(worker), &why, &schedule)) value = *e;
      else plan_failures_[key] = why;
      schedules_[key] = std::move(schedule);
    } catch (const mujoco::Error& e) {
      // planning hit a MuJoCo error: the arm cannot be given the task, and the episode ends on it
      const_cast<PhysicsExecutor*>(this)->fail(e.what());
    }
  } else if (t != nullptr && t->capable(worker)) {
    // a person: the allocator is told the nominal time
    value = t->duration.at(worker);
  }
  estimates_[key] = value;
  return value;
}

std::string PhysicsExecutor::cannotDo(const std::string& task, const std::string& worker) const {
  const auto it = plan_failures_.find({task, worker});
  return it == plan_failures_.end() ? std::string() : it->second;
}

std::optional<std::string> PhysicsExecutor::start(const std::string& task, const std::string& worker) {
  const job::Task* t = job_.findTask(task);
  if (t == nullptr) return "unknown task '" + task + "'";
  if (runningTask(worker) != nullptr) return "worker '" + worker + "' is busy";
  if (!fault_.empty()) return fault_;
  waiting_.erase(worker);
  stopped_since_.erase(worker);
  if (auto human = humans_.find(worker); human != humans_.end()) {
    if (!t->capable(worker)) return "worker '" + worker + "' cannot do task '" + task + "'";
    const job::Worker& w = *job_.findWorker(worker);
    const double pace = pace_.next(w, *t, worked_[worker]);
    std::vector<job::Skill> skills = t->skills;
    // a task with no skills is manual work in place, for its nominal time
    if (skills.empty()) skills.push_back(job::WorkSkill{t->duration.at(worker), t->source});
    Running r;
    r.worker = worker;
    r.start = clock_.now();
    r.expected = t->duration.at(worker);
    // the walks of this task go round the other people where they stand now
    planAroundOthers(worker);
    r.human = std::make_unique<human::HumanSkillRunner>(*human->second, std::move(skills), pace);
    // a person's reach into a shared zone waits for it too
    r.human->setGate([this, worker, task](const Eigen::Vector3d& hand) { return passZone(worker, task, hand); });
    stepping_back_.erase(worker);
    tasks_[task] = std::move(r);
    return std::nullopt;
  }
  auto arm = arms_.find(worker);
  if (arm == arms_.end()) return "worker '" + worker + "' is not in the physics workcell";
  Running r;
  r.worker = worker;
  r.start = clock_.now();
  r.expected = estimate(task, worker);
  r.runner = std::make_unique<PrimitiveRunner>(*arm->second, t->primitives);
  // each motion into a shared zone waits until the zone is free, then holds it
  r.runner->setGate([this, worker, task](const Eigen::Vector3d& target) { return passZone(worker, task, target); });
  returning_.erase(worker);
  tasks_[task] = std::move(r);
  return std::nullopt;
}

exec::TaskProgress PhysicsExecutor::progress(const std::string& task) const {
  const Running& r = tasks_.at(task);
  exec::TaskProgress p;
  p.state = r.state;
  p.expected = std::isfinite(r.expected) ? r.expected : 0;
  p.elapsed = (r.state == exec::TaskState::kRunning ? clock_.now() : r.end) - r.start;
  p.measured = p.elapsed;
  p.reason = r.reason;
  p.timed_out = r.timed_out;
  return p;
}

void PhysicsExecutor::halt(const std::string& task) {
  auto it = tasks_.find(task);
  if (it == tasks_.end() || it->second.state != exec::TaskState::kRunning) return;
  it->second.state = exec::TaskState::kFailed;
  it->second.reason = "halted";
  it->second.end = clock_.now();
  waiting_.erase(it->second.worker);
  // a halted arm goes back to its ready pose from where it stopped
  if (auto arm = arms_.find(it->second.worker); arm != arms_.end()) {
    returning_[arm->first] = Return{pathHome(arm->first), 0.0};
  }
}

double PhysicsExecutor::nextEventTime() const {
  if (std::none_of(tasks_.begin(), tasks_.end(), [](const auto& t) { return t.second.state == exec::TaskState::kRunning; })) {
    return bt::kNever;
  }
  // the next tree tick, on a fixed grid of simulation time
  const double period = 1.0 / options_.tick_rate;
  return (std::floor(clock_.now() / period + 1e-6) + 1) * period;
}

void PhysicsExecutor::stepOnce() {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  const PrimitiveWorld w = world();
  const std::vector<Capsule> people = peopleCapsules(d);
  for (auto& [name, arm] : arms_) {
    if (const std::string* task = runningTask(name)) {
      stepArmTask(name, *arm, w, people, *task);
    } else {
      stepIdleArm(name, *arm, w, people);
    }
  }
  releaseZones(d);
  stepPeople();
  std::optional<mujoco::SimFault> fault = stepPhysics();
  ++steps_;
  measurePeopleOverlap();
  contacts_->observe(d, moving_);
  clock_.set(static_cast<double>(steps_) * m->opt.timestep);
  for (const auto& observer : observers_) observer(d, clock_.now());
  if (!fault) fault = mujoco::checkData(m, d, seen_);
  if (fault) fail(fault->message);
}

// an idle arm goes back to its ready pose, clear of the shared zones, and holds it there
void PhysicsExecutor::stepIdleArm(const std::string& name, robot::Arm& arm, const PrimitiveWorld& w,
                                  const std::vector<Capsule>& people) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  auto back = returning_.find(name);
  if (back == returning_.end()) {
    holdArm(arm, w, home_[name], heldOpening(arm, d));
    return;
  }
  const double speed = people.empty() ? 1.0 : monitor_.scale(closestPair(people, armCapsules(name, d)).distance);
  Eigen::VectorXd q(arm.dofs()), qd(arm.dofs());
  back->second.path.sample(back->second.time, q, qd);
  back->second.time += m->opt.timestep * speed;
  arm.control(m, d, q, qd * speed);
  arm.commandGripper(d, heldOpening(arm, d));
  if (back->second.time > back->second.path.duration()) returning_.erase(back);
}

// one step of the task an arm runs: its zone wait and stop limits, speed and separation monitoring,
// and its primitive
void PhysicsExecutor::stepArmTask(const std::string& name, robot::Arm& arm, const PrimitiveWorld& w,
                                  const std::vector<Capsule>& people, const std::string& task) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  Running& r = tasks_.at(task);
  // a motion that has waited too long for a shared zone fails: the holder may itself be waiting
  if (auto wait = waiting_.find(name); wait != waiting_.end() && clock_.now() - wait->second.second > kZoneWaitLimit) {
    r.state = exec::TaskState::kFailed;
    r.timed_out = true;
    r.reason = "waited " + std::to_string(static_cast<int>(kZoneWaitLimit)) + " s for zone '" + wait->second.first +
               "'";
    r.end = clock_.now();
    waiting_.erase(wait);
    returning_[name] = Return{pathHome(name), 0.0};
    return;
  }
  // speed and separation monitoring: slow down near a person, stop close to one
  double speed = 1.0;
  if (!people.empty()) {
    const std::vector<Capsule> robot = armCapsules(name, d, r.runner->held());
    const ClosestPair near = closestPair(people, robot);
    const double distance = near.distance;
    speed = monitor_.scale(distance);
    double& reported = reported_scale_.try_emplace(name, 1.0).first->second;
    // log a change of state (full, slowed, stopped), or a change of more than a quarter while slowed
    const auto state = [](double s) { return s >= 1 ? 2 : (s <= 0 ? 0 : 1); };
    if (state(speed) != state(reported) || std::abs(speed - reported) > 0.25) {
      using Kind = exec::SpeedChanged::Kind;
      const Kind kind = speed >= 1 ? Kind::kResume : (speed <= 0 ? Kind::kStop : Kind::kSlowdown);
      pending_.push_back({clock_.now(), exec::SpeedChanged{kind, name, task, speed, distance,
                                                           geomName(people[static_cast<std::size_t>(near.first)].geom),
                                                           geomName(robot[static_cast<std::size_t>(near.second)].geom)}});
      reported = speed;
    }
  }
  // an arm kept stopped by a person for too long fails its task (the person may stay for good)
  if (speed <= 0) {
    const double since = stopped_since_.try_emplace(name, clock_.now()).first->second;
    if (clock_.now() - since > kStopLimit) {
      r.state = exec::TaskState::kFailed;
      r.timed_out = true;
      r.reason = "stopped " + std::to_string(static_cast<int>(kStopLimit)) + " s by a person within " +
                 std::to_string(monitor_.minimum) + " m";
      r.end = clock_.now();
      stopped_since_.erase(name);
      waiting_.erase(name);
        returning_[name] = Return{pathHome(name), 0.0};
      return;
    }
  } else {
    stopped_since_.erase(name);
  }
  if (auto outcome = r.runner->step(w, clock_.now(), m->opt.timestep, speed)) {
    r.state = outcome->ok ? exec::TaskState::kSucceeded : exec::TaskState::kFailed;
    r.reason = outcome->reason;
    r.timed_out = outcome->timed_out;
    r.end = clock_.now();
    waiting_.erase(name);
    // back to the ready pose, out of the shared zones
    returning_[name] = Return{pathHome(name), 0.0};
    holdArm(arm, w, arm.jointPositions(d), heldOpening(arm, d));
  }
}

// people: their skills move the mocap bodies
void PhysicsExecutor::stepPeople() {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  for (auto& [name, proxy] : humans_) {
    const std::string* running = runningTask(name);
    if (running == nullptr) {
      // a person without a task walks back to their station, out of the arms' way
      auto back = stepping_back_.find(name);
      if (back != stepping_back_.end() && back->second->step(model_.get(), d, clock_.now(), m->opt.timestep)) {
        stepping_back_.erase(back);
      }
      continue;
    }
    const std::string task = *running;
    Running& r = tasks_.at(task);
    if (auto wait = waiting_.find(name); wait != waiting_.end() && clock_.now() - wait->second.second > kZoneWaitLimit) {
      r.state = exec::TaskState::kFailed;
      r.timed_out = true;
      r.reason = "waited " + std::to_string(static_cast<int>(kZoneWaitLimit)) + " s for zone '" + wait->second.first + "'";
      r.end = clock_.now();
      worked_[name] += r.end - r.start;
      waiting_.erase(wait);
      stepBack(name, task);
      continue;
    }
    if (auto outcome = r.human->step(model_.get(), d, clock_.now(), m->opt.timestep)) {
      r.state = outcome->ok ? exec::TaskState::kSucceeded : exec::TaskState::kFailed;
      r.reason = outcome->reason;
      r.end = clock_.now();
      worked_[name] += r.end - r.start;
      stepBack(name, task);
    }
  }
}

// mj_step, timed; a full buffer or an unstable state is the fault it returns
std::optional<mujoco::SimFault> PhysicsExecutor::stepPhysics() {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  // a full buffer or an unstable state ends the episode instead of going on from what MuJoCo silently
  // dropped or reset (its messages go to the episode through the scope of advanceTo, never to a file)
  std::optional<mujoco::SimFault> fault;
  {
    const auto t0 = std::chrono::steady_clock::now();
    try {
      mj_step(m, d);
    } catch (const mujoco::Error& e) {
      fault = mujoco::faultFromError(m, d, e);
      if (!fault) fault = mujoco::SimFault{mujoco::FaultKind::instability, d->time, e.what()};
    }
    physics_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return fault;
}

// which arms ran tasks this step, and how deep the people overlap each other
void PhysicsExecutor::measurePeopleOverlap() {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  // the contacts mj_step found at the start of the step, with the arms that were running tasks; people
  // are mocap bodies, which MuJoCo never collides with each other: their overlap is measured here
  for (std::size_t k = 0; k < arm_order_.size(); ++k) moving_[k] = runningTask(arm_order_[k]) != nullptr;
  if (person_geoms_.size() > 1) {
    // each person's capsules once, then every pair of people
    std::vector<std::vector<Capsule>> bodies;
    for (const auto& [name, geoms] : person_geoms_) {
      bodies.emplace_back();
      for (int g : geoms) bodies.back().push_back(boundingCapsule(m, d, g));
    }
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      for (std::size_t k = i + 1; k < bodies.size(); ++k) {
        double deepest = 0;
        for (const Capsule& ca : bodies[i]) {
          for (const Capsule& cb : bodies[k]) {
            deepest = std::max(deepest, ca.radius + cb.radius - segmentDistance(ca.a, ca.b, cb.a, cb.b));
          }
        }
        if (deepest > 0) contacts_->addHumanHuman(deepest);
      }
    }
  }
}

void PhysicsExecutor::advanceTo(double t) {
  const double dt = model_->opt.timestep;
  // the episode clock counts steps, so its times are exact multiples of the timestep
  // MuJoCo's warnings of these steps go to the episode's log, with the time they came at (one scope per
  // advance, not per step: the physics step is the hot path)
  mujoco::MessageScope messages([this](const std::string& text) { warnings_.emplace_back(data_->time, text); });
  while (static_cast<double>(steps_) * dt < t - 0.5 * dt) {
    if (!fault_.empty()) {
      clock_.set(t);  // nothing to simulate any more
      return;
    }
    try {
      stepOnce();
    } catch (const mujoco::Error& e) {
      // an error of MuJoCo outside mj_step (in planning or control): the episode ends on it
      fail(e.what());
    }
  }
  clock_.set(static_cast<double>(steps_) * dt);
}

void PhysicsExecutor::fail(const std::string& why) {
  if (!fault_.empty()) return;
  fault_ = why;
  for (auto& [task, r] : tasks_) {
    if (r.state != exec::TaskState::kRunning) continue;
    r.state = exec::TaskState::kFailed;
    r.reason = fault_;
    r.end = clock_.now();
  }
}

void PhysicsExecutor::takeEvents(exec::EventLog& log) {
  for (const auto& [t, text] : warnings_) log.add(t, exec::MujocoWarning{text});
  warnings_.clear();
  for (auto& e : pending_) log.add(std::move(e));
  pending_.clear();
}

std::string PhysicsExecutor::activity() const {
  std::string out;
  for (const auto& w : job_.workers) {
    if (arms_.count(w.name) == 0 && humans_.count(w.name) == 0) continue;
    const std::string* busy = runningTask(w.name);
    out += w.name + ": " + (busy == nullptr ? std::string("idle") : *busy) + "\n";
  }
  return out;
}

void PhysicsFigures::write(exec::FigureWriter& out) const {
  if (parts_placed) out.integer("parts_placed", *parts_placed);
  if (parts_expected) out.integer("parts_expected", *parts_expected);
  if (parts_lost) out.integer("parts_lost", *parts_lost);
  if (!parts.empty()) {
    out.beginList("parts");
    for (const auto& p : parts) {
      out.beginRecord("");
      out.text("part", p.part);
      out.text("slot", p.slot);
      out.flag("placed", p.placed);
      out.numbers("position", {p.position[0], p.position[1], p.position[2]});
      out.end();
    }
    out.end();
  }
  out.integer("physics_steps", physics_steps);
  if (!contacts.empty()) {
    out.beginRecord("contacts");
    for (const auto& c : contacts) {
      out.beginRecord(c.pair_class);
      out.number("max_penetration", c.max_penetration);
      out.integer("steps", c.steps);
      if (c.steps_while_moving) out.integer("steps_while_moving", *c.steps_while_moving);
      out.end();
    }
    out.end();
  }
}

std::vector<std::string> PhysicsFigures::summaryLines() const {
  if (!parts_expected) return {};
  return {"parts placed " + std::to_string(parts_placed.value_or(0)) + " of " + std::to_string(*parts_expected) +
          ", lost " + std::to_string(parts_lost.value_or(0))};
}

const PhysicsFigures& physicsFigures(const exec::ExecutorFigures& figures) {
  const auto* f = figures.as<PhysicsFigures>();
  if (f == nullptr) throw std::logic_error("the episode's executor measured no physics figures");
  return *f;
}

exec::ExecutorFigures PhysicsExecutor::figures() const {
  auto owned = std::make_shared<PhysicsFigures>();
  PhysicsFigures& f = *owned;
  const mjModel* m = model_.get();
  int placed = 0, expected = 0, lost = 0;
  for (const auto& p : job_.parts) {
    const int body = mj_name2id(m, mjOBJ_BODY, p.name.c_str());
    const Eigen::Vector3d at(data_->xpos[3 * body], data_->xpos[3 * body + 1], data_->xpos[3 * body + 2]);
    bool in_slot = false, in_any = false;
    for (int s = 0; s < m->nsite; ++s) {
      const char* name = mj_id2name(m, mjOBJ_SITE, s);
      if (name == nullptr || std::string_view(name).rfind("slot_", 0) != 0) continue;
      const double dx = at.x() - data_->site_xpos[3 * s], dy = at.y() - data_->site_xpos[3 * s + 1];
      const double dz = at.z() - data_->site_xpos[3 * s + 2];
      const bool inside = std::hypot(dx, dy) < kSlotTolerance && std::abs(dz) < 0.08;
      in_any = in_any || inside;
      if (inside && p.slot == name) in_slot = true;
    }
    if (!p.slot.empty()) ++expected;
    if (in_slot) ++placed;
    // a part that fell below the table, or a part meant for a slot that ended outside every slot
    const bool fell = at.z() < 0.7;
    if (fell || (!p.slot.empty() && !in_any)) ++lost;
    f.parts.push_back({p.name, p.slot, in_slot, {at.x(), at.y(), at.z()}});
  }
  if (!job_.parts.empty()) {
    f.parts_placed = placed;
    f.parts_expected = expected;
    f.parts_lost = lost;
  }
  f.physics_steps = steps_;
  for (int c = 0; c < kContactClasses; ++c) {
    const ContactClass cls = static_cast<ContactClass>(c);
    const ContactFigure& figure = contacts_->figure(cls);
    PhysicsFigures::Contacts out{std::string(toString(cls)), figure.max_penetration, figure.steps, {}};
    if (cls == ContactClass::kRobotHuman) out.steps_while_moving = figure.steps_while_moving;
    f.contacts.push_back(out);
  }
  exec::ExecutorFigures figures;
  figures.fault = fault_;
  figures.extension = std::move(owned);
  return figures;
}

}  // namespace workcell::sim
