#include "workcell/episode/sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include "workcell/alloc/availability_policy.hpp"
#include "workcell/episode/episode.hpp"
#include "workcell/episode/optimum.hpp"

namespace workcell::episode {

std::string_view toString(RowStatus status) {
  switch (status) {
    case RowStatus::kSuccess: return "success";
    case RowStatus::kFailure: return "failure";
    case RowStatus::kTask: return toString(FailureKind::kTask);
    case RowStatus::kStart: return toString(FailureKind::kStart);
    case RowStatus::kAllocation: return toString(FailureKind::kAllocation);
    case RowStatus::kTree: return toString(FailureKind::kTree);
    case RowStatus::kStall: return toString(FailureKind::kStall);
    case RowStatus::kTimeLimit: return toString(FailureKind::kTimeLimit);
    case RowStatus::kExecutor: return toString(FailureKind::kExecutor);
  }
  return "failure";
}

RowStatus rowStatusOf(FailureKind kind) {
  switch (kind) {
    case FailureKind::kTask: return RowStatus::kTask;
    case FailureKind::kStart: return RowStatus::kStart;
    case FailureKind::kAllocation: return RowStatus::kAllocation;
    case FailureKind::kTree: return RowStatus::kTree;
    case FailureKind::kStall: return RowStatus::kStall;
    case FailureKind::kTimeLimit: return RowStatus::kTimeLimit;
    case FailureKind::kExecutor: return RowStatus::kExecutor;
  }
  return RowStatus::kFailure;
}

std::optional<RowStatus> rowStatusNamed(std::string_view name) {
  if (name == "success") return RowStatus::kSuccess;
  if (name == "failure") return RowStatus::kFailure;
  if (const auto kind = failureKindNamed(name)) return rowStatusOf(*kind);
  return std::nullopt;
}

namespace {

std::uint64_t parseWhole(const std::string& text, const std::string& whole) {
  const std::string expected =
      "--seeds: expected seeds such as 1-200 or 1,5,9 (whole numbers from 0 to 2^64-1), found '" + whole + "'";
  if (text.empty() || text.size() > 20 || text.find_first_not_of("0123456789") != std::string::npos) {
    throw std::invalid_argument(expected);
  }
  std::uint64_t v = 0;
  for (char c : text) {
    const auto digit = static_cast<std::uint64_t>(c - '0');
    if (v > (std::numeric_limits<std::uint64_t>::max() - digit) / 10) throw std::invalid_argument(expected);
    v = v * 10 + digit;
  }
  return v;
}

// what each job needs, once: its tree, its executor, its optimum
struct JobPlan {
  bt::TreeDocument tree;
  std::string executor;
  double optimum = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace

std::string policyListExpected() {
  std::string known;
  for (const auto& n : alloc::availabilityPolicyNames()) known += (known.empty() ? "" : ", ") + n;
  return "expected a comma-separated list of " + known;
}

void checkPolicyNames(const std::vector<std::string>& policies) {
  for (std::size_t k = 0; k < policies.size(); ++k) {
    if (!alloc::makeAvailabilityPolicy(policies[k])) {
      throw std::invalid_argument("--policies: unknown policy '" + policies[k] + "'; " + policyListExpected());
    }
    for (std::size_t j = 0; j < k; ++j) {
      if (policies[j] == policies[k]) throw std::invalid_argument("--policies: '" + policies[k] + "' is listed twice");
    }
  }
}

std::vector<std::uint64_t> parseSeedList(const std::string& text) {
  constexpr std::uint64_t kMaxSeeds = 10'000'000;
  std::vector<std::uint64_t> seeds;
  std::size_t from = 0;
  while (from <= text.size()) {
    const std::size_t comma = std::min(text.find(',', from), text.size());
    const std::string item = text.substr(from, comma - from);
    const std::size_t dash = item.find('-');
    if (dash == std::string::npos) {
      seeds.push_back(parseWhole(item, text));
    } else {
      const std::uint64_t a = parseWhole(item.substr(0, dash), text), b = parseWhole(item.substr(dash + 1), text);
      if (b < a)
        throw std::invalid_argument("--seeds: the range '" + item +
                                    "' runs backwards; expected FROM-TO with FROM <= TO");
      if (b - a >= kMaxSeeds || seeds.size() + (b - a) >= kMaxSeeds) {
        throw std::invalid_argument("--seeds: more than 10000000 seeds; expected a smaller range");
      }
      for (std::uint64_t s = a;; ++s) {
        seeds.push_back(s);
        if (s == b) break;
      }
    }
    from = comma + 1;
  }
  std::sort(seeds.begin(), seeds.end());
  if (auto twice = std::adjacent_find(seeds.begin(), seeds.end()); twice != seeds.end()) {
    throw std::invalid_argument("--seeds: seed " + std::to_string(*twice) + " is listed twice");
  }
  return seeds;
}

void checkSweep(const SweepSpec& spec, const exec::ExecutorRegistry& registry) {
  if (spec.jobs.empty()) throw std::invalid_argument("sweep: expected at least one job");
  std::set<std::string> names;
  for (const job::Job* job : spec.jobs) {
    if (!names.insert(job->name).second) {
      throw std::invalid_argument("sweep: two jobs are named '" + job->name + "' (" + job->file.string() +
                                  "); rows are told apart by the job's name, so each job needs its own");
    }
  }
  if (spec.policies.empty()) throw std::invalid_argument("--policies: expected at least one policy");
  checkPolicyNames(spec.policies);
  if (spec.seeds.empty()) throw std::invalid_argument("--seeds: expected at least one seed");
  for (std::size_t k = 1; k < spec.seeds.size(); ++k) {
    if (spec.seeds[k] <= spec.seeds[k - 1])
      throw std::invalid_argument("--seeds: expected ascending seeds without repeats");
  }
  constexpr double kMaxEpisodes = 10'000'000;
  const double episodes = static_cast<double>(spec.jobs.size()) * static_cast<double>(spec.policies.size()) *
                          static_cast<double>(spec.seeds.size());
  if (episodes > kMaxEpisodes) {
    throw std::invalid_argument("--seeds: " + std::to_string(spec.jobs.size()) + " job(s) x " +
                                std::to_string(spec.policies.size()) + " policies x " +
                                std::to_string(spec.seeds.size()) +
                                " seeds is more than 10000000 episodes; split the sweep with --shard or fewer seeds");
  }
  if (spec.threads < 1) throw std::invalid_argument("--threads: expected 1 or more");
  if (spec.shard_count < 1 || spec.shard_index < 0 || spec.shard_index >= spec.shard_count) {
    throw std::invalid_argument("--shard: expected I/N with 1 <= I <= N");
  }
  for (const job::Job* job : spec.jobs) {
    const std::string executor = registry.resolve(spec.executor, *job);
    if (!registry.has(executor)) {
      std::string list;
      for (const auto& n : registry.names()) list += (list.empty() ? "" : ", ") + n;
      throw std::invalid_argument("--executor: '" + executor +
                                  "' is not available in this build; expected one of: " + list);
    }
    const bt::TreeDocument tree = jobTree(*job);
    checkTreeCoversJob(*job, tree);
    checkJobTree(*job, tree);
    // the executor checks the job against what it simulates (a physics scene, say) when it is made
    (void)registry.make(executor, {*job, spec.seeds.front()});
  }
}

std::vector<SweepKey> sweepKeys(const SweepSpec& spec) {
  std::vector<SweepKey> keys;
  std::size_t place = 0;
  for (std::size_t j = 0; j < spec.jobs.size(); ++j) {
    for (std::size_t p = 0; p < spec.policies.size(); ++p) {
      for (std::uint64_t seed : spec.seeds) {
        if (place++ % static_cast<std::size_t>(spec.shard_count) == static_cast<std::size_t>(spec.shard_index)) {
          keys.push_back({j, p, seed});
        }
      }
    }
  }
  return keys;
}

SweepRow sweepRow(const RunResult& r, double optimum) {
  SweepRow row;
  row.job = r.job;
  row.policy = r.policy;
  row.seed = r.seed;
  row.executor = r.executor;
  row.solver = r.solver;
  row.status = r.success ? RowStatus::kSuccess
                         : (r.failures.empty() ? RowStatus::kFailure : rowStatusOf(r.failures.front().kind));
  row.makespan = r.makespan;
  row.optimum = optimum;
  double robot_busy = 0;
  int robots = 0;
  for (const auto& w : r.workers) {
    row.idle.emplace_back(w.worker, w.idle);
    if (w.kind == job::WorkerKind::kHuman) {
      row.human_wait += w.idle;
    } else {
      robot_busy += w.busy;
      ++robots;
    }
  }
  row.robot_utilisation = robots > 0 && r.makespan > 0 ? robot_busy / (robots * r.makespan) : 0.0;
  row.solves = r.solves;
  return row;
}

void runSweep(const SweepSpec& spec, const std::vector<SweepKey>& todo,
              const std::function<void(const SweepKey&, SweepRow)>& on_row, const exec::ExecutorRegistry& registry) {
  checkSweep(spec, registry);
  std::vector<JobPlan> plans;
  for (const job::Job* job : spec.jobs) {
    JobPlan plan;
    plan.tree = jobTree(*job);
    plan.executor = registry.resolve(spec.executor, *job);
    plan.optimum = jobOptimum(*job).total;
    plans.push_back(std::move(plan));
  }
  for (const SweepKey& k : todo) {
    if (k.job >= spec.jobs.size() || k.policy >= spec.policies.size()) {
      throw std::invalid_argument("sweep: an episode outside the sweep was asked for");
    }
  }

  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;  // guards on_row and first_error
  std::exception_ptr first_error;
  auto work = [&] {
    while (!stop.load()) {
      if (spec.cancel != nullptr && spec.cancel->load()) break;
      const std::size_t n = next.fetch_add(1);
      if (n >= todo.size()) break;
      const SweepKey& key = todo[n];
      try {
        RunSpec run_spec;
        run_spec.job = spec.jobs[key.job];
        run_spec.tree = plans[key.job].tree;
        run_spec.policy = spec.policies[key.policy];
        run_spec.solver = spec.solver;
        run_spec.executor = plans[key.job].executor;
        run_spec.seed = key.seed;
        run_spec.time_limit = spec.time_limit;
        run_spec.cancel = spec.cancel;
        const auto t0 = std::chrono::steady_clock::now();
        RunResult result = run(run_spec, registry);
        SweepRow row = sweepRow(result, plans[key.job].optimum);
        row.wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        std::lock_guard<std::mutex> lock(mutex);
        if (!stop.load()) on_row(key, std::move(row));
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!first_error) first_error = std::current_exception();
        stop = true;
      }
    }
  };
  const int threads = std::max(1, std::min<int>(spec.threads, static_cast<int>(std::max<std::size_t>(1, todo.size()))));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (first_error) std::rethrow_exception(first_error);
  if (spec.cancel != nullptr && spec.cancel->load()) throw Interrupted();
}

}  // namespace workcell::episode
