#include "workcell/job/job.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace workcell::job {

std::string_view toString(WorkerKind kind) { return kind == WorkerKind::kRobot ? "robot" : "human"; }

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

// reads one job file, keeping the file name for every message
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& path, const std::string& what) const {
    const int line = at.IsDefined() && at.Mark().line >= 0 ? at.Mark().line + 1 : 0;
    throw JobError(file_ + ":" + std::to_string(line) + ": " + path + ": " + what);
  }

  std::string text(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) fail(n, path, "expected a text value");
    return n.Scalar();
  }

  double number(const YAML::Node& n, const std::string& path, bool positive) const {
    const double v = signedNumber(n, path);
    if (v < 0 || (positive && v == 0)) {
      fail(n, path, std::string("expected a ") + (positive ? "positive" : "non-negative") + " number, found " + n.Scalar());
    }
    return v;
  }

  double signedNumber(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) fail(n, path, "expected a number");
    const std::string& s = n.Scalar();
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(s, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != s.size() || s.empty() || !std::isfinite(v)) fail(n, path, "expected a number, found '" + s + "'");
    return v;
  }

  // checks that a map has only known keys
  void onlyKeys(const YAML::Node& n, const std::string& path, const std::set<std::string>& keys) const {
    for (const auto& kv : n) {
      const std::string k = kv.first.as<std::string>();
      if (keys.count(k) == 0) {
        std::string list;
        for (const auto& key : keys) list += (list.empty() ? "" : ", ") + key;
        fail(kv.first, path.empty() ? k : path + "." + k, "unknown key; expected one of: " + list);
      }
    }
  }

  Job read(const YAML::Node& root) {
    Job job;
    if (!root.IsMap()) fail(root, "(top)", "expected a map with keys job, workers, tasks, groups");
    onlyKeys(root, "", {"job", "description", "workers", "tasks", "groups", "budgets", "parts", "costs", "separation"});
    if (!root["job"]) fail(root, "job", "missing; expected the job's name");
    job.name = text(root["job"], "job");
    if (root["description"]) job.description = text(root["description"], "description");

    // workers
    const YAML::Node workers = root["workers"];
    if (!workers || !workers.IsSequence() || workers.size() == 0) {
      fail(workers ? workers : root, "workers", "expected a list of workers, each {name, kind}");
    }
    for (std::size_t i = 0; i < workers.size(); ++i) {
      const YAML::Node w = workers[i];
      const std::string path = "workers[" + std::to_string(i) + "]";
      if (!w.IsMap()) fail(w, path, "expected a map {name, kind}");
      onlyKeys(w, path, {"name", "kind", "mount", "variability", "walk_speed"});
      if (!w["name"]) fail(w, path + ".name", "missing");
      Worker worker;
      worker.name = text(w["name"], path + ".name");
      if (job.findWorker(worker.name) != nullptr) fail(w["name"], path + ".name", "worker '" + worker.name + "' is listed twice");
      if (!w["kind"]) fail(w, path + ".kind", "missing; expected robot or human");
      const std::string kind = text(w["kind"], path + ".kind");
      if (kind == "robot") worker.kind = WorkerKind::kRobot;
      else if (kind == "human") worker.kind = WorkerKind::kHuman;
      else fail(w["kind"], path + ".kind", "expected robot or human, found '" + kind + "'");
      if (worker.kind == WorkerKind::kHuman) worker.spread = 0.2;
      if (const YAML::Node v = w["variability"]) {
        if (!v.IsMap()) fail(v, path + ".variability", "expected a map {spread, fatigue, learning}");
        onlyKeys(v, path + ".variability", {"spread", "fatigue", "learning"});
        if (v["spread"]) worker.spread = number(v["spread"], path + ".variability.spread", false);
        if (v["fatigue"]) worker.fatigue = number(v["fatigue"], path + ".variability.fatigue", false);
        if (v["learning"]) worker.learning = number(v["learning"], path + ".variability.learning", false);
      }
      if (w["walk_speed"]) worker.walk_speed = number(w["walk_speed"], path + ".walk_speed", true);
      if (const YAML::Node mount = w["mount"]) {
        if (!mount.IsSequence() || mount.size() != 4) fail(mount, path + ".mount", "expected [x, y, z, yaw_degrees]");
        std::array<double, 4> m{};
        for (std::size_t k = 0; k < 4; ++k) m[k] = signedNumber(mount[k], path + ".mount[" + std::to_string(k) + "]");
        worker.mount = m;
      }
      job.workers.push_back(worker);
    }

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
    std::set<std::string> grouped;
    for (std::size_t g = 0; g < groups.size(); ++g) {
      const std::string path = "groups[" + std::to_string(g) + "]";
      const YAML::Node group = groups[g];
      if (!group.IsSequence() || group.size() == 0) fail(group, path, "expected a non-empty list of task names");
      std::vector<std::string> names;
      for (std::size_t k = 0; k < group.size(); ++k) {
        const std::string p = path + "[" + std::to_string(k) + "]";
        const std::string t = text(group[k], p);
        if (job.findTask(t) == nullptr) fail(group[k], p, "unknown task '" + t + "'; it is not in tasks");
        if (!grouped.insert(t).second) fail(group[k], p, "task '" + t + "' is in more than one group");
        names.push_back(t);
      }
      job.groups.push_back(std::move(names));
    }
    for (const auto& t : job.tasks) {
      if (grouped.count(t.name) == 0) fail(groups, "groups", "task '" + t.name + "' is in no group");
    }

    if (const YAML::Node sep = root["separation"]) {
      if (!sep.IsMap()) fail(sep, "separation", "expected a map {protective, minimum} in metres");
      onlyKeys(sep, "separation", {"protective", "minimum"});
      if (sep["protective"]) job.separation_protective = number(sep["protective"], "separation.protective", true);
      if (sep["minimum"]) job.separation_minimum = number(sep["minimum"], "separation.minimum", false);
      if (job.separation_minimum >= job.separation_protective) {
        fail(sep, "separation", "expected minimum below protective");
      }
    }
    if (const YAML::Node costs = root["costs"]) {
      job.costs = text(costs, "costs");
      if (job.costs != "job" && job.costs != "estimate") {
        fail(costs, "costs", "expected job (the cost tables) or estimate (planned physics durations)");
      }
    }
    if (const YAML::Node parts = root["parts"]) {
      if (!parts.IsSequence()) fail(parts, "parts", "expected a list of {name, kind, at: [x, y, z], slot}");
      for (std::size_t k = 0; k < parts.size(); ++k) {
        const std::string path = "parts[" + std::to_string(k) + "]";
        const YAML::Node p = parts[k];
        if (!p.IsMap()) fail(p, path, "expected a map {name, kind, at, slot}");
        onlyKeys(p, path, {"name", "kind", "at", "slot"});
        for (const char* key : {"name", "kind", "at"}) {
          if (!p[key]) fail(p, path + "." + key, "missing");
        }
        Part part;
        part.name = text(p["name"], path + ".name");
        part.kind = text(p["kind"], path + ".kind");
        if (!p["at"].IsSequence() || p["at"].size() != 3) fail(p["at"], path + ".at", "expected [x, y, z]");
        for (std::size_t c = 0; c < 3; ++c) part.at[c] = signedNumber(p["at"][c], path + ".at[" + std::to_string(c) + "]");
        if (p["slot"]) part.slot = text(p["slot"], path + ".slot");
        job.parts.push_back(std::move(part));
      }
    }
    if (const YAML::Node budgets = root["budgets"]) {
      if (!budgets.IsSequence()) fail(budgets, "budgets", "expected a list of {name, limit, usage}");
      for (std::size_t b = 0; b < budgets.size(); ++b) job.budgets.push_back(readBudget(budgets[b], b, job));
    }
    return job;
  }

 private:
  Task readTask(const YAML::Node& n, std::size_t i, const Job& job) {
    const std::string path = "tasks[" + std::to_string(i) + "]";
    if (!n.IsMap()) fail(n, path, "expected a map {name, duration, ...}");
    onlyKeys(n, path, {"name", "description", "duration", "cost", "primitives", "skills", "spread"});
    Task task;
    if (!n["name"]) fail(n, path + ".name", "missing");
    task.name = text(n["name"], path + ".name");
    if (job.findTask(task.name) != nullptr) fail(n["name"], path + ".name", "task '" + task.name + "' is listed twice");
    const std::string tpath = "tasks." + task.name;
    if (n["description"]) task.description = text(n["description"], tpath + ".description");
    if (n["spread"]) task.spread = number(n["spread"], tpath + ".spread", false);
    const YAML::Node duration = n["duration"];
    if (!duration || !duration.IsMap() || duration.size() == 0) {
      fail(duration ? duration : n, tpath + ".duration",
           "expected a map {worker: seconds} naming at least one worker able to do the task");
    }
    for (const auto& kv : duration) {
      const std::string w = kv.first.as<std::string>();
      if (job.findWorker(w) == nullptr) fail(kv.first, tpath + ".duration." + w, "unknown worker '" + w + "'");
      task.duration[w] = number(kv.second, tpath + ".duration." + w, true);
    }
    if (const YAML::Node cost = n["cost"]) {
      if (!cost.IsMap()) fail(cost, tpath + ".cost", "expected a map {worker: cost}");
      for (const auto& kv : cost) {
        const std::string w = kv.first.as<std::string>();
        if (job.findWorker(w) == nullptr) fail(kv.first, tpath + ".cost." + w, "unknown worker '" + w + "'");
        if (task.duration.count(w) == 0) {
          fail(kv.first, tpath + ".cost." + w, "worker '" + w + "' has no duration for this task, so it cannot do it");
        }
        task.cost[w] = number(kv.second, tpath + ".cost." + w, false);
      }
    }
    for (const auto& [w, d] : task.duration) task.cost.emplace(w, d);
    task.primitives = readSteps(n["primitives"], tpath + ".primitives");
    task.skills = readSteps(n["skills"], tpath + ".skills");
    return task;
  }

  // a list of {type, ...}: a robot's primitives or a human's skills, arguments kept as text
  std::vector<Primitive> readSteps(const YAML::Node& list, const std::string& path) {
    std::vector<Primitive> out;
    if (!list) return out;
    if (!list.IsSequence()) fail(list, path, "expected a list of {type, ...}");
    for (std::size_t k = 0; k < list.size(); ++k) {
      const std::string p = path + "[" + std::to_string(k) + "]";
      if (!list[k].IsMap() || !list[k]["type"]) fail(list[k], p, "expected a map with a type");
      Primitive prim;
      prim.type = text(list[k]["type"], p + ".type");
      for (const auto& kv : list[k]) {
        const std::string key = kv.first.as<std::string>();
        if (key == "type") continue;
        if (kv.second.IsScalar()) {
          prim.arguments[key] = kv.second.Scalar();
        } else {
          YAML::Emitter e;
          e << YAML::Flow << kv.second;
          prim.arguments[key] = e.c_str();
        }
      }
      out.push_back(std::move(prim));
    }
    return out;
  }

  Budget readBudget(const YAML::Node& n, std::size_t b, const Job& job) {
    const std::string path = "budgets[" + std::to_string(b) + "]";
    if (!n.IsMap()) fail(n, path, "expected a map {name, limit, usage}");
    onlyKeys(n, path, {"name", "limit", "usage"});
    Budget budget;
    budget.name = n["name"] ? text(n["name"], path + ".name") : "budget" + std::to_string(b + 1);
    if (!n["limit"]) fail(n, path + ".limit", "missing; expected a non-negative number");
    budget.limit = number(n["limit"], path + ".limit", false);
    const YAML::Node usage = n["usage"];
    if (!usage || !usage.IsMap()) fail(usage ? usage : n, path + ".usage", "expected a map {worker: {task: amount}}");
    for (const auto& wk : usage) {
      const std::string w = wk.first.as<std::string>();
      const std::string wp = path + ".usage." + w;
      if (job.findWorker(w) == nullptr) fail(wk.first, wp, "budget on unknown worker '" + w + "'");
      if (!wk.second.IsMap()) fail(wk.second, wp, "expected a map {task: amount}");
      for (const auto& tk : wk.second) {
        const std::string t = tk.first.as<std::string>();
        const Task* task = job.findTask(t);
        if (task == nullptr) fail(tk.first, wp + "." + t, "budget on unknown task '" + t + "'");
        if (!task->capable(w)) fail(tk.first, wp + "." + t, "worker '" + w + "' cannot do task '" + t + "'");
        budget.usage[{w, t}] = number(tk.second, wp + "." + t, false);
      }
    }
    return budget;
  }

  std::string file_;
};

}  // namespace

Job parseJob(const std::string& yaml, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw JobError(file + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  }
  Job job = Reader(file).read(root);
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
