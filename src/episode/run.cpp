#include "workcell/episode/run.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "workcell/alloc/availability_policy.hpp"
#include "workcell/bt/errors.hpp"
#include "workcell/episode/episode.hpp"
#include "workcell/episode/nodes.hpp"
#include "workcell/episode/nominal_executor.hpp"

namespace workcell::episode {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------------
// the registry

exec::ExecutorRegistry& defaultRegistry() {
  static exec::ExecutorRegistry registry = [] {
    exec::ExecutorRegistry r;
    r.add("nominal", [](const exec::ExecutorRequest& q) { return std::make_unique<NominalExecutor>(q.job, q.seed); });
    return r;
  }();
  return registry;
}

// ---------------------------------------------------------------------------------------------------
// trees

namespace {

bt::XmlElement element(std::string tag, std::string id, const std::string& file, int line) {
  bt::XmlElement e;
  e.tag = std::move(tag);
  e.id = std::move(id);
  e.file = file;
  e.line = line;
  return e;
}

// the literal value of an attribute ("" when absent or a blackboard pointer)
std::string literal(const bt::XmlElement& e, std::string_view name) {
  const std::string* v = e.attribute(name);
  if (v == nullptr || bt::isBlackboardPointer(*v)) return "";
  return *v;
}

bool hasPointer(const bt::XmlElement& e, std::string_view name) {
  const std::string* v = e.attribute(name);
  return v != nullptr && bt::isBlackboardPointer(*v);
}

}  // namespace

bt::TreeDocument standardTree(const job::Job& job) {
  const std::string file = job.file.string();
  bt::TreeDocument doc;
  doc.main_tree = "Job";
  doc.files.push_back(file);
  bt::TreeDefinition def;
  def.id = "Job";
  def.file = file;
  def.root = element("Sequence", "Sequence", file, 0);
  def.root.attributes.push_back({"name", job.name});
  for (std::size_t g = 0; g < job.groups.size(); ++g) {
    // each element cites the job file where the task it runs is written
    const job::Task* first = job.findTask(job.groups[g].front());
    bt::XmlElement ra = element("RoleAllocator", "RoleAllocator", file, first ? first->source.line : 0);
    std::string tasks;
    for (const auto& t : job.groups[g]) tasks += (tasks.empty() ? "" : ";") + t;
    ra.attributes.push_back({"name", "group" + std::to_string(g + 1)});
    ra.attributes.push_back({"tasks", tasks});
    for (const auto& t : job.groups[g]) {
      const job::Task* task = job.findTask(t);
      bt::XmlElement pah = element("SubTree", "PAH", file, task ? task->source.line : 0);
      pah.attributes.push_back({"name", t});
      pah.attributes.push_back({"task", t});
      ra.children.push_back(std::move(pah));
    }
    def.root.children.push_back(std::move(ra));
  }
  doc.trees.push_back(std::move(def));
  return doc;
}

bt::TreeDocument jobTree(const job::Job& job) {
  const fs::path file = job.dir / "tree.xml";
  std::error_code ec;
  if (fs::exists(file, ec)) return bt::parseTreeFile(file);
  return standardTree(job);
}

namespace {

// the checks of checkTreeCoversJob; without a job, only those the tree alone can fail
void checkAllocators(const job::Job* job_ptr, const bt::TreeDocument& doc) {
  const bt::TreeDefinition* main = doc.findTree(doc.main_tree);
  if (main == nullptr) return;  // building the tree reports a missing main tree
  // where each task runs: the first RoleAllocator that lists it
  std::map<std::string, const bt::XmlElement*> runs;
  bool unknowable = false;  // a task given through the blackboard cannot be checked before the run
  // depth-first over the main tree with SubTrees expanded, on an explicit stack (a file cannot overflow
  // the call stack); the number of visits is bounded, so SubTrees that fan out cannot make it explode
  constexpr std::size_t kMaxVisits = 1'000'000;
  std::size_t visits = 0;
  std::vector<const bt::XmlElement*> stack{&main->root};
  while (!stack.empty()) {
    const bt::XmlElement* e = stack.back();
    stack.pop_back();
    if (++visits > kMaxVisits) {
      throw bt::ParseError(e->file, e->line, "the tree expands to more than 1000000 nodes");
    }
    if (e->id == "RoleAllocator") {
      std::vector<std::string> tasks;
      if (hasPointer(*e, "tasks")) {
        unknowable = true;
      } else if (const std::string listed = literal(*e, "tasks"); !listed.empty()) {
        for (auto t : bt::splitString(listed, ';')) tasks.emplace_back(t);
        if (tasks.size() != e->children.size()) {
          throw bt::ParseError(e->file, e->line,
                               "RoleAllocator lists " + std::to_string(tasks.size()) + " tasks in its tasks port for " +
                                   std::to_string(e->children.size()) + " children; expected one task per child");
        }
      }
      for (std::size_t k = 0; k < e->children.size(); ++k) {
        const bt::XmlElement& child = e->children[k];
        const std::string own = literal(child, "task");
        if (tasks.size() == e->children.size()) {
          if (!own.empty() && own != tasks[k]) {
            throw bt::ParseError(child.file, child.line,
                                 "this child runs task '" + own + "', but its RoleAllocator lists '" + tasks[k] +
                                     "' in that place");
          }
          continue;
        }
        if (own.empty()) {
          if (hasPointer(child, "task")) {
            unknowable = true;
            continue;
          }
          throw bt::ParseError(child.file, child.line,
                               "a child of a RoleAllocator names no task; give it a task port or the RoleAllocator a "
                               "tasks port");
        }
        tasks.push_back(own);
      }
      if (job_ptr == nullptr) continue;
      const job::Job& job = *job_ptr;
      for (const auto& t : tasks) {
        if (job.findTask(t) == nullptr) {
          throw bt::ParseError(e->file, e->line, "unknown task '" + t + "': the job " + job.name + " has no such task");
        }
        auto [it, fresh] = runs.emplace(t, e);
        if (!fresh) {
          throw bt::ParseError(e->file, e->line,
                               "task '" + t + "' runs twice: it is also under the RoleAllocator at line " +
                                   std::to_string(it->second->line) + "; each task runs under exactly one");
        }
      }
    }
    if (e->isSubTree()) {
      if (const bt::TreeDefinition* sub = doc.findTree(e->id)) stack.push_back(&sub->root);
    }
    for (auto it = e->children.rbegin(); it != e->children.rend(); ++it) stack.push_back(&*it);
  }
  if (unknowable || job_ptr == nullptr) return;
  for (const auto& t : job_ptr->tasks) {
    if (runs.count(t.name) == 0) {
      throw bt::ParseError(main->file, main->line,
                           "the tree never runs task '" + t.name + "' of the job (no RoleAllocator lists it); each task "
                           "runs under exactly one RoleAllocator");
    }
  }
}

}  // namespace

void checkTreeCoversJob(const job::Job& job, const bt::TreeDocument& doc) { checkAllocators(&job, doc); }

void checkRoleAllocators(const bt::TreeDocument& doc) { checkAllocators(nullptr, doc); }

// ---------------------------------------------------------------------------------------------------
// one episode

double defaultTimeLimit(const job::Job& job) {
  double total = 0;
  for (const auto& t : job.tasks) {
    double longest = 0;
    for (const auto& [w, d] : t.duration) longest = std::max(longest, d);
    total += longest;
  }
  return 10 * total + 60;
}

RunResult run(const RunSpec& spec, const exec::ExecutorRegistry& registry) {
  if (spec.job == nullptr) throw std::invalid_argument("run: the spec names no job");
  const job::Job& job = *spec.job;
  const std::string executor_name = registry.resolve(spec.executor, job);
  if (!registry.has(executor_name)) {
    throw std::invalid_argument("--executor: '" + executor_name + "' is not available in this build; expected one of: " +
                                registry.namesText());
  }
  if (spec.recorder && executor_name == "nominal") {
    throw std::invalid_argument("--render: rendering needs the physics executor (a job with a physics workcell)");
  }

  // every input is checked before the first step: the tree, the executor's scene, the recorder
  bt::TreeDocument tree = spec.tree ? *spec.tree : jobTree(job);
  checkTreeCoversJob(job, tree);
  std::unique_ptr<exec::Executor> executor = registry.make(executor_name, {job, spec.seed});
  // the recorder renders the scene of the executor the registry made, whatever wraps it
  std::vector<std::unique_ptr<exec::EpisodeObserver>> observers;
  if (spec.recorder) observers.push_back(registry.makeRecorder(*executor, *spec.recorder));
  if (spec.wrap) executor = spec.wrap(std::move(executor));
  if (!executor) throw std::invalid_argument("run: the spec's wrap returned no executor");
  exec::Executor& ex = *executor;

  Episode episode(job, tree, spec, std::move(executor));
  std::vector<exec::EpisodeObserver*> all = spec.observers;
  for (auto& o : observers) all.push_back(o.get());
  for (auto* o : all) o->onStart(ex);
  episode.run();
  // last started, first ended: an observer of the caller's sees the whole of the recorder's work
  std::vector<std::string> notes;
  for (auto it = all.rbegin(); it != all.rend(); ++it) {
    for (auto& line : (*it)->onEnd(ex)) notes.push_back(std::move(line));
  }
  RunResult result = episode.result();
  result.notes = std::move(notes);
  return result;
}

}  // namespace workcell::episode
