// IK time per solve for the shipped 6-joint arm and our 7-joint arm, from reachable random targets.
#include <benchmark/benchmark.h>

#include <random>

#include "workcell/robot/arm.hpp"
#include "workcell/sim/scene.hpp"

namespace {

namespace robot = workcell::robot;
using robot::Arm;

// one arm alone in the workcell scene, with its targets: tool poses of joint angles drawn within the
// limits, and seeds drawn the same way from another generator
struct IkCase {
  workcell::sim::Scene scene;
  std::unique_ptr<robot::Arm> arm;
  workcell::sim::DataPtr scratch;
  std::vector<workcell::robot::Pose> targets;
  std::vector<Eigen::VectorXd> seeds;

  explicit IkCase(const workcell::robot::RobotModelSpec& model) {
    workcell::sim::SceneSpec spec;
    spec.models_dir = WORKCELL_MODELS_DIR_FOR_BENCH;
    spec.arms.push_back({"bench", {-0.45, -0.3, 0.75}, M_PI / 2, model});
    scene = workcell::sim::buildScene(spec);
    arm = std::make_unique<robot::Arm>(scene.model.get(), scene.arms[0]);
    scratch.reset(mj_makeData(scene.model.get()));
    std::mt19937 rng(42), seed_rng(43);
    auto draw = [&](std::mt19937& g) {
      Eigen::VectorXd q(arm->dofs());
      for (int k = 0; k < arm->dofs(); ++k) {
        q[k] = std::uniform_real_distribution<double>(arm->lowerLimits()[k], arm->upperLimits()[k])(g);
      }
      return q;
    };
    for (int n = 0; n < 64; ++n) {
      targets.push_back(arm->forwardKinematics(scratch.get(), draw(rng)));
      seeds.push_back(draw(seed_rng));
    }
  }
};

void runIk(benchmark::State& state, const IkCase& c) {
  std::size_t n = 0;
  int solved = 0, tried = 0;
  for (auto _ : state) {
    const auto ik = c.arm->inverseKinematics(c.scratch.get(), c.targets[n], c.seeds[n]);
    benchmark::DoNotOptimize(ik.q.data());
    solved += ik.ok ? 1 : 0;
    ++tried;
    n = (n + 1) % c.targets.size();
  }
  state.counters["success_rate"] = tried > 0 ? static_cast<double>(solved) / tried : 0.0;
  state.counters["dofs"] = c.arm->dofs();
}

void BM_IkSixJoints(benchmark::State& state) {
  static const IkCase c{workcell::robot::RobotModelSpec{}};
  runIk(state, c);
}
BENCHMARK(BM_IkSixJoints)->Unit(benchmark::kMicrosecond);

void BM_IkSevenJoints(benchmark::State& state) {
  static const IkCase c = [] {
    workcell::robot::RobotModelSpec model;
    model.urdf = std::string(WORKCELL_MODELS_DIR_FOR_BENCH) + "/arm7.urdf";
    model.tool = "flange";
    model.gripper = workcell::robot::GripperMode::kWorkcell;
    return IkCase(model);
  }();
  runIk(state, c);
}
BENCHMARK(BM_IkSevenJoints)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
