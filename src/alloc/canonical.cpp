#include "canonical.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace workcell::alloc::detail {

namespace {

constexpr double kRelativeTolerance = 1e-9;
// bound on negative-cycle cancellations when repairing a suboptimal input; each one lowers the cost
constexpr int kMaxCancellations = 10000;

std::string joinInts(const std::vector<int>& values) {
  std::string out;
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (k > 0) out += ", ";
    out += std::to_string(values[k]);
  }
  return out;
}

// Kuhn's augmenting path step for maxMatchingSize
bool augmentFrom(int i, const Problem& problem, std::vector<int>& workerOfTask, std::vector<int>& seen, int stamp) {
  for (int j = 0; j < problem.tasks(); ++j) {
    if (!problem.capable(i, j) || seen[static_cast<std::size_t>(j)] == stamp) continue;
    seen[static_cast<std::size_t>(j)] = stamp;
    const int other = workerOfTask[static_cast<std::size_t>(j)];
    if (other < 0 || augmentFrom(other, problem, workerOfTask, seen, stamp)) {
      workerOfTask[static_cast<std::size_t>(j)] = i;
      return true;
    }
  }
  return false;
}

/// The Canonicaliser's arrays, kept per thread between calls so that a call allocates nothing once
/// the sizes have been met (each is assigned or cleared before use).
struct Buffers {
  std::vector<int> tow, tightStart, tightTasks, workersStart, tightWorkers, fill, parent, seen, queue;
  std::vector<double> pi;
  std::vector<unsigned char> tightSource, tightSink;
  std::vector<std::pair<int, int>> arcs;
};

Buffers& buffers() {
  thread_local Buffers b;
  return b;
}

/// The residual graph of an assignment in S -> worker -> task -> T, with the lexicographic repair on top.
///
/// Nodes: S = 0, worker i = 1 + i, task j = 1 + N + j, T = 1 + N + L. Every arc has capacity 1, so
/// the residual graph is fully given by the current assignment.
class Canonicaliser {
 public:
  Canonicaliser(const Problem& problem, std::vector<int>& workerOfTask)
      : n_(problem.workers()),
        l_(problem.tasks()),
        source_(0),
        sink_(1 + n_ + l_),
        nodes_(2 + n_ + l_),
        wot_(workerOfTask),
        cost_(problem.costData()),
        capable_(problem.capableData()),
        g_(problem.availabilityData()) {
    exchangeBuffers();
    // max(1, max c_ij + g_i over capable pairs); costs are >= 0, and max(c) + g = max(c + g) since
    // rounding is monotone, so each worker's row is one branch-free max
    double largest = 1.0;
    for (int i = 0; i < n_; ++i) {
      const std::size_t from = pair(i, 0);
      double top = -1;
      for (std::size_t k = from; k < from + static_cast<std::size_t>(l_); ++k) {
        top = std::max(top, capable_[k] != 0 ? cost_[k] : -1.0);
      }
      if (top >= 0) largest = std::max(largest, top + g_[static_cast<std::size_t>(i)]);
    }
    tol_ = kRelativeTolerance * largest;
    tow_.assign(static_cast<std::size_t>(n_), -1);
    for (int j = 0; j < l_; ++j) {
      const int i = wot_[static_cast<std::size_t>(j)];
      if (i >= 0) tow_[static_cast<std::size_t>(i)] = j;
    }
  }

  ~Canonicaliser() { exchangeBuffers(); }
  Canonicaliser(const Canonicaliser&) = delete;
  Canonicaliser& operator=(const Canonicaliser&) = delete;

  void run(const Potentials* hint) {
    // the hint's tight graph is built in the pass that checks it is feasible
    if (!(hint != nullptr && loadHint(*hint) && buildTightGraph(true))) {
      if (!computePotentials()) return;  // could not certify optimality: leave the assignment as it is
      buildTightGraph(false);
    }
    for (int j = 0; j < l_; ++j) improveTask(j);
  }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  // takes the thread's buffers on construction and gives them back on destruction
  void exchangeBuffers() {
    Buffers& b = buffers();
    tow_.swap(b.tow);
    tightStart_.swap(b.tightStart);
    tightTasks_.swap(b.tightTasks);
    workersStart_.swap(b.workersStart);
    tightWorkers_.swap(b.tightWorkers);
    fill_.swap(b.fill);
    parent_.swap(b.parent);
    seen_.swap(b.seen);
    queue_.swap(b.queue);
    pi_.swap(b.pi);
    tightSource_.swap(b.tightSource);
    tightSink_.swap(b.tightSink);
    arcs_.swap(b.arcs);
  }

  std::size_t pair(int i, int j) const {
    return static_cast<std::size_t>(i) * static_cast<std::size_t>(l_) + static_cast<std::size_t>(j);
  }
  // c_ij + g_i, +inf when incapable
  double w(int i, int j) const {
    const std::size_t k = pair(i, j);
    return capable_[k] != 0 ? cost_[k] + g_[static_cast<std::size_t>(i)] : kInf;
  }
  int workerNode(int i) const { return 1 + i; }
  int taskNode(int j) const { return 1 + n_ + j; }
  bool isWorkerNode(int v) const { return v >= 1 && v <= n_; }
  bool isTaskNode(int v) const { return v > n_ && v <= n_ + l_; }

  // calls f(from, to, cost) for every arc of the current residual graph
  template <typename F>
  void forEachArc(F&& f) const {
    for (int i = 0; i < n_; ++i) {
      if (tow_[static_cast<std::size_t>(i)] < 0) {
        f(source_, workerNode(i), 0.0);
      } else {
        f(workerNode(i), source_, 0.0);
      }
      for (int j = 0; j < l_; ++j) {
        const double c = w(i, j);
        if (c == kInf) continue;
        if (tow_[static_cast<std::size_t>(i)] == j) {
          f(taskNode(j), workerNode(i), -c);
        } else {
          f(workerNode(i), taskNode(j), c);
        }
      }
    }
    for (int j = 0; j < l_; ++j) {
      if (wot_[static_cast<std::size_t>(j)] < 0) {
        f(taskNode(j), sink_, 0.0);
      } else {
        f(sink_, taskNode(j), 0.0);
      }
    }
  }

  bool loadHint(const Potentials& hint) {
    if (hint.worker.size() != static_cast<std::size_t>(n_) || hint.task.size() != static_cast<std::size_t>(l_)) {
      return false;
    }
    pi_.assign(static_cast<std::size_t>(nodes_), 0.0);
    pi_[static_cast<std::size_t>(source_)] = hint.source;
    pi_[static_cast<std::size_t>(sink_)] = hint.sink;
    for (int i = 0; i < n_; ++i) pi_[static_cast<std::size_t>(workerNode(i))] = hint.worker[static_cast<std::size_t>(i)];
    for (int j = 0; j < l_; ++j) pi_[static_cast<std::size_t>(taskNode(j))] = hint.task[static_cast<std::size_t>(j)];
    return true;
  }

  // Bellman-Ford from a virtual source at distance 0 to every node; a residual negative cycle
  // (input not quite optimal) is cancelled and the pass restarted
  bool computePotentials() {
    const auto count = static_cast<std::size_t>(nodes_);
    std::vector<int> parent(count);
    for (int cancellations = 0; cancellations <= kMaxCancellations; ++cancellations) {
      pi_.assign(count, 0.0);
      std::fill(parent.begin(), parent.end(), -1);
      int lastRelaxed = -1;
      for (int round = 0; round < nodes_; ++round) {
        lastRelaxed = -1;
        forEachArc([&](int u, int v, double c) {
          const double d = pi_[static_cast<std::size_t>(u)] + c;
          if (d < pi_[static_cast<std::size_t>(v)] - tol_) {
            pi_[static_cast<std::size_t>(v)] = d;
            parent[static_cast<std::size_t>(v)] = u;
            lastRelaxed = v;
          }
        });
        if (lastRelaxed < 0) return true;
      }
      if (!cancelCycle(parent, lastRelaxed)) return false;
    }
    return false;
  }

  // walks back from a node relaxed in the last Bellman-Ford round into the parent cycle and flips it
  bool cancelCycle(const std::vector<int>& parent, int start) {
    int v = start;
    for (int k = 0; k < nodes_; ++k) {
      v = parent[static_cast<std::size_t>(v)];
      if (v < 0) return false;
    }
    arcs_.clear();
    int x = v;
    do {
      const int u = parent[static_cast<std::size_t>(x)];
      if (u < 0) return false;
      arcs_.emplace_back(u, x);
      x = u;
    } while (x != v && arcs_.size() <= static_cast<std::size_t>(nodes_));
    if (x != v) return false;
    applyArcs();
    return true;
  }

  // flips the arcs of a residual cycle in arcs_: unassign first, then assign
  void applyArcs() {
    for (const auto& [u, v] : arcs_) {
      if (isTaskNode(u) && isWorkerNode(v)) {
        wot_[static_cast<std::size_t>(u - 1 - n_)] = -1;
        tow_[static_cast<std::size_t>(v - 1)] = -1;
      }
    }
    for (const auto& [u, v] : arcs_) {
      if (isWorkerNode(u) && isTaskNode(v)) {
        wot_[static_cast<std::size_t>(v - 1 - n_)] = u - 1;
        tow_[static_cast<std::size_t>(u - 1)] = v - 1 - n_;
      }
    }
  }

  bool tight(double reduced) const { return std::abs(reduced) <= tol_; }

  // whether pair (i, j) is tight: capable, reduced cost within tol
  bool tightPair(int i, int j) const {
    const double c = w(i, j);
    return c != kInf && tight(c + pi_[static_cast<std::size_t>(workerNode(i))] - pi_[static_cast<std::size_t>(taskNode(j))]);
  }

  // The tight edges, which do not change when tight cycles are flipped, so they are found once: per
  // worker its tight tasks, per task its tight workers (ascending). With check, false as soon as a
  // residual arc's reduced cost is below -tol (the potentials are then no certificate).
  bool buildTightGraph(bool check) {
    const double piS = pi_[static_cast<std::size_t>(source_)];
    const double piT = pi_[static_cast<std::size_t>(sink_)];
    tightSource_.assign(static_cast<std::size_t>(n_), 0);
    tightSink_.assign(static_cast<std::size_t>(l_), 0);
    tightStart_.assign(static_cast<std::size_t>(n_) + 1, 0);
    tightTasks_.clear();
    workersStart_.assign(static_cast<std::size_t>(l_) + 1, 0);
    for (int i = 0; i < n_; ++i) {
      const int own = tow_[static_cast<std::size_t>(i)];
      const double piW = pi_[static_cast<std::size_t>(workerNode(i))];
      // S -> a free worker, a matched worker -> S, both of cost 0
      const double sourceArc = own < 0 ? piS - piW : piW - piS;
      if (check && sourceArc < -tol_) return false;
      tightSource_[static_cast<std::size_t>(i)] = tight(piS - piW) ? 1 : 0;
      for (int j = 0; j < l_; ++j) {
        const double c = w(i, j);
        if (c == kInf) continue;
        const double reduced = c + piW - pi_[static_cast<std::size_t>(taskNode(j))];
        // the matched pair's residual arc runs backwards, with the reduced cost negated
        if (check && (own == j ? -reduced : reduced) < -tol_) return false;
        if (tight(reduced)) {
          tightTasks_.push_back(j);
          ++workersStart_[static_cast<std::size_t>(j) + 1];
        }
      }
      tightStart_[static_cast<std::size_t>(i) + 1] = static_cast<int>(tightTasks_.size());
    }
    for (int j = 0; j < l_; ++j) {
      const double piJ = pi_[static_cast<std::size_t>(taskNode(j))];
      // a free task -> T, T -> a matched task
      if (check && (wot_[static_cast<std::size_t>(j)] < 0 ? piJ - piT : piT - piJ) < -tol_) return false;
      tightSink_[static_cast<std::size_t>(j)] = tight(piJ - piT) ? 1 : 0;
    }
    for (int j = 0; j < l_; ++j) workersStart_[static_cast<std::size_t>(j) + 1] += workersStart_[static_cast<std::size_t>(j)];
    tightWorkers_.resize(tightTasks_.size());
    fill_.assign(workersStart_.begin(), workersStart_.end() - 1);
    for (int i = 0; i < n_; ++i) {
      for (int k = tightStart_[static_cast<std::size_t>(i)]; k < tightStart_[static_cast<std::size_t>(i) + 1]; ++k) {
        const auto t = static_cast<std::size_t>(tightTasks_[static_cast<std::size_t>(k)]);
        tightWorkers_[static_cast<std::size_t>(fill_[t]++)] = i;
      }
    }
    parent_.assign(static_cast<std::size_t>(nodes_), -1);
    seen_.assign(static_cast<std::size_t>(nodes_), -1);
    queue_.assign(static_cast<std::size_t>(nodes_), 0);
    return true;
  }

  // gives task j the smallest worker it can have without changing tasks < j or the cost
  void improveTask(int j) {
    const int current = wot_[static_cast<std::size_t>(j)];
    const int limit = current < 0 ? n_ : current;
    // a worker that holds a task fixed earlier (< j) cannot be freed for j
    int smallest = -1;
    for (int k = workersStart_[static_cast<std::size_t>(j)]; k < workersStart_[static_cast<std::size_t>(j) + 1]; ++k) {
      const int i = tightWorkers_[static_cast<std::size_t>(k)];
      if (i >= limit) break;
      const int own = tow_[static_cast<std::size_t>(i)];
      if (own < 0 || own > j) {
        smallest = i;
        break;
      }
    }
    if (smallest < 0) return;
    // the task through which the search reaches smallest, when it holds one
    const int target = tow_[static_cast<std::size_t>(smallest)];

    // bfs over tight residual arcs from task j, never entering a task fixed earlier (< j)
    const int start = taskNode(j);
    std::size_t head = 0;
    std::size_t tail = 0;
    int best = -1;
    auto mark = [&](int from, int to) {
      seen_[static_cast<std::size_t>(to)] = j;
      parent_[static_cast<std::size_t>(to)] = from;
      queue_[tail++] = to;
    };
    auto visit = [&](int from, int to) {
      if (seen_[static_cast<std::size_t>(to)] == j) return;
      mark(from, to);
      if (!isWorkerNode(to)) return;
      const int i = to - 1;
      if (i < limit && (best < 0 || i < best) && tightPair(i, j)) best = i;
      // shortcut: a worker with a tight arc to smallest's task reaches smallest in two steps, which
      // breadth-first order would find only after expanding everything queued before; taking it
      // at once ends the search, since nothing beats smallest
      if (target > j && best != smallest && tow_[static_cast<std::size_t>(i)] != target && tightPair(i, target) &&
          seen_[static_cast<std::size_t>(taskNode(target))] != j) {
        mark(to, taskNode(target));
        if (seen_[static_cast<std::size_t>(workerNode(smallest))] != j) mark(taskNode(target), workerNode(smallest));
        best = smallest;
      }
    };
    seen_[static_cast<std::size_t>(start)] = j;
    queue_[tail++] = start;
    while (head < tail && best != smallest) {
      const int u = queue_[head++];
      if (u == source_) {
        for (int i = 0; i < n_; ++i) {
          if (tow_[static_cast<std::size_t>(i)] < 0 && tightSource_[static_cast<std::size_t>(i)] != 0) {
            visit(u, workerNode(i));
          }
        }
      } else if (isWorkerNode(u)) {
        const int i = u - 1;
        const int own = tow_[static_cast<std::size_t>(i)];
        const int end = tightStart_[static_cast<std::size_t>(i) + 1];
        for (int k = tightStart_[static_cast<std::size_t>(i)]; k < end; ++k) {
          const int t = tightTasks_[static_cast<std::size_t>(k)];
          if (t != own && t > j) visit(u, taskNode(t));
        }
        if (own >= 0 && tightSource_[static_cast<std::size_t>(i)] != 0) visit(u, source_);
      } else if (isTaskNode(u)) {
        const int t = u - 1 - n_;
        const int owner = wot_[static_cast<std::size_t>(t)];
        if (owner >= 0) {
          visit(u, workerNode(owner));
        } else if (tightSink_[static_cast<std::size_t>(t)] != 0) {
          visit(u, sink_);
        }
      } else {
        for (int t = j + 1; t < l_; ++t) {
          if (wot_[static_cast<std::size_t>(t)] >= 0 && tightSink_[static_cast<std::size_t>(t)] != 0) visit(u, taskNode(t));
        }
      }
    }
    if (best < 0) return;

    // the cycle: best -> j, then the bfs path j ~> best
    arcs_.clear();
    arcs_.emplace_back(workerNode(best), start);
    for (int v = workerNode(best); v != start;) {
      const int u = parent_[static_cast<std::size_t>(v)];
      arcs_.emplace_back(u, v);
      v = u;
    }
    applyArcs();
  }

  int n_;
  int l_;
  int source_;
  int sink_;
  int nodes_;
  double tol_ = 0;
  std::vector<int>& wot_;
  std::vector<int> tow_;
  const double* cost_;           // the problem's c_ij, worker-major
  const unsigned char* capable_;  // and its capability flags
  const double* g_;               // and its g_i
  std::vector<double> pi_;  // potentials per node
  std::vector<unsigned char> tightSource_;
  std::vector<unsigned char> tightSink_;
  std::vector<int> tightStart_;  // worker i's tight tasks are tightTasks_[tightStart_[i], tightStart_[i + 1])
  std::vector<int> tightTasks_;
  std::vector<int> workersStart_;  // task j's tight workers are tightWorkers_[workersStart_[j], workersStart_[j + 1])
  std::vector<int> tightWorkers_;
  std::vector<int> fill_;
  std::vector<int> parent_;
  std::vector<int> seen_;  // bfs stamp: the task being improved
  std::vector<int> queue_;
  std::vector<std::pair<int, int>> arcs_;
};

}  // namespace

std::vector<int> uncoverableTasks(const Problem& problem) {
  std::vector<int> out;
  for (int j = 0; j < problem.tasks(); ++j) {
    bool any = false;
    for (int i = 0; i < problem.workers() && !any; ++i) any = problem.capable(i, j);
    if (!any) out.push_back(j);
  }
  return out;
}

int maxMatchingSize(const Problem& problem) {
  std::vector<int> workerOfTask(static_cast<std::size_t>(problem.tasks()), -1);
  std::vector<int> seen(static_cast<std::size_t>(problem.tasks()), -1);
  int size = 0;
  for (int i = 0; i < problem.workers(); ++i) {
    if (augmentFrom(i, problem, workerOfTask, seen, i)) ++size;
  }
  return size;
}

void canonicalise(const Problem& problem, std::vector<int>& worker_of_task, const Potentials* hint) {
  // the residual graph is only meaningful for a valid assignment; anything else is a solver bug
  if (worker_of_task.size() != static_cast<std::size_t>(problem.tasks())) {
    throw std::logic_error("alloc canonicalise: assignment has " + std::to_string(worker_of_task.size()) +
                           " entries for " + std::to_string(problem.tasks()) + " tasks");
  }
  std::vector<unsigned char> used(static_cast<std::size_t>(problem.workers()), 0);
  for (int j = 0; j < problem.tasks(); ++j) {
    const int i = worker_of_task[static_cast<std::size_t>(j)];
    if (i < 0) continue;
    if (i >= problem.workers() || !problem.capable(i, j) || used[static_cast<std::size_t>(i)] != 0) {
      throw std::logic_error("alloc canonicalise: invalid assignment of worker " + std::to_string(i) + " to task " +
                             std::to_string(j));
    }
    used[static_cast<std::size_t>(i)] = 1;
  }
  Canonicaliser canonicaliser(problem, worker_of_task);
  canonicaliser.run(hint);
}

Solution makeSolution(const Problem& problem, std::vector<int> worker_of_task) {
  Solution solution;
  solution.uncoverable_tasks = uncoverableTasks(problem);
  int assigned = 0;
  for (int j = 0; j < problem.tasks(); ++j) {
    const int i = worker_of_task[static_cast<std::size_t>(j)];
    if (i < 0) continue;
    ++assigned;
    solution.objective += problem.pairCost(i, j);
  }
  solution.worker_of_task = std::move(worker_of_task);
  const int wanted = std::min(problem.workers(), problem.tasks());
  if (assigned < wanted) {
    solution.status = SolveStatus::kPartial;
    solution.message = "capability allows only " + std::to_string(assigned) + " of min(L, N) = " +
                       std::to_string(wanted) + " assignments";
    if (solution.uncoverable_tasks.empty()) {
      solution.message += "; every task has a capable worker, but too few distinct ones";
    } else {
      solution.message += "; tasks with no capable worker: " + joinInts(solution.uncoverable_tasks);
    }
  } else {
    solution.status = SolveStatus::kOptimal;
  }
  return solution;
}

Solution makeInfeasibleSolution(const Problem& problem, std::string message) {
  Solution solution;
  solution.status = SolveStatus::kInfeasible;
  solution.worker_of_task.assign(static_cast<std::size_t>(problem.tasks()), -1);
  solution.objective = 0;
  solution.uncoverable_tasks = uncoverableTasks(problem);
  solution.message = std::move(message);
  return solution;
}

}  // namespace workcell::alloc::detail
