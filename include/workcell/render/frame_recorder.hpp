#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <string>

#include <mujoco/mujoco.h>

#include "workcell/render/renderer.hpp"

namespace workcell::render {

/// What FrameRecorder writes and how.
struct RecorderOptions {
  std::string dir;          ///< output directory of frame_000000.png, ... (created if missing)
  int width = 640;          ///< image width in pixels, 16..4096
  int height = 480;         ///< image height in pixels, 16..4096
  double fps = 10;          ///< frames per simulated second, > 0
  CameraSpec camera;        ///< camera of every frame
  std::string video;        ///< .mp4 path encoded by ffmpeg (libx264), or empty for PNGs only
  std::size_t queue = 8;    ///< frames in flight between simulation and render thread, >= 1
  /// Called on the render thread with each frame's path once the file is complete.
  std::function<void(const std::string&)> on_frame;
};

/// Records simulation frames as PNGs (and optionally an mp4) on its own render thread.
///
/// The render thread owns its own OSMesa context, mjvScene and OffscreenRenderer. The simulation
/// thread only copies the state (time, qpos, qvel, act, ctrl, mocap, applied forces) into a
/// preallocated slot; the render thread runs mj_forward on it and renders, so rendering never
/// serialises the simulation. The model must outlive the recorder and must not change structurally.
/// offer()/finish() must be called from one thread (the simulation thread).
class FrameRecorder {
 public:
  /// Validates the options (ffmpeg on PATH first when video is requested, then size, fps, queue,
  /// camera), creates dir, and starts the render thread; throws std::runtime_error or
  /// std::invalid_argument on bad options, or rethrows the render thread's startup failure.
  FrameRecorder(const mjModel* model, RecorderOptions options);
  /// Finishes if finish() was not called: drains the queue, joins the thread, closes ffmpeg.
  ~FrameRecorder();
  FrameRecorder(const FrameRecorder&) = delete;
  FrameRecorder& operator=(const FrameRecorder&) = delete;

  /// True when a frame is due by t, so a caller builds the overlay only for the steps that need one.
  bool due(double t) const;
  /// Called after each physics step with the current time; queues every frame k with k/fps <= t
  /// not yet queued (blocks while the queue is full). Rethrows a render thread failure.
  void offer(const mjData* d, double t, const std::string& overlay);
  /// Queues the frames due by t, the last of them frame floor(t*fps) (so a run of duration t gives
  /// floor(t*fps)+1 frames), waits for the thread and closes ffmpeg; rethrows any failure.
  void finish(const mjData* d, double t, const std::string& overlay);
  /// Frames rendered and written so far.
  int framesWritten() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// True when an executable named `program` is found on PATH.
bool onPath(const std::string& program);

}  // namespace workcell::render
