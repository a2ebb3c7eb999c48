#include "workcell/episode/role_allocator.hpp"

#include <chrono>
#include <cstdio>

#include "workcell/bt/decorators/subtree_node.hpp"
#include "workcell/bt/errors.hpp"
#include "workcell/episode/allocation.hpp"

namespace workcell::episode {

using bt::NodeStatus;

namespace {
constexpr char kNotStarted = 0, kStarted = 1, kDone = 2;
}

RoleAllocator::RoleAllocator(std::string name, bt::NodeConfig config, EpisodeContext* context)
    : ControlNode(std::move(name), std::move(config)), ctx_(context) {}

bt::PortsList RoleAllocator::providedPorts() {
  return {bt::InputPort<std::vector<std::string>>("tasks", "",
                                                  "the task of each child in order; empty: each child's task port"),
          bt::OutputPort<Allocation>("allocation", "{@allocation}", "task -> worker, read by the AgentHandlers")};
}

void RoleAllocator::resolveTasks() {
  auto listed = getInput<std::vector<std::string>>("tasks");
  if (!listed) throw bt::RuntimeError(listed.error());
  tasks_ = *listed;
  if (tasks_.empty()) {
    // the task of a PAH child is the literal given to its task port
    for (const bt::TreeNode* child : children_) {
      const auto* sub = dynamic_cast<const bt::SubTreeNode*>(child);
      const bt::PortRemap* task = nullptr;
      if (sub != nullptr) {
        for (const auto& r : sub->remapping()) {
          if (r.name == "task" && !bt::isBlackboardPointer(r.value)) task = &r;
        }
      }
      if (task == nullptr) {
        throw bt::RuntimeError(config().file + ":" + std::to_string(config().line) + ": RoleAllocator '" + name() +
                               "': child '" + child->name() + "' names no task; give the RoleAllocator a tasks port");
      }
      tasks_.push_back(task->value);
    }
  }
  if (tasks_.size() != children_.size()) {
    throw bt::RuntimeError(config().file + ":" + std::to_string(config().line) + ": RoleAllocator '" + name() +
                           "' lists " + std::to_string(tasks_.size()) + " tasks for " +
                           std::to_string(children_.size()) + " children");
  }
}

NodeStatus RoleAllocator::fail(const std::string& reason) {
  if (ctx_->failure.empty()) ctx_->failure = reason;
  auto& e = ctx_->events().add(ctx_->now(), "allocator_fail");
  e["allocator"] = name();
  e["reason"] = reason;
  resetChildren();
  started_.assign(children_.size(), kNotStarted);
  last_key_.clear();
  return NodeStatus::kFailure;
}

bool RoleAllocator::allocate() {
  const job::Job& job = ctx_->job();
  std::vector<int> pending;
  for (std::size_t k = 0; k < tasks_.size(); ++k) {
    if (started_[k] == kNotStarted) pending.push_back(static_cast<int>(k));
  }
  const int n = static_cast<int>(job.workers.size());
  const int l = static_cast<int>(pending.size());

  // c_ij and capability over all workers, busy or not (METHOD.md section 3)
  alloc::Problem problem(n, l);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < l; ++j) {
      const job::Task* task = job.findTask(tasks_[static_cast<std::size_t>(pending[j])]);
      const std::string& w = job.workers[i].name;
      if (task != nullptr && task->capable(w)) problem.setCost(i, j, task->cost.at(w));
      else problem.setCapable(i, j, false);
    }
  }
  // g_i from each worker's blackboard entry and the executor's observed progress
  std::vector<alloc::WorkerAvailability> availability(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const std::string& w = job.workers[i].name;
    if (ctx_->isBusy(w)) {
      const TaskProgress p = ctx_->executor().progress(ctx_->currentTask(w));
      availability[i] = {false, p.elapsed, p.expected};
    }
  }
  ctx_->policy().apply(problem, availability);
  for (const auto& b : job.budgets) {
    alloc::Budget budget;
    budget.name = b.name;
    budget.limit = std::max(0.0, b.limit - ctx_->consumed(b.name));
    budget.usage.assign(static_cast<std::size_t>(n * l), 0.0);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < l; ++j) {
        auto it = b.usage.find({job.workers[i].name, tasks_[static_cast<std::size_t>(pending[j])]});
        if (it != b.usage.end()) budget.usage[static_cast<std::size_t>(i * l + j)] = it->second;
      }
    }
    problem.addBudget(std::move(budget));
  }

  // the same inputs give the same allocation: skip the solve
  std::string key;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g|", ctx_->now());
  key += buf;
  for (int j : pending) key += tasks_[static_cast<std::size_t>(j)] + ";";
  for (int i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof buf, "%.9g,", problem.availabilityCost(i));
    key += buf;
  }
  for (const auto& b : problem.budgets()) {
    std::snprintf(buf, sizeof buf, "%.9g,", b.limit);
    key += buf;
  }
  if (key == last_key_) return true;
  last_key_ = key;

  const auto t0 = std::chrono::steady_clock::now();
  alloc::Solution solution;
  try {
    solution = alloc::solveWith(ctx_->solver(), problem);
  } catch (const std::exception& e) {
    ctx_->failure = std::string("allocation failed: ") + e.what();
    return false;
  }
  ctx_->solve_time_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ++ctx_->solves;

  auto& e = ctx_->events().add(ctx_->now(), "allocate");
  e["allocator"] = name();
  if (!solution.uncoverable_tasks.empty()) {
    std::string names;
    for (int j : solution.uncoverable_tasks) {
      names += (names.empty() ? "'" : ", '") + tasks_[static_cast<std::size_t>(pending[j])] + "'";
    }
    e["status"] = "infeasible";
    e["reason"] = "no worker present can do task " + names;
    ctx_->failure = "allocation infeasible: no worker present in the workcell can do task " + names;
    return false;
  }
  if (solution.status == alloc::SolveStatus::kInfeasible) {
    e["status"] = "infeasible";
    e["reason"] = solution.message;
    ctx_->failure = "allocation infeasible: " + solution.message;
    return false;
  }

  // record the choice with its cost terms, so a reader sees why a task waits
  auto pairs = nlohmann::ordered_json::array();
  auto waiting = nlohmann::ordered_json::array();
  for (int j = 0; j < l; ++j) {
    const std::string& task = tasks_[static_cast<std::size_t>(pending[j])];
    const int i = solution.worker_of_task[static_cast<std::size_t>(j)];
    if (i < 0) {
      allocation_.worker_of.erase(task);
      waiting.push_back(task);
      continue;
    }
    const std::string& w = job.workers[i].name;
    allocation_.worker_of[task] = w;
    nlohmann::ordered_json pair;
    pair["task"] = task;
    pair["worker"] = w;
    pair["c"] = problem.cost(i, j);
    pair["g"] = problem.availabilityCost(i);
    pair["busy"] = !availability[i].available;
    pairs.push_back(pair);
    if (!availability[i].available) waiting.push_back(task);
  }
  auto terms = nlohmann::ordered_json::object();
  for (int i = 0; i < n; ++i) terms[job.workers[i].name] = problem.availabilityCost(i);
  e["status"] = solution.status == alloc::SolveStatus::kOptimal ? "optimal" : "partial";
  e["pairs"] = pairs;
  e["waiting"] = waiting;
  e["availability"] = terms;
  e["objective"] = solution.objective;

  // merge into the shared allocation, so parallel allocators do not erase each other's entries
  Allocation merged;
  for (const auto& out : config().output_ports) {
    std::string_view bb_key;
    if (out.name == "allocation" && bt::isBlackboardPointer(out.value, &bb_key)) {
      merged = config().blackboard->get<Allocation>(bb_key == "=" ? std::string_view("allocation") : bb_key)
                   .value_or(Allocation{});
    }
  }
  for (const auto& t : tasks_) merged.worker_of.erase(t);
  for (const auto& [t, w] : allocation_.worker_of) merged.worker_of[t] = w;
  if (auto r = setOutput("allocation", merged); !r) throw bt::RuntimeError(r.error());
  return true;
}

NodeStatus RoleAllocator::tick() {
  if (ctx_ == nullptr) throw bt::LogicError("RoleAllocator '" + name() + "' has no episode to run in");
  if (status() == NodeStatus::kIdle) {
    resolveTasks();
    started_.assign(children_.size(), kNotStarted);
    allocation_ = {};
    last_key_.clear();
    for (const auto& t : tasks_) ctx_->group_of_task[t] = name();
    ctx_->groups().push_back({name(), ctx_->now(), -1});
    auto& e = ctx_->events().add(ctx_->now(), "group_start");
    e["allocator"] = name();
    e["tasks"] = tasks_;
  }
  setStatus(NodeStatus::kRunning);

  // 1. allocate the tasks not yet started
  bool pending = false;
  for (char s : started_) pending = pending || s == kNotStarted;
  if (pending && !allocate()) return fail(ctx_->failure);

  // 2. start children whose worker is free, poll the running ones
  std::size_t done = 0;
  for (std::size_t k = 0; k < children_.size(); ++k) {
    if (started_[k] == kDone) {
      ++done;
      continue;
    }
    if (started_[k] == kNotStarted) {
      const std::string& w = allocation_.workerOf(tasks_[k]);
      if (w.empty() || ctx_->isBusy(w)) continue;  // waits, and is allocated again next tick
    }
    const NodeStatus s = children_[k]->executeTick();
    switch (s) {
      case NodeStatus::kRunning:
        started_[k] = kStarted;
        break;
      case NodeStatus::kSuccess:
      case NodeStatus::kSkipped:
        started_[k] = kDone;
        ++done;
        break;
      case NodeStatus::kFailure:
        // 3. one failed child fails the allocator
        return fail("task '" + tasks_[k] + "' failed" + (ctx_->failure.empty() ? "" : ": " + ctx_->failure));
      case NodeStatus::kIdle:
        throw bt::LogicError("[" + name() + "]: a child returned IDLE");
    }
  }
  if (done < children_.size()) return NodeStatus::kRunning;
  for (auto& g : ctx_->groups()) {
    if (g.name == name() && g.end < 0) g.end = ctx_->now();
  }
  auto& e = ctx_->events().add(ctx_->now(), "group_end");
  e["allocator"] = name();
  resetChildren();
  started_.assign(children_.size(), kNotStarted);
  return NodeStatus::kSuccess;
}

void RoleAllocator::halt() {
  started_.assign(children_.size(), kNotStarted);
  last_key_.clear();
  ControlNode::halt();
}

}  // namespace workcell::episode
