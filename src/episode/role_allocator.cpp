#include "workcell/episode/role_allocator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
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
  const job::Job& job = ctx_->job();
  const std::size_t n = job.workers.size();
  task_index_.assign(tasks_.size(), 0);
  cost_rows_.assign(tasks_.size(), nullptr);
  for (std::size_t k = 0; k < tasks_.size(); ++k) {
    const int t = ctx_->taskIndex(tasks_[k]);
    if (t < 0) throw bt::RuntimeError("RoleAllocator '" + name() + "': unknown task '" + tasks_[k] + "'");
    task_index_[k] = static_cast<std::size_t>(t);
    cost_rows_[k] = ctx_->costRow(task_index_[k]);
  }
  if (job.costs == job::CostSource::kEstimate) {
    // a robot's c_ij is the executor's planned duration of the task, asked for at the group's start (in
    // the order of the task's cost entries)
    estimates_.resize(tasks_.size() * n);
    for (std::size_t k = 0; k < tasks_.size(); ++k) {
      double* row = estimates_.data() + k * n;
      std::copy(cost_rows_[k], cost_rows_[k] + n, row);
      for (const auto& [w, unused] : job.tasks[task_index_[k]].cost) {
        const int i = ctx_->workerIndex(w);
        if (i >= 0 && estimated(i)) row[i] = ctx_->executor().estimate(tasks_[k], w);
      }
      cost_rows_[k] = row;
    }
  }
  // a group is a set: neither the problem nor its tie rule may depend on the order the tree lists it in
  by_name_.resize(tasks_.size());
  for (std::size_t k = 0; k < tasks_.size(); ++k) by_name_[k] = k;
  std::stable_sort(by_name_.begin(), by_name_.end(),
                   [&](std::size_t a, std::size_t b) { return tasks_[a] < tasks_[b]; });
  problem_.reset();
  // every worker free: a fresh list, or the last run's with its marked workers reset
  if (availability_.size() != n) {
    availability_.assign(n, alloc::WorkerAvailability{});
  } else {
    for (std::size_t i : marked_) availability_[i] = alloc::WorkerAvailability{};
  }
  marked_.clear();
}

NodeStatus RoleAllocator::fail(const std::string& reason) {
  ctx_->events().add(ctx_->now(), exec::AllocatorFailed{name(), reason});
  resetChildren();
  started_.assign(children_.size(), kNotStarted);
  last_solve_time_ = -1;
  return NodeStatus::kFailure;
}

bool RoleAllocator::allocate() {
  // nothing started or ended and no time passed since the last solve: its result stands, and the
  // problem is not even built
  if (ctx_->now() == last_solve_time_ && ctx_->changes() == last_solve_changes_) return true;
  last_solve_time_ = ctx_->now();
  last_solve_changes_ = ctx_->changes();
  const job::Job& job = ctx_->job();
  // the tasks not started yet, by name
  std::vector<int> pending;
  pending.reserve(tasks_.size());
  for (std::size_t k : by_name_) {
    if (started_[k] == kNotStarted) pending.push_back(static_cast<int>(k));
  }
  const int l = static_cast<int>(pending.size());

  // c_ij and capability over all workers, busy or not (docs/method.md section 4): built again only when
  // the tasks or the budgets left changed since the last solve
  std::vector<double> limits;
  limits.reserve(job.budgets.size());
  for (const auto& b : job.budgets) limits.push_back(std::max(0.0, b.limit - ctx_->consumed(b.name)));
  if (!problem_ || pending != problem_tasks_ || limits != problem_limits_) buildProblem(pending, limits);
  alloc::Problem& problem = *problem_;
  // g_i from each worker's blackboard entry and the executor's observed progress
  updateAvailability();
  const std::vector<alloc::WorkerAvailability>& availability = availability_;

  const auto t0 = std::chrono::steady_clock::now();
  alloc::Solution solution;
  try {
    solution = ctx_->policy().allocate(problem, availability, ctx_->solver());
  } catch (const std::exception& e) {
    ctx_->addFailure(FailureKind::kAllocation, std::string("allocation failed: ") + e.what());
    return false;
  }
  ctx_->solve_time_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (ctx_->policy().solvesMilp()) ++ctx_->solves;
  // the order in which waiting tasks may start: the policy's queue order, else by name
  start_order_.clear();
  for (int j : solution.start_order) start_order_.push_back(static_cast<std::size_t>(pending[j]));
  for (int j = 0; j < l; ++j) {
    const auto k = static_cast<std::size_t>(pending[j]);
    if (std::find(start_order_.begin(), start_order_.end(), k) == start_order_.end()) start_order_.push_back(k);
  }

  exec::Allocated e;
  e.allocator = name();
  if (!solution.uncoverable_tasks.empty()) {
    std::string names, why;
    for (int j : solution.uncoverable_tasks) {
      const std::string& task = tasks_[static_cast<std::size_t>(pending[j])];
      names += (names.empty() ? "'" : ", '") + task + "'";
      why += (why.empty() ? "" : "; ") + std::string("'") + task + "': " + whyNobody(task);
    }
    e.status = "infeasible";
    e.reason = "no worker present can do task " + names;
    ctx_->events().add(ctx_->now(), std::move(e));
    ctx_->addFailure(FailureKind::kAllocation,
                     "allocation infeasible: no worker present in the workcell can do task " + names + " (" + why + ")");
    return false;
  }
  if (solution.status == alloc::SolveStatus::kInfeasible) {
    e.status = "infeasible";
    e.reason = solution.message;
    ctx_->events().add(ctx_->now(), std::move(e));
    ctx_->addFailure(FailureKind::kAllocation, "allocation infeasible: " + solution.message);
    return false;
  }

  applySolution(problem, solution, pending, availability, e);
  ctx_->events().add(ctx_->now(), std::move(e));

  return true;
}

// the workers the solution chose, put into the allocation and recorded in the event with their cost
// terms, so a reader sees why a task waits
void RoleAllocator::applySolution(const alloc::Problem& problem, const alloc::Solution& solution,
                                  const std::vector<int>& pending,
                                  const std::vector<alloc::WorkerAvailability>& availability, exec::Allocated& e) {
  const job::Job& job = ctx_->job();
  const int l = static_cast<int>(pending.size());
  std::vector<exec::Allocated::Pair>& pairs = e.pairs;
  std::vector<std::string>& waiting = e.waiting;
  int& unassigned = e.unassigned;
  for (int j = 0; j < l; ++j) {
    const std::string& task = tasks_[static_cast<std::size_t>(pending[j])];
    const int i = solution.worker_of_task[static_cast<std::size_t>(j)];
    int& assigned = assigned_[static_cast<std::size_t>(pending[j])];
    if (i < 0) {
      if (assigned >= 0) allocation_->erase(task);
      assigned = -1;
      ++unassigned;
      continue;
    }
    const std::string& w = job.workers[i].name;
    if (assigned != i) (*allocation_)[task] = w;
    assigned = i;
    pairs.push_back({task, w, problem.cost(i, j), problem.availabilityCost(i), !availability[i].available});
    if (!availability[i].available) waiting.push_back(task);
  }
  // the availability term of every busy worker (a free worker's is 0)
  for (std::size_t i : marked_) e.availability.emplace_back(job.workers[i].name, problem.availabilityCost(static_cast<int>(i)));
  e.status = solution.status == alloc::SolveStatus::kOptimal ? "optimal" : "partial";
  e.objective = solution.objective;
}

void RoleAllocator::buildProblem(const std::vector<int>& tasks, const std::vector<double>& limits) {
  const int n = static_cast<int>(ctx_->job().workers.size());
  const int l = static_cast<int>(tasks.size());
  alloc::Problem& problem = problem_.emplace(n, l);
  // what a scheduling policy plans with where it is not c_ij: the job's nominal time (a policy that
  // does not read durations gets none)
  const bool durations = ctx_->policy().readsDurations();
  for (int j = 0; j < l; ++j) {
    const auto k = static_cast<std::size_t>(tasks[static_cast<std::size_t>(j)]);
    problem.setTask(j, cost_rows_[k], durations ? ctx_->planningDurationRow(task_index_[k]) : nullptr);
  }
  const auto& budgets = ctx_->job().budgets;
  for (std::size_t b = 0; b < budgets.size(); ++b) {
    alloc::Budget budget;
    budget.name = budgets[b].name;
    budget.limit = limits[b];
    budget.usage.assign(static_cast<std::size_t>(n) * static_cast<std::size_t>(l), 0.0);
    for (int j = 0; j < l; ++j) {
      const auto k = static_cast<std::size_t>(tasks[static_cast<std::size_t>(j)]);
      const double* usage = ctx_->usageRow(b, task_index_[k]);
      for (int i = 0; i < n; ++i) budget.usage[static_cast<std::size_t>(i * l + j)] = usage[i];
    }
    problem.addBudget(std::move(budget));
  }
  problem_tasks_ = tasks;
  problem_limits_ = limits;
}

void RoleAllocator::updateAvailability() {
  // the workers marked busy at the last solve are free again unless still on the board's busy list
  for (std::size_t i : marked_) availability_[i] = alloc::WorkerAvailability{};
  const WorkerBoard& board = ctx_->board();
  marked_ = board.busyWorkers();
  std::sort(marked_.begin(), marked_.end());
  for (std::size_t i : marked_) {
    const std::string& current = board.currentTask(i);
    const exec::TaskProgress p = ctx_->executor().progress(current);
    alloc::WorkerAvailability& a = availability_[i];
    a = {false, p.elapsed, p.expected, 1.0};
    // the cost per second of the task at hand, for a policy that prices the wait ("wait")
    const int t = ctx_->taskIndex(current);
    if (t >= 0 && !estimated(static_cast<int>(i)) && p.expected > 0) {
      if (const double c = ctx_->costRow(static_cast<std::size_t>(t))[i]; !std::isnan(c)) {
        a.cost_per_second = c / p.expected;
      }
    }
  }
}

void RoleAllocator::bindAllocation() {
  // parallel allocators writing one entry share its map, so none erases the others' entries
  for (const auto& out : config().output_ports) {
    std::string_view key;
    if (out.name != "allocation" || !bt::isBlackboardPointer(out.value, &key)) continue;
    if (key == "=") key = "allocation";
    auto existing = config().blackboard->get<Allocation>(key);
    if (existing) {
      allocation_ = existing->entries;
    } else {
      Allocation fresh;
      allocation_ = fresh.entries;
      if (auto r = setOutput("allocation", fresh); !r) throw bt::RuntimeError(r.error());
    }
    for (const auto& t : tasks_) allocation_->erase(t);
    assigned_.assign(tasks_.size(), -1);
    return;
  }
  throw bt::RuntimeError("RoleAllocator '" + name() + "': its allocation port must name a blackboard key");
}

NodeStatus RoleAllocator::tick() {
  if (ctx_ == nullptr) throw bt::LogicError("RoleAllocator '" + name() + "' has no episode to run in");
  if (status() == NodeStatus::kIdle) {
    resolveTasks();
    started_.assign(children_.size(), kNotStarted);
    bindAllocation();
    last_solve_time_ = -1;
    for (const auto& t : tasks_) ctx_->group_of_task[t] = name();
    ctx_->groups().push_back({name(), ctx_->now(), -1});
    ctx_->events().add(ctx_->now(), exec::GroupStarted{name(), tasks_});
  }
  setStatus(NodeStatus::kRunning);

  // 1. poll the running children first: a task that ends at this instant frees its worker before the
  // solve, whatever its place in the group (docs/method.md section 4, availability at an instant)
  for (std::size_t k = 0; k < children_.size(); ++k) {
    if (started_[k] != kStarted) continue;
    if (auto failed = tickChild(k)) return fail(*failed);
  }
  // 2. allocate the tasks not yet started
  bool pending = false;
  for (char s : started_) pending = pending || s == kNotStarted;
  if (pending && !allocate()) return fail(ctx_->failures().back().message);
  // 3. start those whose worker is free, in the allocation's order
  for (std::size_t k : start_order_) {
    if (started_[k] != kNotStarted) continue;
    // a task without a worker, or whose worker is busy, waits and is allocated again next tick
    const int worker = assigned_[k];
    if (worker < 0 || ctx_->isBusy(static_cast<std::size_t>(worker))) continue;
    if (auto failed = tickChild(k)) return fail(*failed);
  }
  std::size_t done = 0;
  for (char s : started_) done += s == kDone ? 1 : 0;
  if (done < children_.size()) return NodeStatus::kRunning;
  for (auto& g : ctx_->groups()) {
    if (g.name == name() && g.end < 0) g.end = ctx_->now();
  }
  ctx_->events().add(ctx_->now(), exec::GroupEnded{name()});
  resetChildren();
  started_.assign(children_.size(), kNotStarted);
  return NodeStatus::kSuccess;
}

std::optional<std::string> RoleAllocator::tickChild(std::size_t k) {
  const NodeStatus s = children_[k]->executeTick();
  switch (s) {
    case NodeStatus::kRunning:
      started_[k] = kStarted;
      return std::nullopt;
    case NodeStatus::kSuccess:
    case NodeStatus::kSkipped:
      started_[k] = kDone;
      return std::nullopt;
    case NodeStatus::kFailure:
      // 3. one failed child fails the allocator
      return "task '" + tasks_[k] + "' failed" + (ctx_->failures().empty() ? "" : ": " + ctx_->firstFailure());
    case NodeStatus::kIdle:
      break;
  }
  throw bt::LogicError("[" + name() + "]: a child returned IDLE");
}

std::string RoleAllocator::whyNobody(const std::string& task) const {
  const job::Job& job = ctx_->job();
  const job::Task* t = job.findTask(task);
  std::string out;
  for (const auto& w : job.workers) {
    std::string why;
    if (t == nullptr || !t->capable(w.name)) {
      why = "not capable";
    } else {
      why = ctx_->executor().cannotDo(task, w.name);
      if (why.empty()) why = "no estimate";
    }
    out += (out.empty() ? "" : ", ") + w.name + ": " + why;
  }
  return out;
}

bool RoleAllocator::estimated(int worker) const { return ctx_->costIsEstimate(static_cast<std::size_t>(worker)); }

void RoleAllocator::halt() {
  started_.assign(children_.size(), kNotStarted);
  last_solve_time_ = -1;
  ControlNode::halt();
}

}  // namespace workcell::episode
