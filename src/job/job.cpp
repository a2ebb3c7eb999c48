#include "workcell/job/job.hpp"
#include "workcell/job/robot_rules.hpp"

#include <yaml-cpp/yaml.h>

#include "yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace workcell::job {

std::string_view toString(WorkerKind kind) { return kind == WorkerKind::kRobot ? "robot" : "human"; }

std::string_view toString(Integrator integrator) {
  switch (integrator) {
    case Integrator::kEuler: return "euler";
    case Integrator::kImplicit: return "implicit";
    case Integrator::kRk4: return "rk4";
  }
  return "euler";
}

std::string_view toString(Gripper gripper) {
  switch (gripper) {
    case Gripper::kWorkcell: return "workcell";
    case Gripper::kOwn: return "own";
    case Gripper::kNone: return "none";
  }
  return "workcell";
}

std::string_view toString(CostSource costs) { return costs == CostSource::kEstimate ? "estimate" : "job"; }

const Worker* Job::findWorker(std::string_view name) const {
  for (const auto& w : workers) {
    if (w.name == name) return &w;
  }
  return nullptr;
}

const Task* Job::findTask(std::string_view name) const {
  for (const auto& t : tasks) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

int Job::groupOf(std::string_view task) const {
  for (std::size_t g = 0; g < groups.size(); ++g) {
    for (const auto& t : groups[g]) {
      if (t == task) return static_cast<int>(g);
    }
  }
  return -1;
}

namespace {

using detail::YamlReader;

// the job's name becomes an output folder: it must be one plain path component
void checkJobName(const YamlReader& r, const YAML::Node& n, const std::string& name) {
  const std::string allowed =
      "expected a name usable as a folder name: not empty, not '.' or '..', without '/', '\\' or control characters";
  if (name.empty() || name == "." || name == "..") r.fail(n, "job", "bad job name '" + name + "'; " + allowed);
  for (const char c : name) {
    if (c == '/' || c == '\\' || static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      r.fail(n, "job", "bad job name '" + name + "'; " + allowed);
    }
  }
}

// a part's name becomes MuJoCo body, geom, site and weld names
void checkPartName(const YamlReader& r, const YAML::Node& n, const std::string& path, const std::string& name) {
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    if (!ok) r.fail(n, path, "bad part name '" + name + "'; expected letters, digits, '_' or '-'");
  }
}

// reads one job file, keeping the file name for every message
class Reader : public YamlReader {
 public:
  using YamlReader::YamlReader;

  Job read(const YAML::Node& root) {
    Job job;
    if (!root.IsMap()) fail(root, "(top)", "expected a map with keys job, workers, tasks, groups");
    checkStructure(root, "");
    onlyKeys(root, "", {"job", "description", "workers", "tasks", "groups", "budgets", "parts", "costs", "separation",
                        "packages", "scene", "physics"});
    job.source = source(root, "");
    if (!root["job"]) fail(root, "job", "missing; expected the job's name");
    job.name = text(root["job"], "job");
    checkJobName(*this, root["job"], job.name);
    if (root["description"]) job.description = text(root["description"], "description");

    // files the job refers to are relative to its folder; they are checked before workers use them
    if (const YAML::Node packages = root["packages"]) readPackages(packages, job);
    if (const YAML::Node scene = root["scene"]) readScene(scene, job);

    // workers
    const YAML::Node workers = root["workers"];
    if (!workers || !workers.IsSequence() || workers.size() == 0) {
      fail(workers ? workers : root, "workers", "expected a list of workers, each {name, kind}");
    }
    for (std::size_t i = 0; i < workers.size(); ++i) job.workers.push_back(readWorker(workers[i], i, job));

    // tasks
    const YAML::Node tasks = root["tasks"];
    if (!tasks || !tasks.IsSequence() || tasks.size() == 0) {
      fail(tasks ? tasks : root, "tasks", "expected a list of tasks, each {name, duration: {worker: seconds}}");
    }
    for (std::size_t i = 0; i < tasks.size(); ++i) job.tasks.push_back(readTask(tasks[i], i, job));

    // groups: tasks in a group run in parallel under one RoleAllocator; groups run in sequence
    const YAML::Node groups = root["groups"];
    if (!groups || !groups.IsSequence() || groups.size() == 0) {
      fail(groups ? groups : root, "groups", "expected a list of groups, each a list of task names");
    }
    std::vector<std::string> task_names;
    for (const auto& t : job.tasks) task_names.push_back(t.name);
    std::set<std::string> grouped;
    for (std::size_t g = 0; g < groups.size(); ++g) {
      const std::string path = "groups[" + std::to_string(g) + "]";
      const YAML::Node group = groups[g];
      if (!group.IsSequence() || group.size() == 0) fail(group, path, "expected a non-empty list of task names");
      std::vector<std::string> names;
      for (std::size_t k = 0; k < group.size(); ++k) {
        const std::string p = path + "[" + std::to_string(k) + "]";
        const std::string t = text(group[k], p);
        if (job.findTask(t) == nullptr) {
          fail(group[k], p, unknownName("task", t, task_names, "a task listed in tasks"));
        }
        if (!grouped.insert(t).second) fail(group[k], p, "task '" + t + "' is in more than one group");
        names.push_back(t);
      }
      job.groups.push_back(std::move(names));
    }
    for (const auto& t : job.tasks) {
      if (grouped.count(t.name) == 0) fail(groups, "groups", "task '" + t.name + "' is in no group");
    }

    if (const YAML::Node sep = root["separation"]) {
      expectMap(sep, "separation", "a map {protective, minimum} in metres");
      onlyKeys(sep, "separation", {"protective", "minimum"});
      if (sep["protective"]) job.separation_protective = inRange(sep["protective"], "separation.protective", 0.01, 10, "metres");
      if (sep["minimum"]) job.separation_minimum = inRange(sep["minimum"], "separation.minimum", 0, 10, "metres");
      if (job.separation_minimum >= job.separation_protective) {
        fail(sep, "separation", "expected minimum below protective");
      }
    }
    if (const YAML::Node physics = root["physics"]) {
      expectMap(physics, "physics", "a map {integrator: euler|implicit|rk4, timestep: seconds}");
      onlyKeys(physics, "physics", {"integrator", "timestep"});
      if (const YAML::Node i = physics["integrator"]) {
        const std::string name = text(i, "physics.integrator");
        if (name == "euler") job.physics.integrator = Integrator::kEuler;
        else if (name == "implicit") job.physics.integrator = Integrator::kImplicit;
        else if (name == "rk4") job.physics.integrator = Integrator::kRk4;
        else fail(i, "physics.integrator", unknownName("integrator", name, {"euler", "implicit", "rk4"}, "euler, implicit or rk4"));
      }
      // below 0.1 ms an episode takes hours; above 10 ms the finger pads' contacts are unstable
      if (physics["timestep"]) job.physics.timestep = inRange(physics["timestep"], "physics.timestep", 0.0001, 0.01, "seconds");
    }
    if (const YAML::Node costs = root["costs"]) {
      const std::string name = text(costs, "costs");
      if (name == "job") job.costs = CostSource::kJob;
      else if (name == "estimate") job.costs = CostSource::kEstimate;
      else fail(costs, "costs", "expected job (the cost tables) or estimate (planned physics durations)");
    }
    if (const YAML::Node parts = root["parts"]) {
      if (!parts.IsSequence()) fail(parts, "parts", "expected a list of {name, kind, at: [x, y, z], slot}");
      for (std::size_t k = 0; k < parts.size(); ++k) job.parts.push_back(readPart(parts[k], k, job));
    }
    if (const YAML::Node budgets = root["budgets"]) {
      if (!budgets.IsSequence()) fail(budgets, "budgets", "expected a list of {name, limit, usage}");
      for (std::size_t b = 0; b < budgets.size(); ++b) job.budgets.push_back(readBudget(budgets[b], b, job));
    }
    checkGrippers(job);
    return job;
  }

 private:
  std::vector<std::string> workerNames(const Job& job) const {
    std::vector<std::string> names;
    for (const auto& w : job.workers) names.push_back(w.name);
    return names;
  }

  Worker readWorker(const YAML::Node& w, std::size_t i, const Job& job) {
    const std::string path = "workers[" + std::to_string(i) + "]";
    expectMap(w, path, "a map {name, kind}");
    onlyKeys(w, path, {"name", "kind", "mount", "variability", "walk_speed", "model"});
    if (!w["name"]) fail(w, path + ".name", "missing");
    Worker worker;
    worker.source = source(w, path);
    worker.name = name(w["name"], path + ".name");
    if (job.findWorker(worker.name) != nullptr) fail(w["name"], path + ".name", "worker '" + worker.name + "' is listed twice");
    if (!w["kind"]) fail(w, path + ".kind", "missing; expected robot or human");
    const std::string kind = text(w["kind"], path + ".kind");
    if (kind == "robot") worker.kind = WorkerKind::kRobot;
    else if (kind == "human") worker.kind = WorkerKind::kHuman;
    else fail(w["kind"], path + ".kind", "expected robot or human, found '" + kind + "'");
    if (worker.kind == WorkerKind::kHuman) worker.spread = 0.2;
    if (const YAML::Node v = w["variability"]) {
      expectMap(v, path + ".variability", "a map {spread, fatigue, learning}");
      onlyKeys(v, path + ".variability", {"spread", "fatigue", "learning"});
      if (v["spread"]) worker.spread = inRange(v["spread"], path + ".variability.spread", 0, 3, "");
      if (v["fatigue"]) worker.fatigue = inRange(v["fatigue"], path + ".variability.fatigue", 0, 10, "per hour");
      if (v["learning"]) worker.learning = inRange(v["learning"], path + ".variability.learning", 0, 1, "");
    }
    if (w["walk_speed"]) {
      if (worker.kind != WorkerKind::kHuman) fail(w["walk_speed"], path + ".walk_speed", "only a human walks; expected no walk_speed on a robot");
      worker.walk_speed = inRange(w["walk_speed"], path + ".walk_speed", kMinWalkSpeed, kMaxWalkSpeed, "m/s");
    }
    if (const YAML::Node mount = w["mount"]) {
      if (!mount.IsSequence() || mount.size() != 4) fail(mount, path + ".mount", "expected [x, y, z, yaw_degrees]");
      std::array<double, 4> m{};
      for (std::size_t k = 0; k < 3; ++k) {
        m[k] = inRange(mount[k], path + ".mount[" + std::to_string(k) + "]", -10, 10, "metres");
      }
      m[3] = inRange(mount[3], path + ".mount[3]", -360, 360, "degrees");
      worker.mount = m;
    }
    if (const YAML::Node model = w["model"]) {
      if (worker.kind != WorkerKind::kRobot) fail(model, path + ".model", "only a robot has a model; expected no model on a human");
      worker.model = readModel(model, path + ".model", job);
    }
    return worker;
  }

  // a folder or file named relative to the job folder; it must exist
  std::filesystem::path jobPath(const YAML::Node& n, const std::string& path, bool folder) const {
    namespace fs = std::filesystem;
    const std::string written = text(n, path);
    if (written.empty()) fail(n, path, std::string("empty; expected a ") + (folder ? "folder" : "file") + " relative to the job folder");
    const fs::path p = fs::path(file()).parent_path() / written;
    std::error_code ec;
    const bool ok = folder ? fs::is_directory(p, ec) : fs::is_regular_file(p, ec);
    if (!ok) {
      fail(n, path, "'" + written + "' (" + p.lexically_normal().string() + ") is not " + (folder ? "a folder" : "a file") +
                        "; expected a path relative to the job folder");
    }
    return p.lexically_normal();
  }

  void readPackages(const YAML::Node& packages, Job& job) {
    expectMap(packages, "packages", "a map {package name: folder}, the roots of package://NAME/... paths");
    for (const auto& kv : packages) {
      const std::string name = text(kv.first, "packages");
      const std::string path = "packages." + name;
      if (name.empty() || name.find('/') != std::string::npos) fail(kv.first, path, "bad package name '" + name + "'; expected a name without '/'");
      job.packages[name] = jobPath(kv.second, path, true);
    }
  }

  void readScene(const YAML::Node& scene, Job& job) {
    if (!scene.IsSequence() || scene.size() == 0) {
      fail(scene, "scene", "expected a list of MJCF files relative to the job folder (default: the shipped workcell)");
    }
    for (std::size_t k = 0; k < scene.size(); ++k) {
      const std::string path = "scene[" + std::to_string(k) + "]";
      Source at;
      at.line = lineOf(scene[k]);
      at.path = path;
      // "default" is the shipped models/workcell.xml, found where the models are (empty path)
      if (scene[k].IsScalar() && scene[k].Scalar() == "default") job.scene.emplace_back();
      else job.scene.push_back(jobPath(scene[k], path, false));
      job.scene_sources.push_back(at);
    }
  }

  RobotModel readModel(const YAML::Node& n, const std::string& path, const Job& job) {
    (void)job;
    expectMap(n, path, "a map {urdf or mjcf, tool, gripper}");
    onlyKeys(n, path, {"urdf", "mjcf", "tool", "tcp_offset", "tcp_rpy", "base", "gripper", "fingers", "ready"});
    RobotModel m;
    m.source = source(n, path);
    if (n["urdf"] && n["mjcf"]) fail(n["mjcf"], path + ".mjcf", "both urdf and mjcf given; expected one of them");
    if (n["urdf"]) m.urdf = jobPath(n["urdf"], path + ".urdf", false);
    else if (n["mjcf"]) m.mjcf = jobPath(n["mjcf"], path + ".mjcf", false);
    else fail(n, path + ".urdf", "missing; expected urdf: FILE or mjcf: FILE (relative to the job folder)");
    if (!n["tool"]) fail(n, path + ".tool", "missing; expected the flange or hand link the tool centre point sits on");
    m.tool = text(n["tool"], path + ".tool");
    if (n["base"]) m.base = text(n["base"], path + ".base");
    if (n["tcp_offset"]) {
      const Vec3 v = vector(n["tcp_offset"], path + ".tcp_offset", false);
      if (!tcpOffsetFits(v)) fail(n["tcp_offset"], path + ".tcp_offset", "expected [x, y, z] within 1 m of the tool frame");
      m.tcp_offset = v;
    }
    if (n["tcp_rpy"]) {
      const Vec3 v = vector(n["tcp_rpy"], path + ".tcp_rpy", false);
      if (!tcpRpyFits(v)) fail(n["tcp_rpy"], path + ".tcp_rpy", "expected [roll, pitch, yaw] in degrees, each within 360");
      m.tcp_rpy = v;
    }
    if (const YAML::Node ready = n["ready"]) {
      if (!ready.IsSequence() || ready.size() < 4 || ready.size() > 7) {
        fail(ready, path + ".ready", "expected the ready pose as a list of 4 to 7 joint angles in radians, base to tool");
      }
      for (std::size_t k = 0; k < ready.size(); ++k) {
        const double q = number(ready[k], path + ".ready[" + std::to_string(k) + "]");
        if (std::abs(q) > 4 * M_PI) fail(ready[k], path + ".ready[" + std::to_string(k) + "]", "expected an angle in radians, within two turns");
        m.ready.push_back(q);
      }
    }
    if (n["gripper"]) {
      const std::string name = text(n["gripper"], path + ".gripper");
      if (const auto g = gripperNamed(name)) {
        m.gripper = *g;
      } else {
        fail(n["gripper"], path + ".gripper", "expected workcell (the shipped gripper), own (the model's fingers) or none, found '" +
                                                  name + "'");
      }
    }
    if (const YAML::Node fingers = n["fingers"]) {
      if (fingersFit(m.gripper, true) == FingersFit::kNotOwn) {
        fail(fingers, path + ".fingers", "fingers are for gripper: own; expected no fingers with gripper: " +
                                               std::string(toString(m.gripper)));
      }
      if (!fingers.IsSequence() || fingers.size() == 0) fail(fingers, path + ".fingers", "expected a list of the model's finger joints");
      for (std::size_t k = 0; k < fingers.size(); ++k) {
        const std::string p = path + ".fingers[" + std::to_string(k) + "]";
        m.fingers.push_back(text(fingers[k], p));
        if (repeatedFinger(m.fingers)) fail(fingers[k], p, "finger '" + m.fingers.back() + "' is listed twice");
      }
    } else if (fingersFit(m.gripper, false) == FingersFit::kMissing) {
      fail(n, path + ".fingers", "missing; gripper: own drives the model's finger joints, expected fingers: [JOINT, ...]");
    }
    return m;
  }

  // a robot without a gripper cannot be given a task that picks, grasps, releases or places
  void checkGrippers(const Job& job) const {
    for (const auto& w : job.workers) {
      if (!w.model || w.model->gripper != Gripper::kNone) continue;
      for (const auto& t : job.tasks) {
        if (!t.capable(w.name)) continue;
        for (const auto& step : t.primitives) {
          if (std::holds_alternative<MovePrimitive>(step) || std::holds_alternative<HoldPrimitive>(step) ||
              std::holds_alternative<PressPrimitive>(step)) {
            continue;
          }
          const Source& at = sourceOf(step);
          failAt(file(), at, "robot '" + w.name + "' has gripper: none but task '" + t.name + "' gives it a " +
                       std::string(typeName(step)) + " step; expected only move, hold and press steps for it, or a gripper");
        }
      }
    }
  }

  Part readPart(const YAML::Node& p, std::size_t k, const Job& job) {
    const std::string path = "parts[" + std::to_string(k) + "]";
    expectMap(p, path, "a map {name, kind, at, slot}");
    onlyKeys(p, path, {"name", "kind", "at", "slot"});
    for (const char* key : {"name", "kind", "at"}) {
      if (!p[key]) fail(p, path + "." + key, "missing");
    }
    Part part;
    part.source = source(p, path);
    part.name = name(p["name"], path + ".name");
    checkPartName(*this, p["name"], path + ".name", part.name);
    for (const auto& other : job.parts) {
      if (other.name == part.name) {
        fail(p["name"], path + ".name", "part '" + part.name + "' is listed twice (first at line " +
                                            std::to_string(other.source.line) + "); expected unique part names");
      }
    }
    if (job.findWorker(part.name) != nullptr) {
      fail(p["name"], path + ".name", "part '" + part.name + "' has the name of a worker; expected a name of its own");
    }
    part.kind = name(p["kind"], path + ".kind");
    part.at = vector(p["at"], path + ".at", false);
    if (p["slot"]) part.slot = name(p["slot"], path + ".slot");
    return part;
  }

  Task readTask(const YAML::Node& n, std::size_t i, const Job& job) {
    const std::string path = "tasks[" + std::to_string(i) + "]";
    expectMap(n, path, "a map {name, duration, ...}");
    onlyKeys(n, path, {"name", "description", "duration", "cost", "primitives", "skills", "spread"});
    Task task;
    if (!n["name"]) fail(n, path + ".name", "missing");
    task.name = name(n["name"], path + ".name");
    if (job.findTask(task.name) != nullptr) fail(n["name"], path + ".name", "task '" + task.name + "' is listed twice");
    const std::string tpath = "tasks." + task.name;
    task.source = source(n, tpath);
    if (n["description"]) task.description = text(n["description"], tpath + ".description");
    if (n["spread"]) task.spread = inRange(n["spread"], tpath + ".spread", 0, 3, "");
    const YAML::Node duration = n["duration"];
    if (!duration || !duration.IsMap() || duration.size() == 0) {
      fail(duration ? duration : n, tpath + ".duration",
           "expected a map {worker: seconds} naming at least one worker able to do the task");
    }
    const std::vector<std::string> workers = workerNames(job);
    for (const auto& kv : duration) {
      const std::string w = kv.first.Scalar();
      if (job.findWorker(w) == nullptr) fail(kv.first, tpath + ".duration." + w, unknownName("worker", w, workers));
      task.duration[w] = number(kv.second, tpath + ".duration." + w, true);
    }
    if (const YAML::Node cost = n["cost"]) {
      expectMap(cost, tpath + ".cost", "a map {worker: cost}");
      for (const auto& kv : cost) {
        const std::string w = kv.first.Scalar();
        if (job.findWorker(w) == nullptr) fail(kv.first, tpath + ".cost." + w, unknownName("worker", w, workers));
        if (task.duration.count(w) == 0) {
          fail(kv.first, tpath + ".cost." + w, "worker '" + w + "' has no duration for this task, so it cannot do it");
        }
        task.cost[w] = number(kv.second, tpath + ".cost." + w, false);
      }
    }
    for (const auto& [w, d] : task.duration) task.cost.emplace(w, d);
    task.primitives = detail::readPrimitives(*this, n["primitives"], tpath + ".primitives");
    task.skills = detail::readSkills(*this, n["skills"], tpath + ".skills");
    return task;
  }

  Budget readBudget(const YAML::Node& n, std::size_t b, const Job& job) {
    const std::string path = "budgets[" + std::to_string(b) + "]";
    expectMap(n, path, "a map {name, limit, usage}");
    onlyKeys(n, path, {"name", "limit", "usage"});
    Budget budget;
    budget.name = n["name"] ? name(n["name"], path + ".name") : "budget" + std::to_string(b + 1);
    if (!n["limit"]) fail(n, path + ".limit", "missing; expected a non-negative number");
    budget.limit = number(n["limit"], path + ".limit", false);
    const YAML::Node usage = n["usage"];
    if (!usage || !usage.IsMap()) fail(usage ? usage : n, path + ".usage", "expected a map {worker: {task: amount}}");
    for (const auto& wk : usage) {
      const std::string w = wk.first.Scalar();
      const std::string wp = path + ".usage." + w;
      if (job.findWorker(w) == nullptr) fail(wk.first, wp, "budget on unknown worker '" + w + "'");
      expectMap(wk.second, wp, "a map {task: amount}");
      for (const auto& tk : wk.second) {
        const std::string t = tk.first.Scalar();
        const Task* task = job.findTask(t);
        if (task == nullptr) fail(tk.first, wp + "." + t, "budget on unknown task '" + t + "'");
        if (!task->capable(w)) fail(tk.first, wp + "." + t, "worker '" + w + "' cannot do task '" + t + "'");
        budget.usage[{w, t}] = number(tk.second, wp + "." + t, false);
      }
    }
    return budget;
  }
};

}  // namespace

namespace {

// the line of a '{' or '[' still open at line `until` (1-based), or 0: a flow collection left open is
// reported by the parser where it gives up, often lines later
int unclosedFlowLine(const std::string& yaml, int until) {
  std::vector<int> open;
  int line = 1;
  char quote = 0;
  bool comment = false;
  for (char c : yaml) {
    if (c == '\n') {
      if (++line > until) break;
      comment = false;
      continue;
    }
    if (comment) continue;
    if (quote != 0) {
      if (c == quote) quote = 0;
      continue;
    }
    if (c == '"' || c == '\'') quote = c;
    else if (c == '#') comment = true;
    else if (c == '{' || c == '[') open.push_back(line);
    else if ((c == '}' || c == ']') && !open.empty()) open.pop_back();
  }
  return open.empty() ? 0 : open.back();
}

}  // namespace

Job parseJob(const std::string& yaml, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    const int line = e.mark.line + 1;
    if (const int opened = unclosedFlowLine(yaml, line); opened > 0 && opened < line) {
      throw JobError(file + ":" + std::to_string(opened) + ": malformed YAML: a '{' or '[' opened here is not closed (the " +
                     "parser stopped at line " + std::to_string(line) + ": " + e.msg + ")");
    }
    throw JobError(file + ":" + std::to_string(std::max(line, 1)) + ": malformed YAML: " + e.msg);
  }
  Job job;
  try {
    job = Reader(file).read(root);
  } catch (const YAML::Exception& e) {
    // whatever yaml-cpp still objects to is a job error at its line, never an abort
    throw JobError(file + ":" + std::to_string(e.mark.line + 1) + ": (yaml): " + e.msg + "; expected a valid job file");
  }
  job.file = file;
  return job;
}

Job loadJob(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  fs::path file = fs::is_directory(path) ? path / "job.yaml" : path;
  if (!fs::exists(file)) {
    throw JobError(file.string() + ":0: job: the file does not exist; expected a job folder holding job.yaml");
  }
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  Job job = parseJob(ss.str(), file.string());
  job.dir = file.parent_path();
  return job;
}

}  // namespace workcell::job
