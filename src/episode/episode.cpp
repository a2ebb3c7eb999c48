#include "workcell/episode/episode.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <random>

#include "workcell/bt/decorators/subtree_node.hpp"
#include "workcell/bt/errors.hpp"
#include "workcell/bt/factory.hpp"
#include "workcell/episode/nodes.hpp"
#include "workcell/episode/nominal_executor.hpp"
#include "workcell/episode/run.hpp"

namespace workcell::episode {

namespace fs = std::filesystem;

std::string solverName(alloc::SolverChoice choice) {
  switch (choice) {
    case alloc::SolverChoice::kAuto: return "auto";
    case alloc::SolverChoice::kGlpk: return "glpk";
    case alloc::SolverChoice::kLsap: return "lsap";
  }
  return "auto";
}

namespace {

// builds the tree with the workcell nodes bound to ctx, then checks the tasks the PAH subtrees name
bt::Tree buildTree(const job::Job& job, const bt::TreeDocument& doc, EpisodeContext* ctx) {
  bt::Factory factory;
  registerWorkcellNodes(factory, ctx, &job);
  bt::Tree tree = factory.createTree(doc);
  for (const auto& subtree : tree.subtrees()) {
    for (const auto& node : subtree->nodes) {
      const auto* sub = dynamic_cast<const bt::SubTreeNode*>(node.get());
      if (sub == nullptr) continue;
      for (const auto& r : sub->remapping()) {
        if (r.name == "task" && !bt::isBlackboardPointer(r.value) && job.findTask(r.value) == nullptr) {
          throw bt::ParseError(sub->config().file, sub->config().line,
                               "unknown task '" + r.value + "': the job " + job.name + " has no such task (" +
                                   job.file.string() + ")");
        }
      }
    }
  }
  return tree;
}

}  // namespace

void checkJobTree(const job::Job& job, const bt::TreeDocument& tree) { (void)buildTree(job, tree, nullptr); }

// what an episode keeps of its spec
struct Settings {
  alloc::PolicyChoice policy;
  alloc::SolverChoice solver;
  std::uint64_t seed;
  double time_limit;  // resolved: never 0
  std::function<void(double)> on_advance;
  const std::atomic<bool>* cancel;
};

// what one episode owns, in the order it must be built and destroyed
struct Episode::State {
  State(const job::Job& j, const bt::TreeDocument& doc, const RunSpec& spec, std::unique_ptr<exec::Executor> e)
      : job(j),
        options{spec.policy, spec.solver, spec.seed, spec.time_limit > 0 ? spec.time_limit : defaultTimeLimit(j),
                spec.on_advance, spec.cancel},
        owned_executor(e ? std::move(e) : makeNominal(j, spec)),
        executor(*owned_executor),
        ctx(j, executor, options.policy.policy(), options.solver),
        tree(buildTree(j, doc, &ctx)) {
    tree.setClock(&executor.clock());
    ctx.board().attach(tree.rootBlackboard());
  }
  static std::unique_ptr<exec::Executor> makeNominal(const job::Job& j, const RunSpec& spec) {
    if (spec.executor != "nominal" && spec.executor != "auto") {
      throw std::invalid_argument("executor '" + spec.executor + "' must be passed in");
    }
    return std::make_unique<NominalExecutor>(j, spec.seed);
  }
  const job::Job& job;
  Settings options;
  std::unique_ptr<exec::Executor> owned_executor;
  exec::Executor& executor;
  EpisodeContext ctx;
  bt::Tree tree;
  bt::NodeStatus status = bt::NodeStatus::kIdle;
};

Episode::Episode(const job::Job& job, const bt::TreeDocument& doc, const RunSpec& spec,
                 std::unique_ptr<exec::Executor> executor)
    : state_(std::make_unique<State>(job, doc, spec, std::move(executor))) {}
Episode::~Episode() = default;

void Episode::run() {
  const job::Job& job = state_->job;
  const Settings& options = state_->options;
  exec::Executor& executor = state_->executor;
  EpisodeContext& ctx = state_->ctx;
  bt::Tree& tree = state_->tree;
  {
    ctx.events().add(0, exec::EpisodeStarted{job.name, options.policy.name(), std::string(executor.name()),
                                             solverName(options.solver), options.seed});
  }

  // tick, then tick again at the same time while the tick changed something (a worker freed, a task
  // started); otherwise jump to the next event
  bt::NodeStatus status = bt::NodeStatus::kRunning;
  int ticks_at_this_time = 0;
  while (true) {
    const std::uint64_t before = ctx.changes();
    try {
      status = tree.tickOnce();
    } catch (const bt::RuntimeError& e) {
      ctx.addFailure(FailureKind::kTree, std::string("the tree failed: ") + e.what());
      status = bt::NodeStatus::kFailure;
    }
    if (status != bt::NodeStatus::kRunning) break;
    if (ctx.changes() != before && ++ticks_at_this_time < 10000) continue;
    ticks_at_this_time = 0;
    const double next = std::min(executor.nextEventTime(), tree.nextWakeUp());
    if (next == bt::kNever) {
      ctx.addFailure(FailureKind::kStall, "the episode stalled: nothing is running and no waiting task can start");
      tree.haltTree();
      status = bt::NodeStatus::kFailure;
      break;
    }
    if (options.cancel != nullptr && options.cancel->load()) {
      tree.haltTree();
      throw Interrupted();
    }
    if (next > options.time_limit) {
      // the last stretch up to the limit is simulated, so the log shows what happened until then
      executor.advanceTo(options.time_limit);
      executor.takeEvents(ctx.events());
      char text[96];
      std::snprintf(text, sizeof text, "the time limit of %.1f s of simulated time was reached", options.time_limit);
      // recorded before the halt, so it comes before the halted tasks it causes
      ctx.addFailure(FailureKind::kTimeLimit, text);
      tree.haltTree();
      status = bt::NodeStatus::kFailure;
      break;
    }
    executor.advanceTo(next);
    executor.takeEvents(ctx.events());
    if (options.on_advance) options.on_advance(executor.clock().now());
    if (const std::string fault = executor.fault(); !fault.empty()) {
      // the executor cannot go on (its physics is no longer physics): the episode fails with its reason
      ctx.addFailure(FailureKind::kExecutor, fault);
      tree.haltTree();
      status = bt::NodeStatus::kFailure;
      break;
    }
  }
  state_->status = status;
}

exec::Executor& Episode::executor() { return state_->executor; }

RunResult Episode::result() {
  const job::Job& job = state_->job;
  const Settings& options = state_->options;
  exec::Executor& executor = state_->executor;
  EpisodeContext& ctx = state_->ctx;
  bt::Tree& tree = state_->tree;
  if (tree.rootNode()->status() == bt::NodeStatus::kRunning) tree.haltTree();

  RunResult r;
  r.job = job.name;
  r.policy = options.policy.name();
  r.executor = std::string(executor.name());
  r.solver = solverName(options.solver);
  r.seed = options.seed;
  r.success = state_->status == bt::NodeStatus::kSuccess;
  if (!r.success && ctx.failures().empty()) ctx.addFailure(FailureKind::kTree, "the tree returned FAILURE");
  for (const auto& t : ctx.records()) r.makespan = std::max(r.makespan, t.end);
  r.makespan = std::max(r.makespan, r.success ? 0.0 : ctx.now());
  {
    ctx.events().add(ctx.now(), exec::EpisodeEnded{r.success, r.makespan, r.success ? std::string() : ctx.firstFailure()});
  }
  r.failures = ctx.failures();
  r.tasks = ctx.records();
  // each worker's busy time, its tasks summed in record order, in one pass over the records
  std::vector<double> busy(job.workers.size(), 0.0);
  for (const auto& t : r.tasks) {
    if (const int i = ctx.workerIndex(t.worker); i >= 0) busy[static_cast<std::size_t>(i)] += t.end - t.start;
  }
  for (std::size_t i = 0; i < job.workers.size(); ++i) {
    const auto& w = job.workers[i];
    r.workers.push_back({w.name, w.kind, busy[i], std::max(0.0, r.makespan - busy[i])});
  }
  r.groups = ctx.groups();
  for (auto& g : r.groups) {
    if (g.end < 0) g.end = ctx.now();
  }
  r.solves = ctx.solves;
  r.solve_time_ms = ctx.solve_time_ms;
  r.figures = executor.figures();
  r.events = std::move(ctx.events());
  return r;
}

}  // namespace workcell::episode
