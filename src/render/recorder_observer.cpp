#include "workcell/render/recorder_observer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "workcell/mujoco/handles.hpp"
#include "workcell/mujoco/scene_source.hpp"
#include "workcell/render/auto_camera.hpp"
#include "workcell/render/contact_sheet.hpp"
#include "workcell/render/frame_recorder.hpp"

namespace workcell::render {

namespace {

// the frame recorder as an episode observer: frames on a fixed grid of simulation time, rendered on
// the recorder's own thread, with simulation time and each worker's task overlaid
class RecorderObserver final : public exec::EpisodeObserver {
 public:
  RecorderObserver(mujoco::SceneSource& scene, const exec::RecorderSpec& spec)
      : scene_(scene), mode_(spec.overlay), dir_(spec.dir.string()), fps_(spec.fps) {
    RecorderOptions ro;
    ro.width = spec.width;
    ro.height = spec.height;
    ro.fps = spec.fps;
    ro.dir = spec.dir.string();
    ro.video = spec.video;
    if (spec.on_frame) ro.on_frame = [hook = spec.on_frame](const std::string& path) { hook(path); };
    if (spec.camera.rfind("free:", 0) == 0) {
      double v[6];
      char tail = 0;
      if (std::sscanf(spec.camera.c_str(), "free:%lf,%lf,%lf:%lf,%lf,%lf%c", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5],
                      &tail) != 6) {
        throw std::invalid_argument("--camera: expected a scene camera or free:x,y,z:tx,ty,tz, found '" + spec.camera +
                                    "'");
      }
      for (double c : v) {
        if (!std::isfinite(c)) {
          throw std::invalid_argument("--camera: the numbers of free:x,y,z:tx,ty,tz must be finite, found '" +
                                      spec.camera + "'");
        }
      }
      ro.camera.free = true;
      ro.camera.position = {v[0], v[1], v[2]};
      ro.camera.target = {v[3], v[4], v[5]};
    } else if (spec.camera == "auto") {
      ro.camera = startCamera(scene, spec.width, spec.height);
    } else {
      ro.camera.name = spec.camera;
    }
    try {
      recorder_ = std::make_unique<FrameRecorder>(scene.sceneModel(), ro);
    } catch (const std::exception& e) {
      throw std::invalid_argument(e.what());
    }
    scene_.addStepObserver([this](const mjData* d, double t) {
      if (recorder_->due(t)) recorder_->offer(d, t, overlay(t));
    });
  }
  void onStart(exec::Executor&) override { recorder_->offer(scene_.sceneData(), 0, overlay(0)); }
  std::vector<std::string> onEnd(exec::Executor&) override {
    const double t = scene_.sceneTime();
    recorder_->finish(scene_.sceneData(), t, overlay(t));
    // the sheet goes into the same staging folder as the frames, so it appears with them or not at all
    writeContactSheet(dir_, recorder_->framesWritten(), fps_);
    return {"  rendered " + std::to_string(recorder_->framesWritten()) + " frames and contact.png"};
  }

 private:
  // the auto camera is chosen once, from the state the episode starts in: a fixed view is calmer
  static CameraSpec startCamera(mujoco::SceneSource& scene, int width, int height) {
    const mjModel* m = scene.sceneModel();
    const mjData* live = scene.sceneData();
    mujoco::DataPtr d = mujoco::makeData(m);
    std::copy(live->qpos, live->qpos + m->nq, d->qpos);
    std::copy(live->mocap_pos, live->mocap_pos + 3 * m->nmocap, d->mocap_pos);
    std::copy(live->mocap_quat, live->mocap_quat + 4 * m->nmocap, d->mocap_quat);
    mj_kinematics(m, d.get());
    return autoCamera(m, d.get(), width, height);
  }
  std::string overlay(double t) const {
    switch (mode_) {
      case exec::OverlayMode::none:
        return {};
      case exec::OverlayMode::compact:
        return compactOverlay(t, scene_.activity());
      case exec::OverlayMode::full:
        return fullOverlay(t, scene_.activity());
    }
    return {};
  }
  mujoco::SceneSource& scene_;
  exec::OverlayMode mode_;
  std::string dir_;
  double fps_;
  std::unique_ptr<FrameRecorder> recorder_;
};

}  // namespace

std::string fullOverlay(double t, const std::string& activity) {
  char head[48];
  std::snprintf(head, sizeof head, "t = %.2f s\n", t);
  std::string out = head + activity;
  // a last newline would make mjr_overlay draw an empty line in its box
  while (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

std::string compactOverlay(double t, const std::string& activity) {
  char head[32];
  std::snprintf(head, sizeof head, "%.1f s", t);
  std::string out = head;
  // "name: task" lines; idle workers are left out, the rest share one line
  std::size_t start = 0;
  while (start < activity.size()) {
    const std::size_t end = std::min(activity.find('\n', start), activity.size());
    const std::string line = activity.substr(start, end - start);
    start = end + 1;
    const auto colon = line.find(": ");
    if (line.empty() || (colon != std::string::npos && line.substr(colon + 2) == "idle")) continue;
    out += "  " + line;
  }
  return out;
}

void registerFrameRecorder(exec::ExecutorRegistry& registry) {
  registry.setRecorder([](exec::Executor& executor, const exec::RecorderSpec& spec) {
    auto* scene = dynamic_cast<mujoco::SceneSource*>(&executor);
    if (scene == nullptr) throw std::invalid_argument("--render: rendering needs the physics executor");
    return std::make_unique<RecorderObserver>(*scene, spec);
  });
}

}  // namespace workcell::render
