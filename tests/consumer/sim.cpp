// With the full install: builds the workcell scene from the installed models folder with one arm and names
// its cameras through render, so that every physics area of the package links and finds its data.
#include <cstdio>
#include "workcell/render/renderer.hpp"
#include "workcell/sim/scene.hpp"
int main() {
  workcell::sim::SceneSpec spec;
  spec.arms.push_back({.name = "left"});
  spec.models_dir = CONSUMER_MODELS_DIR;
  const auto scene = workcell::sim::buildScene(spec);
  std::printf("scene from %s: %d bodies, cameras %s\n", CONSUMER_MODELS_DIR, scene.model->nbody,
              workcell::render::cameraNames(scene.model.get()).c_str());
  return scene.model->nbody > 1 ? 0 : 1;
}
