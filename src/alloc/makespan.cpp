#include "workcell/alloc/makespan.hpp"

#include <glpk.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstddef>
#include <memory>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "glpk_support.hpp"

namespace workcell::alloc {

namespace {

using Clock = std::chrono::steady_clock;


// the instance with its capable pairs listed once, so every later pass reads the same pairs
class Instance {
 public:
  Instance(int workers, int tasks, const std::vector<double>& duration) : n_(workers), l_(tasks), d_(duration) {}
  int workers() const { return n_; }
  int tasks() const { return l_; }
  double at(int i, int j) const {
    return d_[static_cast<std::size_t>(i) * static_cast<std::size_t>(l_) + static_cast<std::size_t>(j)];
  }
  bool capable(int i, int j) const { return !std::isnan(at(i, j)); }
  // min_i d_ij over capable workers; NaN when none
  double fastest(int j) const {
    double best = std::numeric_limits<double>::quiet_NaN();
    for (int i = 0; i < n_; ++i) {
      if (capable(i, j) && !(at(i, j) >= best)) best = at(i, j);
    }
    return best;
  }
  // the largest load, each worker's load summed in task order
  double makespan(const std::vector<int>& worker_of_task) const {
    std::vector<double> load(static_cast<std::size_t>(n_), 0.0);
    for (int j = 0; j < l_; ++j) {
      const int i = worker_of_task[static_cast<std::size_t>(j)];
      load[static_cast<std::size_t>(i)] += at(i, j);
    }
    return *std::max_element(load.begin(), load.end());
  }
  double totalWork(const std::vector<int>& worker_of_task) const {
    double sum = 0;
    for (int j = 0; j < l_; ++j) sum += at(worker_of_task[static_cast<std::size_t>(j)], j);
    return sum;
  }

 private:
  int n_;
  int l_;
  const std::vector<double>& d_;
};

// a quick upper bound: the tasks by decreasing fastest duration, each to the worker that would finish it first
std::vector<int> greedyAssignment(const Instance& in) {
  std::vector<int> order(static_cast<std::size_t>(in.tasks()));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return in.fastest(a) > in.fastest(b); });
  std::vector<double> load(static_cast<std::size_t>(in.workers()), 0.0);
  std::vector<int> worker_of_task(static_cast<std::size_t>(in.tasks()), -1);
  for (int j : order) {
    int best = -1;
    for (int i = 0; i < in.workers(); ++i) {
      if (!in.capable(i, j)) continue;
      const double finish = load[static_cast<std::size_t>(i)] + in.at(i, j);
      const double bestFinish = best < 0 ? 0 : load[static_cast<std::size_t>(best)] + in.at(best, j);
      if (best < 0 || finish < bestFinish || (finish == bestFinish && in.at(i, j) < in.at(best, j))) best = i;
    }
    worker_of_task[static_cast<std::size_t>(j)] = best;
    load[static_cast<std::size_t>(best)] += in.at(best, j);
  }
  return worker_of_task;
}

/// What one GLPK solve gave: an integer solution or none, proven optimal or not.
struct MilpOutcome {
  bool found = false;
  bool optimal = false;
  std::vector<int> worker_of_task;
};

/// The two MILPs over the pairs (i, j) with d_ij <= pairLimit.
///
/// makespan: minimise C, C in [cLower, cUpper], sum_j d_ij x_ij - C <= 0 per worker.
/// work: minimise sum d_ij x_ij with sum_j d_ij x_ij <= cUpper per worker.
/// Both have sum_i x_ij = 1 per task and binary x_ij.
enum class Objective { kMakespan, kWork };

MilpOutcome solveMilp(const Instance& in, Objective objective, double cLower, double cUpper, double pairLimit,
                      int timeLimitMs) {
  const int n = in.workers();
  const int l = in.tasks();
  const TerminalSilencer silencer;
  GlpProb lp(glp_create_prob());
  glp_prob* p = lp.get();
  glp_set_obj_dir(p, GLP_MIN);

  // rows: one per task (= 1), then one per worker (load)
  glp_add_rows(p, l + n);
  for (int j = 0; j < l; ++j) glp_set_row_bnds(p, 1 + j, GLP_FX, 1.0, 1.0);
  for (int i = 0; i < n; ++i) {
    if (objective == Objective::kMakespan) {
      glp_set_row_bnds(p, 1 + l + i, GLP_UP, 0.0, 0.0);
    } else {
      glp_set_row_bnds(p, 1 + l + i, GLP_UP, 0.0, cUpper);
    }
  }

  // columns: x_ij for the pairs that can take part, then C
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < l; ++j) {
      if (in.capable(i, j) && in.at(i, j) <= pairLimit) pairs.emplace_back(i, j);
    }
  }
  const int pairCount = static_cast<int>(pairs.size());
  glp_add_cols(p, pairCount + (objective == Objective::kMakespan ? 1 : 0));
  std::vector<int> ia(1, 0);
  std::vector<int> ja(1, 0);
  std::vector<double> ar(1, 0.0);
  auto put = [&](int row, int col, double value) {
    ia.push_back(row);
    ja.push_back(col);
    ar.push_back(value);
  };
  for (int k = 0; k < pairCount; ++k) {
    const auto [i, j] = pairs[static_cast<std::size_t>(k)];
    const int col = 1 + k;
    glp_set_col_kind(p, col, GLP_BV);
    glp_set_obj_coef(p, col, objective == Objective::kWork ? in.at(i, j) : 0.0);
    put(1 + j, col, 1.0);
    if (in.at(i, j) != 0.0) put(1 + l + i, col, in.at(i, j));
  }
  if (objective == Objective::kMakespan) {
    const int c = pairCount + 1;
    glp_set_col_kind(p, c, GLP_CV);
    glp_set_col_bnds(p, c, cLower < cUpper ? GLP_DB : GLP_FX, cLower, std::max(cLower, cUpper));
    glp_set_obj_coef(p, c, 1.0);
    for (int i = 0; i < n; ++i) put(1 + l + i, c, -1.0);
  }
  glp_load_matrix(p, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());

  glp_iocp parm;
  glp_init_iocp(&parm);
  parm.presolve = GLP_ON;
  parm.msg_lev = GLP_MSG_OFF;
  parm.tm_lim = timeLimitMs;
  const int ret = glp_intopt(p, &parm);
  MilpOutcome out;
  // the presolver found the relaxation infeasible, or the limit came before any integer solution
  if (ret == GLP_ENOPFS) return out;
  if (ret != 0 && ret != GLP_ETMLIM) {
    throw std::runtime_error("minimiseMakespan: glp_intopt failed with code " + std::to_string(ret));
  }
  const int status = glp_mip_status(p);
  if (status == GLP_NOFEAS || status == GLP_UNDEF) return out;
  if (status != GLP_OPT && status != GLP_FEAS) {
    throw std::runtime_error("minimiseMakespan: glp_intopt ended with mip status " + std::to_string(status));
  }
  out.found = true;
  out.optimal = ret == 0 && status == GLP_OPT;
  out.worker_of_task.assign(static_cast<std::size_t>(l), -1);
  for (int k = 0; k < pairCount; ++k) {
    if (glp_mip_col_val(p, 1 + k) > 0.5)
      out.worker_of_task[static_cast<std::size_t>(pairs[static_cast<std::size_t>(k)].second)] =
          pairs[static_cast<std::size_t>(k)].first;
  }
  // an integer solution within GLPK's tolerances still gives every task exactly one worker
  for (int w : out.worker_of_task) {
    if (w < 0) throw std::runtime_error("minimiseMakespan: GLPK left a task without a worker");
  }
  return out;
}

// milliseconds left before the deadline, at least 1 (GLPK reads 0 as no time at all), INT_MAX for none
int millisecondsLeft(Clock::time_point start, double limitSeconds) {
  if (std::isinf(limitSeconds)) return INT_MAX;
  const double used = std::chrono::duration<double>(Clock::now() - start).count();
  const double left = (limitSeconds - used) * 1000.0;
  if (left >= static_cast<double>(INT_MAX)) return INT_MAX;
  return std::max(1, static_cast<int>(left));
}

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

std::string_view toString(MakespanStatus status) {
  switch (status) {
    case MakespanStatus::kOptimal:
      return "optimal";
    case MakespanStatus::kInfeasible:
      return "infeasible";
    case MakespanStatus::kTimeLimit:
      return "time limit";
  }
  return "unknown";
}

MakespanSolution minimiseMakespan(int workers, int tasks, const std::vector<double>& duration,
                                  const MakespanOptions& options) {
  const auto start = Clock::now();
  if (workers < 1)
    throw std::invalid_argument("minimiseMakespan: expected at least one worker, got " + std::to_string(workers));
  if (tasks < 0)
    throw std::invalid_argument("minimiseMakespan: expected a task count >= 0, got " + std::to_string(tasks));
  const std::size_t size = static_cast<std::size_t>(workers) * static_cast<std::size_t>(tasks);
  if (duration.size() != size) {
    throw std::invalid_argument("minimiseMakespan: expected " + std::to_string(size) + " durations (" +
                                std::to_string(workers) + " workers x " + std::to_string(tasks) + " tasks), got " +
                                std::to_string(duration.size()));
  }
  for (std::size_t k = 0; k < size; ++k) {
    const double d = duration[k];
    if (!std::isnan(d) && (d < 0 || std::isinf(d))) {
      throw std::invalid_argument("minimiseMakespan: duration of worker " +
                                  std::to_string(k / static_cast<std::size_t>(tasks)) + ", task " +
                                  std::to_string(k % static_cast<std::size_t>(tasks)) + " is " + number(d) +
                                  "; expected a finite number >= 0, or NaN for cannot");
    }
  }
  if (!(options.time_limit > 0)) {
    throw std::invalid_argument("minimiseMakespan: time limit is " + number(options.time_limit) +
                                "; expected seconds > 0 (infinity for none)");
  }

  const Instance in(workers, tasks, duration);
  MakespanSolution out;
  out.worker_of_task.assign(static_cast<std::size_t>(tasks), -1);
  for (int j = 0; j < tasks; ++j) {
    if (std::isnan(in.fastest(j))) out.uncoverable_tasks.push_back(j);
  }
  if (!out.uncoverable_tasks.empty()) {
    out.status = MakespanStatus::kInfeasible;
    std::string list;
    for (int j : out.uncoverable_tasks) list += (list.empty() ? "" : ", ") + std::to_string(j);
    out.message = "no worker can do task(s) " + list;
    return out;
  }
  if (tasks == 0) {
    out.makespan = 0;
    out.lower_bound = 0;
    return out;
  }

  // the cheap valid bounds: the longest task at its fastest, and the fastest total work spread evenly
  double longest = 0;
  double fastestWork = 0;
  for (int j = 0; j < tasks; ++j) {
    longest = std::max(longest, in.fastest(j));
    fastestWork += in.fastest(j);
  }
  out.lower_bound = std::max(longest, fastestWork / workers);
  const double tolerance = 1e-9 * std::max(1.0, out.lower_bound);

  // the greedy answer bounds the optimum above; a pair longer than that bound is in no better answer
  std::vector<int> best = greedyAssignment(in);
  double bestMakespan = in.makespan(best);
  bool proven = bestMakespan <= out.lower_bound + 1e-12 * std::max(1.0, out.lower_bound);
  if (!proven) {
    const double upper = bestMakespan + tolerance;
    const MilpOutcome m =
        solveMilp(in, Objective::kMakespan, out.lower_bound, upper, upper, millisecondsLeft(start, options.time_limit));
    if (m.found && in.makespan(m.worker_of_task) <= bestMakespan) {
      best = m.worker_of_task;
      bestMakespan = in.makespan(best);
    }
    proven = m.found && m.optimal;
  }
  if (!proven) {
    out.status = MakespanStatus::kTimeLimit;
    out.worker_of_task = best;
    out.makespan = bestMakespan;
    out.message = "time limit of " + number(options.time_limit) + " s reached; best makespan found " +
                  number(bestMakespan) + ", lower bound " + number(out.lower_bound);
    return out;
  }

  // among the assignments of that makespan, the one of least total work (kept only if no worse)
  const double cap = bestMakespan + 1e-9 * std::max(1.0, bestMakespan);
  const MilpOutcome w = solveMilp(in, Objective::kWork, 0, cap, cap, millisecondsLeft(start, options.time_limit));
  if (w.found && in.makespan(w.worker_of_task) <= bestMakespan &&
      in.totalWork(w.worker_of_task) <= in.totalWork(best)) {
    best = w.worker_of_task;
  }
  out.worker_of_task = best;
  out.makespan = in.makespan(best);
  return out;
}

}  // namespace workcell::alloc
