// frames per second of the bare MuJoCo offscreen loop versus OffscreenRenderer::render, both at
// 640x480 on the two-arm workcell with the same cheap settings (no shadows, reflections, skybox,
// multisampling), so the ratio measures only the renderer's overhead (row flip, overlay, checks)
#include <benchmark/benchmark.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "workcell/mujoco/handles.hpp"
#include "workcell/render/renderer.hpp"
#include "workcell/sim/scene.hpp"

namespace {

constexpr int kW = 640;
constexpr int kH = 480;

/// The two-arm workcell, stepped a little so the arms are not at their exact initial pose.
struct BenchScene {
  workcell::sim::Scene scene;
  workcell::mujoco::DataPtr data;
  BenchScene() {
    workcell::sim::SceneSpec spec;
    spec.arms.push_back({"left", {-0.45, -0.3, 0.75}, std::numbers::pi / 2});
    spec.arms.push_back({"right", {0.45, -0.3, 0.75}, std::numbers::pi / 2});
    spec.parts.push_back({"cube", "cube1", {0.0, 0.0, 0.785}});
    scene = workcell::sim::buildScene(spec);
    data = workcell::mujoco::makeData(scene.model.get());
    for (int i = 0; i < 10; ++i) mj_step(scene.model.get(), data.get());
  }
};

BenchScene& benchScene() {
  static BenchScene s;
  return s;
}

void bareLoop(benchmark::State& state) {
  BenchScene& s = benchScene();
  workcell::mujoco::ModelPtr m(mj_copyModel(nullptr, s.scene.model.get()));
  m->vis.global.offwidth = std::max(m->vis.global.offwidth, kW);
  m->vis.global.offheight = std::max(m->vis.global.offheight, kH);
  m->vis.quality.offsamples = 0;
  std::vector<unsigned char> glBuffer(static_cast<std::size_t>(kW) * kH * 4);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (ctx == nullptr || !OSMesaMakeCurrent(ctx, glBuffer.data(), GL_UNSIGNED_BYTE, kW, kH)) {
    state.SkipWithError("OSMesa context failed");
    return;
  }
  mjvScene scn;
  mjv_defaultScene(&scn);
  mjv_makeScene(m.get(), &scn, 2000);
  scn.flags[mjRND_SHADOW] = 0;
  scn.flags[mjRND_REFLECTION] = 0;
  scn.flags[mjRND_SKYBOX] = 0;
  mjrContext con;
  mjr_defaultContext(&con);
  mjr_makeContext(m.get(), &con, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &con);
  mjvOption opt;
  mjv_defaultOption(&opt);
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FIXED;
  cam.fixedcamid = mj_name2id(m.get(), mjOBJ_CAMERA, "overview");
  std::vector<unsigned char> rgb(static_cast<std::size_t>(kW) * kH * 3);
  const mjrRect viewport{0, 0, kW, kH};
  for (auto _ : state) {
    mjv_updateScene(m.get(), s.data.get(), &opt, nullptr, &cam, mjCAT_ALL, &scn);
    mjr_render(viewport, &scn, &con);
    mjr_readPixels(rgb.data(), nullptr, viewport, &con);
    benchmark::DoNotOptimize(rgb.data());
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  mjr_freeContext(&con);
  mjv_freeScene(&scn);
  OSMesaDestroyContext(ctx);
}

void rendererLoop(benchmark::State& state, const char* overlay) {
  BenchScene& s = benchScene();
  workcell::render::OffscreenRenderer renderer(s.scene.model.get(), kW, kH);
  std::vector<unsigned char> rgb;
  for (auto _ : state) {
    renderer.render(s.data.get(), rgb, overlay);
    benchmark::DoNotOptimize(rgb.data());
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(bareLoop)->Name("BareMujocoLoop_640x480")->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK_CAPTURE(rendererLoop, overlay, "t = 0.020 s  frame 000000")->Name("OffscreenRenderer_640x480_overlay")->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK_CAPTURE(rendererLoop, plain, "")->Name("OffscreenRenderer_640x480")->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

BENCHMARK_MAIN();
