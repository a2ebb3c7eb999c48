#pragma once

#include "workcell/episode/run.hpp"

namespace workcell::render {

/// Registers the frame recorder with the episode library: a RunSpec with a recorder then gets frames
/// of its episode (on a fixed grid of simulation time, rendered on the recorder's own thread, with the
/// time and each worker's task overlaid) from any executor that shows a MuJoCo scene
/// (mujoco::SceneSource). A bad camera, size or video setting is std::invalid_argument, before any step.
void registerFrameRecorder(episode::ExecutorRegistry& registry);

}  // namespace workcell::render
