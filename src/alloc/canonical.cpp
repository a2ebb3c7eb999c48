#include "canonical.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

// whether some worker can do task j
bool coverable(const Problem& problem, int j) {
  for (int i = 0; i < problem.workers(); ++i) {
    if (problem.capable(i, j)) return true;
  }
  return false;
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
  std::vector<int> tow, scanned, found, parent, seen, queue;
  std::vector<double> pi;
  std::vector<unsigned char> tightSource, tightSink;
  std::vector<std::pair<int, int>> arcs, pairs;
  std::vector<int> taskStart, taskWorkers, linked, unfixed;
  std::unique_ptr<int[]> lists;  // per worker, room for all its tasks; only what is found is written
  std::size_t listsCapacity = 0;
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
        problem_(problem),
        cost_(problem.costData()),
        capable_(problem.capableData()),
        g_(problem.availabilityData()),
        // an empty problem has no flags to read (and memchr must not be given its null pointer)
        allCapable_(n_ == 0 || l_ == 0 ||
                    std::memchr(capable_, 0, static_cast<std::size_t>(n_) * static_cast<std::size_t>(l_)) == nullptr) {
    exchangeBuffers();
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
    tol_ = kRelativeTolerance * (hint != nullptr && hint->largest >= 1 ? hint->largest : largestPairCost(problem_));
    // a hint is checked unless its solver guarantees it (feasible by construction, up to rounding)
    const unsigned char* onCycle = nullptr;
    const std::vector<std::pair<int, int>>* tightPairs = nullptr;
    if (hint != nullptr && loadHint(*hint) && (hint->exact || feasible())) {
      if (hint->on_cycle.size() == static_cast<std::size_t>(l_)) onCycle = hint->on_cycle.data();
      if (hint->tight_pairs_complete) tightPairs = &hint->tight_pairs;
    } else if (!computePotentials()) {
      return;  // could not certify optimality: leave the assignment as it is
    }
    prepare();
    if (tightPairs != nullptr) presetTightPairs(*tightPairs);
    for (int j = 0; j < l_; ++j) {
      if (onCycle == nullptr || onCycle[j] != 0) improveTask(j);
      // task j is final now, and so is its worker for every later task
      const int i = wot_[static_cast<std::size_t>(j)];
      if (i >= 0) unfixed_[static_cast<std::size_t>(i)] = i + 1;
    }
  }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  // takes the thread's buffers on construction and gives them back on destruction
  void exchangeBuffers() {
    Buffers& b = buffers();
    tow_.swap(b.tow);
    scanned_.swap(b.scanned);
    found_.swap(b.found);
    parent_.swap(b.parent);
    seen_.swap(b.seen);
    queue_.swap(b.queue);
    pi_.swap(b.pi);
    tightSource_.swap(b.tightSource);
    tightSink_.swap(b.tightSink);
    arcs_.swap(b.arcs);
    pairs_.swap(b.pairs);
    taskStart_.swap(b.taskStart);
    taskWorkers_.swap(b.taskWorkers);
    linked_.swap(b.linked);
    unfixed_.swap(b.unfixed);
    lists_.swap(b.lists);
    std::swap(listsCapacity_, b.listsCapacity);
  }

  std::size_t pair(int i, int j) const {
    return static_cast<std::size_t>(i) * static_cast<std::size_t>(l_) + static_cast<std::size_t>(j);
  }
  // c_ij + g_i, +inf when incapable
  double w(int i, int j) const {
    const std::size_t k = pair(i, j);
    return allCapable_ || capable_[k] != 0 ? cost_[k] + g_[static_cast<std::size_t>(i)] : kInf;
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

  // the first task t >= from with a tight pair (i, t), l_ when there is none: tightPair() along worker
  // i's row, read through locals (the same sums in the same order) so that the loop stays tight
  int nextTightTask(int i, int from) const {
    const double* row = cost_ + pair(i, 0);
    const unsigned char* flags = capable_ + pair(i, 0);
    const double gi = g_[static_cast<std::size_t>(i)];
    const double piWorker = pi_[static_cast<std::size_t>(workerNode(i))];
    const double* piTask = pi_.data() + taskNode(0);
    const double tol = tol_;
    const int tasks = l_;
    int t = from;
    if (allCapable_) {
#if defined(__SSE2__)
      // two at a time: the same sums, |x| by clearing the sign bit
      const __m128d g2 = _mm_set1_pd(gi);
      const __m128d w2 = _mm_set1_pd(piWorker);
      const __m128d tol2 = _mm_set1_pd(tol);
      const __m128d sign = _mm_set1_pd(-0.0);
      for (; t + 2 <= tasks; t += 2) {
        const __m128d reduced =
            _mm_sub_pd(_mm_add_pd(_mm_add_pd(_mm_loadu_pd(row + t), g2), w2), _mm_loadu_pd(piTask + t));
        const int hits = _mm_movemask_pd(_mm_cmple_pd(_mm_andnot_pd(sign, reduced), tol2));
        if (hits != 0) return (hits & 1) != 0 ? t : t + 1;
      }
#endif
      while (t < tasks && !(std::abs(row[t] + gi + piWorker - piTask[t]) <= tol)) ++t;
    } else {
      while (t < tasks && !(flags[t] != 0 && std::abs(row[t] + gi + piWorker - piTask[t]) <= tol)) ++t;
    }
    return t;
  }

  // whether the potentials are usable: no residual arc has a reduced cost below -tol
  bool feasible() const {
    bool ok = true;
    forEachArc([&](int u, int v, double c) {
      if (c + pi_[static_cast<std::size_t>(u)] - pi_[static_cast<std::size_t>(v)] < -tol_) ok = false;
    });
    return ok;
  }

  // The tight arcs do not change when tight cycles are flipped, so each worker's tight tasks are found
  // once, lazily: its row is scanned only as far as a search needs it, and what was found is kept
  // (in ascending task order) for later searches. Searches with many ties stop after a few pairs.
  void prepare() {
    const double piS = pi_[static_cast<std::size_t>(source_)];
    const double piT = pi_[static_cast<std::size_t>(sink_)];
    tightSource_.assign(static_cast<std::size_t>(n_), 0);
    tightSink_.assign(static_cast<std::size_t>(l_), 0);
    for (int i = 0; i < n_; ++i) {
      tightSource_[static_cast<std::size_t>(i)] = tight(piS - pi_[static_cast<std::size_t>(workerNode(i))]) ? 1 : 0;
    }
    for (int j = 0; j < l_; ++j) {
      tightSink_[static_cast<std::size_t>(j)] = tight(pi_[static_cast<std::size_t>(taskNode(j))] - piT) ? 1 : 0;
    }
    scanned_.assign(static_cast<std::size_t>(n_), 0);
    found_.assign(static_cast<std::size_t>(n_), 0);
    const std::size_t room = static_cast<std::size_t>(n_) * static_cast<std::size_t>(l_);
    if (listsCapacity_ < room) {
      lists_.reset(new int[room]);
      listsCapacity_ = room;
    }
    parent_.assign(static_cast<std::size_t>(nodes_), -1);
    seen_.assign(static_cast<std::size_t>(nodes_), -1);
    queue_.assign(static_cast<std::size_t>(nodes_), 0);
    unfixed_.resize(static_cast<std::size_t>(n_) + 1);
    for (int i = 0; i <= n_; ++i) unfixed_[static_cast<std::size_t>(i)] = i;
  }

  // The smallest worker >= i that holds no task fixed so far (n_ when there is none): workers holding a
  // fixed task point past themselves in unfixed_, and each walk halves the paths it follows.
  int firstUnfixed(int i) {
    auto at = [&](int k) -> int& { return unfixed_[static_cast<std::size_t>(k)]; };
    while (at(i) != i) {
      at(i) = at(at(i));
      i = at(i);
    }
    return i;
  }

  // Every tight pair given at once by a solver that found them all (candidates, each checked here, and
  // the assignment's own pairs): each worker's list is then complete, and each task gets its list of
  // tight workers, ascending, so no search reads the cost matrix for them.
  void presetTightPairs(const std::vector<std::pair<int, int>>& candidates) {
    pairs_.clear();
    for (const auto& [i, j] : candidates) {
      if (i >= 0 && i < n_ && j >= 0 && j < l_ && tightPair(i, j)) pairs_.emplace_back(i, j);
    }
    for (int j = 0; j < l_; ++j) {
      const int i = wot_[static_cast<std::size_t>(j)];
      if (i >= 0 && tightPair(i, j)) pairs_.emplace_back(i, j);
    }
    // by task, then worker: each task's workers and each worker's tasks come out ascending. Two stable
    // counting passes (by worker, then by task) do it in time linear in the pairs.
    countingSort(pairs_, arcs_, n_, [](const std::pair<int, int>& p) { return p.first; });
    countingSort(arcs_, pairs_, l_, [](const std::pair<int, int>& p) { return p.second; });
    pairs_.erase(std::unique(pairs_.begin(), pairs_.end()), pairs_.end());
    taskStart_.assign(static_cast<std::size_t>(l_) + 1, 0);
    taskWorkers_.resize(pairs_.size());
    for (std::size_t k = 0; k < pairs_.size(); ++k) {
      const auto [i, j] = pairs_[k];
      ++taskStart_[static_cast<std::size_t>(j) + 1];
      taskWorkers_[k] = i;
      const auto ik = static_cast<std::size_t>(i);
      lists_[pair(i, 0) + static_cast<std::size_t>(found_[ik]++)] = j;
    }
    for (std::size_t j = 0; j < static_cast<std::size_t>(l_); ++j) taskStart_[j + 1] += taskStart_[j];
    std::fill(scanned_.begin(), scanned_.end(), l_);
    linked_.clear();
    for (int i = 0; i < n_; ++i) {
      if (found_[static_cast<std::size_t>(i)] > 0) linked_.push_back(i);
    }
    preset_ = true;
  }

  // out = in, stably ordered by key(element) in [0, keys); counts in taskStart_, which it leaves dirty
  template <typename Key>
  void countingSort(const std::vector<std::pair<int, int>>& in, std::vector<std::pair<int, int>>& out, int keys,
                    Key key) {
    std::vector<int>& start = taskStart_;
    start.assign(static_cast<std::size_t>(keys) + 1, 0);
    for (const auto& p : in) ++start[static_cast<std::size_t>(key(p)) + 1];
    for (std::size_t k = 0; k < static_cast<std::size_t>(keys); ++k) start[k + 1] += start[k];
    out.resize(in.size());
    for (const auto& p : in) out[static_cast<std::size_t>(start[static_cast<std::size_t>(key(p))]++)] = p;
  }

  // the smallest worker below limit with a tight pair to task j, not holding a task fixed earlier (< j)
  int smallestTightWorker(int j, int limit) {
    if (preset_) {
      for (int k = taskStart_[static_cast<std::size_t>(j)]; k < taskStart_[static_cast<std::size_t>(j) + 1]; ++k) {
        const int i = taskWorkers_[static_cast<std::size_t>(k)];
        if (i >= limit) break;
        const int own = tow_[static_cast<std::size_t>(i)];
        if (own < 0 || own >= j) return i;
      }
      return -1;
    }
    for (int i = firstUnfixed(0); i < limit; i = firstUnfixed(i + 1)) {
      if (tightPair(i, j)) return i;
    }
    return -1;
  }

  // gives task j the smallest worker it can have without changing tasks < j or the cost
  void improveTask(int j) {
    const int current = wot_[static_cast<std::size_t>(j)];
    const int limit = current < 0 ? n_ : current;
    // a worker that holds a task fixed earlier (< j) cannot be freed for j
    const int smallest = smallestTightWorker(j, limit);
    if (smallest < 0) return;
    // the task through which the search reaches smallest, when it holds one
    const int target = tow_[static_cast<std::size_t>(smallest)];

    // search over tight residual arcs from task j, never entering a task fixed earlier (< j); a task
    // has one arc out (to its worker, or to T when free), so it is followed at once, and the queue
    // holds workers, S and T
    const int start = taskNode(j);
    std::size_t head = 0;
    std::size_t tail = 0;
    int best = -1;
    auto mark = [&](int from, int to) {
      seen_[static_cast<std::size_t>(to)] = j;
      parent_[static_cast<std::size_t>(to)] = from;
    };
    auto visitWorker = [&](int from, int i) {
      const int node = workerNode(i);
      if (seen_[static_cast<std::size_t>(node)] == j) return;
      mark(from, node);
      queue_[tail++] = node;
      if (i < limit && (best < 0 || i < best) && tightPair(i, j)) best = i;
      // shortcut: a worker with a tight arc to smallest's task reaches smallest in two steps, which
      // the queue's order would find only after expanding everything queued before; taking it at
      // once ends the search, since nothing beats smallest
      if (target > j && best != smallest && tow_[static_cast<std::size_t>(i)] != target &&
          seen_[static_cast<std::size_t>(taskNode(target))] != j && tightPair(i, target)) {
        mark(node, taskNode(target));
        if (seen_[static_cast<std::size_t>(workerNode(smallest))] != j) mark(taskNode(target), workerNode(smallest));
        best = smallest;
      }
    };
    auto visitTask = [&](int from, int t) {
      const int node = taskNode(t);
      if (seen_[static_cast<std::size_t>(node)] == j) return;
      mark(from, node);
      const int owner = wot_[static_cast<std::size_t>(t)];
      if (owner >= 0) {
        visitWorker(node, owner);
      } else if (tightSink_[static_cast<std::size_t>(t)] != 0 && seen_[static_cast<std::size_t>(sink_)] != j) {
        mark(node, sink_);
        queue_[tail++] = sink_;
      }
    };
    // worker i's tight tasks above j other than its own: those found before, then the rest of its row
    auto expandWorker = [&](int i) {
      const int own = tow_[static_cast<std::size_t>(i)];
      const int from = workerNode(i);
      int* list = lists_.get() + pair(i, 0);
      const auto ik = static_cast<std::size_t>(i);
      for (int k = 0; k < found_[ik] && best != smallest; ++k) {
        const int t = list[k];
        if (t > j && t != own) visitTask(from, t);
      }
      while (scanned_[ik] < l_ && best != smallest) {
        const int t = nextTightTask(i, scanned_[ik]);
        scanned_[ik] = t + 1;
        if (t == l_) break;
        list[found_[ik]++] = t;
        if (t > j && t != own) visitTask(from, t);
      }
      if (own >= 0 && tightSource_[ik] != 0 && best != smallest && seen_[static_cast<std::size_t>(source_)] != j) {
        mark(from, source_);
        queue_[tail++] = source_;
      }
    };
    seen_[static_cast<std::size_t>(start)] = j;
    parent_[static_cast<std::size_t>(start)] = -1;
    if (current >= 0) {
      visitWorker(start, current);
    } else if (tightSink_[static_cast<std::size_t>(j)] != 0) {
      mark(start, sink_);
      queue_[tail++] = sink_;
    }
    while (head < tail && best != smallest) {
      const int u = queue_[head++];
      if (u == source_) {
        // with the tight pairs preset, a free worker that has none leads nowhere and is no candidate
        if (preset_) {
          for (const int i : linked_) {
            if (best == smallest) break;
            if (tow_[static_cast<std::size_t>(i)] < 0 && tightSource_[static_cast<std::size_t>(i)] != 0) visitWorker(u, i);
          }
          continue;
        }
        for (int i = 0; i < n_ && best != smallest; ++i) {
          if (tow_[static_cast<std::size_t>(i)] < 0 && tightSource_[static_cast<std::size_t>(i)] != 0) visitWorker(u, i);
        }
      } else if (isWorkerNode(u)) {
        expandWorker(u - 1);
      } else {
        for (int t = j + 1; t < l_ && best != smallest; ++t) {
          if (wot_[static_cast<std::size_t>(t)] >= 0 && tightSink_[static_cast<std::size_t>(t)] != 0) visitTask(u, t);
        }
      }
    }
    if (best < 0) return;

    // the cycle: best -> j, then the search path j ~> best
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
  const Problem& problem_;
  std::vector<int> tow_;
  const double* cost_;           // the problem's c_ij, worker-major
  const unsigned char* capable_;  // and its capability flags
  const double* g_;               // and its g_i
  bool allCapable_;               // whether every flag is set (then w() reads none)
  std::vector<double> pi_;  // potentials per node
  std::vector<unsigned char> tightSource_;
  std::vector<unsigned char> tightSink_;
  std::vector<int> scanned_;  // per worker, how far its row has been scanned for tight pairs
  std::vector<int> found_;    // per worker, how many tight tasks that found
  std::unique_ptr<int[]> lists_;  // worker i's tight tasks found so far at lists_[i * L, i * L + found_[i])
  std::size_t listsCapacity_ = 0;
  std::vector<int> parent_;
  std::vector<int> seen_;  // search stamp: the task being improved
  std::vector<int> queue_;
  std::vector<std::pair<int, int>> arcs_;
  std::vector<std::pair<int, int>> pairs_;  // the preset tight pairs, by task then worker
  std::vector<int> taskStart_;              // task j's tight workers at taskWorkers_[taskStart_[j], taskStart_[j + 1])
  std::vector<int> taskWorkers_;
  std::vector<int> linked_;  // the workers with a tight pair, ascending, when preset
  std::vector<int> unfixed_;  // per worker: itself while it holds no fixed task, else a later worker
  bool preset_ = false;
};

}  // namespace

double largestPairCost(const Problem& problem, bool allCapable) {
  // costs are >= 0, and max(c) + g = max(c + g) since rounding is monotone, so each worker's row is one max
  const auto l = static_cast<std::size_t>(problem.tasks());
  const double* cost = problem.costData();
  const unsigned char* capable = problem.capableData();
  const double* g = problem.availabilityData();
  double largest = 1.0;
  for (std::size_t i = 0; i < static_cast<std::size_t>(problem.workers()); ++i) {
    const double* row = cost + i * l;
    double top = -1;
    if (l > 0 && (allCapable || std::memchr(capable + i * l, 0, l) == nullptr)) {
      // every pair of the row capable: a plain max of finite values, exact in any order
      std::size_t k = 0;
#if defined(__SSE2__)
      // four independent maxima, so that the comparisons overlap
      __m128d m0 = _mm_set1_pd(-1.0);
      __m128d m1 = m0;
      __m128d m2 = m0;
      __m128d m3 = m0;
      for (; k + 8 <= l; k += 8) {
        m0 = _mm_max_pd(m0, _mm_loadu_pd(row + k));
        m1 = _mm_max_pd(m1, _mm_loadu_pd(row + k + 2));
        m2 = _mm_max_pd(m2, _mm_loadu_pd(row + k + 4));
        m3 = _mm_max_pd(m3, _mm_loadu_pd(row + k + 6));
      }
      double pair[2];
      _mm_storeu_pd(pair, _mm_max_pd(_mm_max_pd(m0, m1), _mm_max_pd(m2, m3)));
      top = std::max(pair[0], pair[1]);
#endif
      for (; k < l; ++k) top = std::max(top, row[k]);
    } else {
      for (std::size_t k = 0; k < l; ++k) top = std::max(top, capable[i * l + k] != 0 ? row[k] : -1.0);
    }
    if (top >= 0) largest = std::max(largest, top + g[i]);
  }
  return largest;
}

std::vector<int> uncoverableTasks(const Problem& problem) {
  std::vector<int> out;
  for (int j = 0; j < problem.tasks(); ++j) {
    if (!coverable(problem, j)) out.push_back(j);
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
  // a worker twice: marked in the thread's buffer, which is cleared again at the assigned workers only
  thread_local std::vector<unsigned char> used;
  if (used.size() < static_cast<std::size_t>(problem.workers())) used.resize(static_cast<std::size_t>(problem.workers()), 0);
  auto clear = [&](int upTo) {
    for (int k = 0; k < upTo; ++k) {
      const int i = worker_of_task[static_cast<std::size_t>(k)];
      if (i >= 0 && i < problem.workers()) used[static_cast<std::size_t>(i)] = 0;
    }
  };
  for (int j = 0; j < problem.tasks(); ++j) {
    const int i = worker_of_task[static_cast<std::size_t>(j)];
    if (i < 0) continue;
    if (i >= problem.workers() || !problem.capable(i, j) || used[static_cast<std::size_t>(i)] != 0) {
      clear(j);
      throw std::logic_error("alloc canonicalise: invalid assignment of worker " + std::to_string(i) + " to task " +
                             std::to_string(j));
    }
    used[static_cast<std::size_t>(i)] = 1;
  }
  clear(problem.tasks());
  Canonicaliser canonicaliser(problem, worker_of_task);
  canonicaliser.run(hint);
}

Solution makeSolution(const Problem& problem, std::vector<int> worker_of_task) {
  Solution solution;
  int assigned = 0;
  for (int j = 0; j < problem.tasks(); ++j) {
    const int i = worker_of_task[static_cast<std::size_t>(j)];
    if (i < 0) {
      // a task with a worker is coverable: only the others are looked at
      if (!coverable(problem, j)) solution.uncoverable_tasks.push_back(j);
      continue;
    }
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
