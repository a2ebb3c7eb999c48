#include "workcell/sim/scene_cache.hpp"

#include <chrono>
#include <exception>
#include <iostream>
#include <utility>

#include "workcell/mujoco/handles.hpp"

namespace workcell::sim {

namespace {

bool ready(const std::shared_future<std::shared_ptr<const SharedScene>>& f) {
  return f.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
}

}  // namespace

ModelPtr SharedScene::copyModel() const { return mujoco::copyModel(model()); }

SceneCache::SceneCache(std::size_t capacity) : capacity_(capacity < 1 ? 1 : capacity) {}

SceneCache& SceneCache::global() {
  static SceneCache cache;
  return cache;
}

std::shared_ptr<const SharedScene> SceneCache::get(const SceneSpec& spec) {
  // the text is the key: it holds everything the compiled model depends on, the files' contents too
  SceneText text = generateScene(spec);
  std::promise<std::shared_ptr<const SharedScene>> promise;
  std::shared_future<std::shared_ptr<const SharedScene>> scene;
  std::uint64_t id = 0;
  {
    const std::lock_guard lock(mutex_);
    if (auto it = entries_.find(text.xml); it != entries_.end()) {
      it->second.last_use = ++uses_;
      ++hits_;
      scene = it->second.scene;
    } else {
      id = ++uses_;
      scene = promise.get_future().share();
      entries_.emplace(text.xml, Entry{scene, id, id});
      ++compiles_;
      evict();
    }
  }
  // another request compiles it, or has: wait outside the lock
  if (id == 0) return scene.get();

  std::string key = text.xml;
  try {
    auto compiled = std::make_shared<const SharedScene>(compileScene(std::move(text)));
    // what the import of a robot model repaired is said once per scene and process, not per episode
    for (const auto& w : compiled->warnings()) std::cerr << "workcell: warning: " << w << "\n";
    promise.set_value(compiled);
    return compiled;
  } catch (...) {
    // the waiting requests get the error too, and the next one tries again
    {
      const std::lock_guard lock(mutex_);
      if (auto it = entries_.find(key); it != entries_.end() && it->second.id == id) entries_.erase(it);
    }
    promise.set_exception(std::current_exception());
    throw;
  }
}

void SceneCache::evict() {
  while (entries_.size() > capacity_) {
    // the least recently used scene that is compiled; one being compiled is awaited by someone
    auto oldest = entries_.end();
    for (auto it = entries_.begin(); it != entries_.end(); ++it) {
      if (!ready(it->second.scene)) continue;
      if (oldest == entries_.end() || it->second.last_use < oldest->second.last_use) oldest = it;
    }
    if (oldest == entries_.end()) return;
    entries_.erase(oldest);
  }
}

std::size_t SceneCache::compiles() const {
  const std::lock_guard lock(mutex_);
  return compiles_;
}

std::size_t SceneCache::hits() const {
  const std::lock_guard lock(mutex_);
  return hits_;
}

std::size_t SceneCache::size() const {
  const std::lock_guard lock(mutex_);
  return entries_.size();
}

void SceneCache::clear() {
  const std::lock_guard lock(mutex_);
  entries_.clear();
}

}  // namespace workcell::sim
