#pragma once

#include <string>

#include "workcell/exec/registry.hpp"

namespace workcell::render {

/// Registers the frame recorder with the episode library: a RunSpec with a recorder then gets frames
/// of its episode (on a fixed grid of simulation time, rendered on the recorder's own thread, with the
/// overlay RecorderSpec::overlay asks for) from any executor that shows a MuJoCo scene
/// (mujoco::SceneSource), and at the end DIR/contact.png (writeContactSheet). Camera "auto" is
/// autoCamera() of the episode's start state. A bad camera, size or video setting is
/// std::invalid_argument, before any step.
void registerFrameRecorder(exec::ExecutorRegistry& registry);

/// The full overlay: "t = 12.34 s", then the activity lines ("left: kit_box"), one per worker, with
/// no newline at the end.
std::string fullOverlay(double t, const std::string& activity);

/// The compact overlay: "12.3 s" and the workers that are not idle ("left: kit_box"), on one line
/// separated by double spaces (the renderer breaks it there when the image is too narrow).
std::string compactOverlay(double t, const std::string& activity);

}  // namespace workcell::render
