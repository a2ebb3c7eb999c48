#pragma once

// What an observer of a MuJoCo episode (a frame recorder) may see of it, without knowing the executor.
#include <functional>
#include <string>

#include <mujoco/mujoco.h>

namespace workcell::mujoco {

/// An executor that simulates a MuJoCo model: its model, its live state, a hook after every physics
/// step, and a line per worker saying what it does (for overlays).
class SceneSource {
 public:
  virtual ~SceneSource() = default;
  /// The compiled model; it outlives the episode's observers.
  virtual const mjModel* sceneModel() const = 0;
  /// The live state.
  virtual const mjData* sceneData() const = 0;
  /// Called with the state and the time after every physics step; it must only read.
  using StepObserver = std::function<void(const mjData*, double)>;
  virtual void addStepObserver(StepObserver observer) = 0;
  /// What each worker is doing now, one line each ("left: kit_box").
  virtual std::string activity() const = 0;
  /// The simulated time now.
  virtual double sceneTime() const = 0;
};

}  // namespace workcell::mujoco
