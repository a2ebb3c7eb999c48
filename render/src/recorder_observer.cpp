#include "workcell/render/recorder_observer.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "workcell/mujoco/scene_source.hpp"
#include "workcell/render/frame_recorder.hpp"

namespace workcell::render {

namespace {

// the frame recorder as an episode observer: frames on a fixed grid of simulation time, rendered on
// the recorder's own thread, with simulation time and each worker's task overlaid
class RecorderObserver final : public episode::EpisodeObserver {
 public:
  RecorderObserver(mujoco::SceneSource& scene, const episode::RecorderSpec& spec) : scene_(scene) {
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
  void onStart(episode::Executor&) override { recorder_->offer(scene_.sceneData(), 0, overlay(0)); }
  std::vector<std::string> onEnd(episode::Executor&) override {
    const double t = scene_.sceneTime();
    recorder_->finish(scene_.sceneData(), t, overlay(t));
    return {"  rendered " + std::to_string(recorder_->framesWritten()) + " frames"};
  }

 private:
  std::string overlay(double t) const {
    char head[48];
    std::snprintf(head, sizeof head, "t = %.2f s\n", t);
    return head + scene_.activity();
  }
  mujoco::SceneSource& scene_;
  std::unique_ptr<FrameRecorder> recorder_;
};

}  // namespace

void registerFrameRecorder(episode::ExecutorRegistry& registry) {
  registry.setRecorder([](episode::Executor& executor, const episode::RecorderSpec& spec) {
    auto* scene = dynamic_cast<mujoco::SceneSource*>(&executor);
    if (scene == nullptr) throw std::invalid_argument("--render: rendering needs the physics executor");
    return std::make_unique<RecorderObserver>(*scene, spec);
  });
}

}  // namespace workcell::render
