// The joint-space planner (RRT-Connect through OMPL) per query: the shipped arm in the shipped cell, 24
// queries whose direct joint path goes into a fixture, drawn by a fixed generator. Reports the median and
// the worst query time (ms), the median number of waypoints and the share of queries solved; the direct
// path's collision check of the same queries, timed in the same run, is the baseline.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <random>
#include <vector>

#include "workcell/robot/arm.hpp"
#include "workcell/robot/joint_planner.hpp"
#include "workcell/sim/scene.hpp"

namespace {

using namespace workcell::sim;
namespace robot = workcell::robot;

struct Cell {
  Scene scene;
  DataPtr data, scratch;
  std::unique_ptr<robot::Arm> arm;
  std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>> queries;
};

Cell& cell() {
  static Cell c = [] {
    Cell out;
    SceneSpec spec;
    spec.models_dir = WORKCELL_MODELS_DIR_FOR_BENCH;
    spec.arms.push_back({"left", {-0.45, -0.3, 0.75}, M_PI / 2});
    out.scene = buildScene(spec);
    out.data.reset(mj_makeData(out.scene.model.get()));
    out.scratch.reset(mj_makeData(out.scene.model.get()));
    mj_forward(out.scene.model.get(), out.data.get());
    out.arm = std::make_unique<robot::Arm>(out.scene.model.get(), out.scene.arms[0]);
    mj_copyData(out.scratch.get(), out.scene.model.get(), out.data.get());
    std::mt19937 rng(11);
    const Eigen::VectorXd lo = out.arm->lowerLimits(), hi = out.arm->upperLimits();
    auto draw = [&] {
      Eigen::VectorXd q(out.arm->dofs());
      for (int k = 0; k < out.arm->dofs(); ++k) q[k] = std::uniform_real_distribution<double>(lo[k], hi[k])(rng);
      return q;
    };
    while (out.queries.size() < 24) {
      const Eigen::VectorXd a = draw(), b = draw();
      if (out.arm->collisionAt(out.scratch.get(), a) || out.arm->collisionAt(out.scratch.get(), b)) continue;
      if (out.arm->pathCollision(out.scratch.get(), out.arm->planJointMove(a, b))) out.queries.emplace_back(a, b);
    }
    return out;
  }();
  return c;
}

void BM_PlannerPerQuery(benchmark::State& state) {
  Cell& c = cell();
  std::vector<double> ms;
  std::vector<double> waypoints;
  long solved = 0, queries = 0;
  for (auto _ : state) {
    for (const auto& [a, b] : c.queries) {
      const auto t0 = std::chrono::steady_clock::now();
      const robot::JointPlan plan = robot::planCollisionFree(*c.arm, c.scratch.get(), a, b);
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      benchmark::DoNotOptimize(plan.waypoints.data());
      solved += plan.ok() ? 1 : 0;
      if (plan.ok()) waypoints.push_back(static_cast<double>(plan.waypoints.size()));
      ++queries;
    }
  }
  std::sort(ms.begin(), ms.end());
  std::sort(waypoints.begin(), waypoints.end());
  state.counters["median_ms"] = ms[ms.size() / 2];
  state.counters["worst_ms"] = ms.back();
  state.counters["solved_share"] = static_cast<double>(solved) / static_cast<double>(queries);
  state.counters["median_waypoints"] = waypoints.empty() ? 0 : waypoints[waypoints.size() / 2];
}
BENCHMARK(BM_PlannerPerQuery)->Unit(benchmark::kMillisecond)->Iterations(3);

// the baseline: checking the same queries' direct paths, which every move does before it plans
void BM_DirectPathCheckPerQuery(benchmark::State& state) {
  Cell& c = cell();
  for (auto _ : state) {
    for (const auto& [a, b] : c.queries) {
      benchmark::DoNotOptimize(c.arm->pathCollision(c.scratch.get(), c.arm->planJointMove(a, b)));
    }
  }
}
BENCHMARK(BM_DirectPathCheckPerQuery)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
