#pragma once

// One compiled MuJoCo model per distinct scene for the whole process, so that episodes running on
// several threads share it instead of each compiling its own (about 50 ms a compile).
#include <cstddef>
#include <cstdint>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "workcell/sim/scene.hpp"

namespace workcell::sim {

/// A compiled scene shared, read-only, by every episode that runs it. MuJoCo 2.2.2 keeps state that an
/// episode changes in the model (eq_active and eq_data of the weld a person carries a part with), so an
/// episode simulates its own copy (copyModel()) and never this model.
class SharedScene {
 public:
  /// Takes a compiled scene (buffers sized, as compileScene() leaves it).
  explicit SharedScene(Scene scene) : scene_(std::move(scene)) {}
  /// The compiled model; nothing changes it after construction.
  const mjModel* model() const { return scene_.model.get(); }
  /// Per arm, same order as SceneSpec::arms.
  const std::vector<robot::UrdfArmMjcf>& arms() const { return scene_.arms; }
  /// Part body names, same order as SceneSpec::parts.
  const std::vector<std::string>& parts() const { return scene_.parts; }
  /// The full generated MJCF text, with its buffer sizes.
  const std::string& xml() const { return scene_.xml; }
  /// What importing the robot models warned of (repairs and fallbacks), one line each.
  const std::vector<std::string>& warnings() const { return scene_.warnings; }
  /// A private copy of the model for one episode: a memory copy (mj_copyModel), no compile, the same
  /// model bit for bit.
  ModelPtr copyModel() const;

 private:
  Scene scene_;
};

/// Compiled scenes by their generated MJCF text. Thread-safe: concurrent requests for one scene compile
/// it once while the others wait for it. Beyond `capacity` scenes the least recently used ready one is
/// dropped (episodes that hold it keep it alive).
class SceneCache {
 public:
  /// Keeps at most `capacity` (>= 1) compiled scenes.
  explicit SceneCache(std::size_t capacity = 32);
  SceneCache(const SceneCache&) = delete;
  SceneCache& operator=(const SceneCache&) = delete;

  /// The cache of the process, which the physics executor uses unless told otherwise.
  static SceneCache& global();

  /// The compiled scene of spec. Its text is generated on every call (files and string building, no
  /// MuJoCo) and compiled only when no scene of the same text is cached; throws what buildScene()
  /// throws, and a scene that failed to compile is not kept.
  std::shared_ptr<const SharedScene> get(const SceneSpec& spec);

  /// Compiles begun so far (a failed one counts).
  std::size_t compiles() const;
  /// Requests answered without a compile (including those that waited for another thread's).
  std::size_t hits() const;
  /// Scenes held now.
  std::size_t size() const;
  /// Drops every scene (those in use live on with their episodes); the counts stay.
  void clear();

 private:
  struct Entry {
    std::shared_future<std::shared_ptr<const SharedScene>> scene;
    std::uint64_t id = 0;        // which request compiles it
    std::uint64_t last_use = 0;  // for dropping the least recently used
  };
  void evict();  // with mutex_ held

  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::map<std::string, Entry> entries_;  // by the generated MJCF text
  std::uint64_t uses_ = 0;
  std::size_t compiles_ = 0;
  std::size_t hits_ = 0;
};

}  // namespace workcell::sim
