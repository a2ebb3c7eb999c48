// Executors and observers by name, so that an episode never depends on the physics or the renderer.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "workcell/exec/executor.hpp"
#include "workcell/job/job.hpp"

namespace workcell::exec {

/// What the frames of an episode show over the scene: nothing, one or two short lines (the time and
/// the running tasks), or the time and every worker's task, one line each.
enum class OverlayMode { none, compact, full };

/// Frames of a physics episode: where, how often, how large, from which camera, with which overlay
/// (render provides the recorder).
struct RecorderSpec {
  std::filesystem::path dir;     ///< the folder the frames are written into (a fresh staging folder)
  double fps = 10;               ///< frames per simulated second
  int width = 640;
  int height = 480;
  std::string camera = "auto";  ///< auto (framed from the scene), a scene camera, or free:x,y,z:tx,ty,tz
  OverlayMode overlay = OverlayMode::compact;
  std::string video;             ///< also encode this .mp4 with ffmpeg when not empty
  /// Called on the recorder's thread with each frame's file once it is written (a live view reads it).
  std::function<void(const std::filesystem::path&)> on_frame;
};

/// Watches an episode from the outside: a frame recorder, say. Errors in its set-up are thrown before
/// any simulation; errors later end the episode with the error.
class EpisodeObserver {
 public:
  virtual ~EpisodeObserver() = default;
  /// Before the first tick.
  virtual void onStart(Executor& executor) { (void)executor; }
  /// After the episode ended (success or failure); the lines it returns go to the result's notes.
  virtual std::vector<std::string> onEnd(Executor& executor) {
    (void)executor;
    return {};
  }
};

/// What an executor factory gets.
struct ExecutorRequest {
  const job::Job& job;
  /// The episode's seed: every random draw of the episode is a function of it (see humanNormal).
  std::uint64_t seed;
};

/// Makes executors and recorders by name: episode registers "nominal", sim "physics", render the
/// recorder.
class ExecutorRegistry {
 public:
  using Factory = std::function<std::unique_ptr<Executor>(const ExecutorRequest&)>;
  using Suits = std::function<bool(const job::Job&)>;
  using RecorderFactory = std::function<std::unique_ptr<EpisodeObserver>(Executor&, const RecorderSpec&)>;

  /// Adds (or replaces) an executor; suits tells whether "auto" should pick it for a job.
  void add(const std::string& name, Factory factory, Suits suits = {});
  /// Sets the recorder that a run's recorder spec asks for.
  void setRecorder(RecorderFactory factory) { recorder_ = std::move(factory); }
  bool has(const std::string& name) const;
  /// The names, in registration order.
  std::vector<std::string> names() const;
  /// The names as a message lists them: "nominal, physics".
  std::string namesText() const;
  /// The executor "auto" stands for with this job (the first registered one that suits it, else the
  /// first registered), or name itself.
  std::string resolve(const std::string& name, const job::Job& job) const;
  /// Makes the executor; throws std::invalid_argument for an unknown name.
  std::unique_ptr<Executor> make(const std::string& name, const ExecutorRequest& request) const;
  /// Makes the recorder; throws std::invalid_argument when none is registered.
  std::unique_ptr<EpisodeObserver> makeRecorder(Executor& executor, const RecorderSpec& spec) const;

 private:
  struct Entry {
    std::string name;
    Factory factory;
    Suits suits;
  };
  std::vector<Entry> entries_;
  RecorderFactory recorder_;
};

}  // namespace workcell::exec
