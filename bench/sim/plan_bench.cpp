// Planning as an episode does it: the physics executor is built (not timed), then every robot's estimate
// of every task it may do is planned (timed), the allocator's costs with costs: estimate. The second
// argument also starts each task on its fastest arm and takes one physics step, in which every started
// task plans its primitives again from where its arm is. shortcuts:0 turns the reach envelope and the IK
// cache off (planning as it was), shortcuts:1 is the default; both run here, side by side, on the same
// jobs: tests/fixtures/ten-arms (ten arms that may all do all ten tasks) and jobs/kitting. Counters per
// pass: estimates, those planned (finite), those refused before any solve (unplanned: out of the reach
// envelope), and the IK solves asked for, solved, answered from the cache, refused inside IK (by the reach
// bound, or the envelope), those answered under the restart budget (ik_budgeted: a target no restart
// reached before, from a new seed) and their iterations; est_sum, the sum of the finite estimates, is the same in
// both modes.
#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <map>
#include <string>

#include "workcell/job/job.hpp"
#include "workcell/sim/physics_executor.hpp"

namespace {

using workcell::sim::PhysicsExecutor;
using workcell::sim::PhysicsOptions;

const workcell::job::Job& job(const std::string& folder) {
  static std::map<std::string, workcell::job::Job> jobs;
  auto it = jobs.find(folder);
  if (it == jobs.end()) {
    it = jobs.emplace(folder, workcell::job::loadJob(std::string(WORKCELL_SOURCE_DIR_FOR_BENCH) + "/" + folder)).first;
  }
  return it->second;
}

void plan(benchmark::State& state, const std::string& folder) {
  const workcell::job::Job& j = job(folder);
  PhysicsOptions options;
  options.reach_envelope = state.range(0) != 0;
  options.ik_cache = state.range(0) != 0;
  const bool start = state.range(1) != 0;
  long estimates = 0, planned = 0, unplanned = 0, requests = 0, hits = 0, refused = 0, iterations = 0, skipped = 0;
  double checksum = 0;  // the sum of the finite estimates: the same with and without the shortcuts
  for (auto _ : state) {
    state.PauseTiming();
    auto executor = std::make_unique<PhysicsExecutor>(j, options);
    const auto before = executor->ikCounts();
    state.ResumeTiming();
    std::map<std::string, std::pair<double, std::string>> fastest;  // per task: its shortest estimate, by whom
    for (const auto& t : j.tasks) {
      for (const auto& w : j.workers) {
        if (w.kind != workcell::job::WorkerKind::kRobot || !t.capable(w.name)) continue;
        const long asked = executor->ikCounts().requests;
        const double e = executor->estimate(t.name, w.name);
        ++estimates;
        // refused before planning: out of the reach envelope, no solve asked for
        if (!std::isfinite(e) && executor->ikCounts().requests == asked) ++unplanned;
        if (!std::isfinite(e)) continue;
        ++planned;
        checksum += e;
        auto& f = fastest.try_emplace(t.name, std::numeric_limits<double>::infinity(), "").first->second;
        if (e < f.first) f = {e, w.name};
      }
    }
    if (start) {
      // the group of the first task, each on its fastest arm that is free (an arm busy with another
      // task is skipped, as the allocator would)
      std::map<std::string, bool> busy;
      for (const auto& task : j.groups.front()) {
        auto f = fastest.find(task);
        if (f == fastest.end() || busy[f->second.second]) continue;
        if (!executor->start(task, f->second.second)) busy[f->second.second] = true;
      }
      executor->advanceTo(executor->model()->opt.timestep);
    }
    const auto& after = executor->ikCounts();
    requests += after.requests - before.requests;
    hits += after.hits - before.hits;
    refused += after.refused - before.refused;
    iterations += after.iterations - before.iterations;
    skipped += after.restarts_skipped - before.restarts_skipped;
    state.PauseTiming();
    executor.reset();
    state.ResumeTiming();
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["estimates"] = static_cast<double>(estimates) / n;
  state.counters["planned"] = static_cast<double>(planned) / n;
  state.counters["unplanned"] = static_cast<double>(unplanned) / n;
  state.counters["ik_asked"] = static_cast<double>(requests) / n;
  state.counters["ik_solved"] = static_cast<double>(requests - hits - refused) / n;
  state.counters["ik_cached"] = static_cast<double>(hits) / n;
  state.counters["ik_refused"] = static_cast<double>(refused) / n;
  state.counters["ik_iters"] = static_cast<double>(iterations) / n;
  state.counters["ik_budgeted"] = static_cast<double>(skipped) / n;
  state.counters["est_sum"] = checksum / n;
}

void shortcutsAndStart(benchmark::internal::Benchmark* b) {
  b->ArgNames({"shortcuts", "start"});
  for (int start : {0, 1}) {
    for (int shortcuts : {0, 1}) b->Args({shortcuts, start});
  }
  b->Unit(benchmark::kMillisecond)->UseRealTime();
}

void BM_PlanTenArms(benchmark::State& state) { plan(state, "tests/fixtures/ten-arms"); }
BENCHMARK(BM_PlanTenArms)->Apply(shortcutsAndStart);

void BM_PlanKitting(benchmark::State& state) { plan(state, "jobs/kitting"); }
BENCHMARK(BM_PlanKitting)->Apply(shortcutsAndStart);

}  // namespace

BENCHMARK_MAIN();
