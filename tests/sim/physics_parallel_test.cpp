// Physics episodes on several threads of one process: one compiled scene shared through the scene
// cache, each episode simulating its own copy of the model and its own data.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <latch>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "workcell/report/event_json.hpp"
#include "workcell/episode/run.hpp"
#include "workcell/sim/physics_executor.hpp"
#include "../support/physics_registry.hpp"
#include "workcell/sim/registration.hpp"
#include "workcell/sim/scene_cache.hpp"

namespace workcell::sim {
namespace {

const exec::ExecutorRegistry& registry() { return workcell::testing::physicsRegistry(); }

const job::Job& kitting() {
  static const job::Job job = job::loadJob(WORKCELL_JOBS_DIR "/kitting");
  return job;
}

// the kitting workcell in a shorter episode: the arms stage a part each at once, then the person picks
// up the cap and sets it down (a weld switched on and off in the model)
const job::Job& shortKitting() {
  static const job::Job job = [] {
    job::Job j = kitting();
    const std::vector<std::string> keep = {"stage_box", "stage_cube", "place_cap"};
    std::erase_if(j.tasks,
                  [&](const job::Task& t) { return std::find(keep.begin(), keep.end(), t.name) == keep.end(); });
    j.groups = {{"stage_box", "stage_cube"}, {"place_cap"}};
    return j;
  }();
  return job;
}

// one physics episode of the short kitting job, its event log as events.jsonl holds it
std::string kittingEvents(std::uint64_t seed) {
  episode::RunSpec spec;
  spec.job = &shortKitting();
  spec.tree = episode::standardTree(shortKitting());  // the job's tree.xml runs the tasks left out
  spec.executor = "physics";
  spec.seed = seed;
  const episode::RunResult r = episode::run(spec, registry());
  if (!r.success) throw std::runtime_error("seed " + std::to_string(seed) + ": " + r.failure());
  std::ostringstream out;
  report::writeEventsJsonl(r.events, out);
  return out.str();
}

// the event logs of episodes run at the same time, one thread each, started together
std::vector<std::string> concurrentKittingEvents(const std::vector<std::uint64_t>& seeds) {
  std::vector<std::string> events(seeds.size());
  std::vector<std::exception_ptr> errors(seeds.size());
  std::latch start(static_cast<std::ptrdiff_t>(seeds.size()));
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    threads.emplace_back([&, i] {
      start.arrive_and_wait();
      try {
        events[i] = kittingEvents(seeds[i]);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    });
  }
  for (auto& t : threads) t.join();
  for (const auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  return events;
}

// Tests that two episodes of different seeds run at the same time on two threads give, each, the event
// log of the same episode run alone.
TEST(ParallelPhysicsTest, DifferentSeedsOnTwoThreadsMatchTheirSoloRuns) {
  const std::string alone3 = kittingEvents(3);
  const std::string alone4 = kittingEvents(4);
  ASSERT_NE(alone3, alone4);  // the person's pace differs by seed, so the logs can tell the runs apart
  const auto together = concurrentKittingEvents({3, 4});
  EXPECT_EQ(together[0], alone3);
  EXPECT_EQ(together[1], alone4);
}

// Tests that two episodes of one seed run at the same time on two threads both give the event log of
// that episode run alone (the person carrying the cap in one never shows in the other).
TEST(ParallelPhysicsTest, SameSeedOnTwoThreadsMatchesTheSoloRun) {
  const std::string alone = kittingEvents(3);
  const auto together = concurrentKittingEvents({3, 3});
  EXPECT_EQ(together[0], alone);
  EXPECT_EQ(together[1], alone);
}

// Tests that two executors of one job compile its scene once (and the job check's bare template once),
// and that each simulates its own copy of the one compiled model.
TEST(SceneCacheTest, TwoExecutorsOfOneJobCompileTheSceneOnce) {
  SceneCache cache;
  PhysicsOptions options;
  options.scenes = &cache;
  const PhysicsExecutor first(kitting(), options);
  EXPECT_EQ(cache.compiles(), 2u);  // the bare template of checkJobBeforeScene, and the job's scene
  const PhysicsExecutor second(kitting(), options);
  EXPECT_EQ(cache.compiles(), 2u);
  EXPECT_EQ(cache.hits(), 2u);
  EXPECT_EQ(cache.size(), 2u);
  ASSERT_NE(first.model(), second.model());
  ASSERT_EQ(first.model()->nbuffer, second.model()->nbuffer);
  EXPECT_EQ(
      std::memcmp(first.model()->buffer, second.model()->buffer, static_cast<std::size_t>(first.model()->nbuffer)), 0);
  EXPECT_EQ(first.model()->njmax, second.model()->njmax);
}

// Tests that a person picking a part up switches its weld on in their own episode's model only: an
// executor made afterwards from the same cache, and one made before, still have every weld off.
TEST(SceneCacheTest, CarryingAPartChangesOnlyTheEpisodesOwnModel) {
  SceneCache cache;
  PhysicsOptions options;
  options.scenes = &cache;
  PhysicsExecutor carrying(kitting(), options);
  const PhysicsExecutor before(kitting(), options);
  auto activeWelds = [](const mjModel* m) {
    int n = 0;
    for (int e = 0; e < m->neq; ++e) n += m->eq_active[e] != 0 ? 1 : 0;
    return n;
  };
  ASSERT_EQ(activeWelds(carrying.model()), 0);
  ASSERT_FALSE(carrying.start("place_cap", "ana").has_value());
  while (activeWelds(carrying.model()) == 0 && carrying.progress("place_cap").state == exec::TaskState::kRunning) {
    carrying.advanceTo(carrying.nextEventTime());
  }
  ASSERT_EQ(activeWelds(carrying.model()), 1) << carrying.progress("place_cap").reason;
  const PhysicsExecutor after(kitting(), options);
  EXPECT_EQ(activeWelds(before.model()), 0);
  EXPECT_EQ(activeWelds(after.model()), 0);
  EXPECT_EQ(cache.compiles(), 2u);
}

// Tests that threads asking for one scene at the same time get one compiled scene, compiled once.
TEST(SceneCacheTest, ConcurrentRequestsForOneSceneCompileItOnce) {
  SceneCache cache;
  const SceneSpec spec;  // the bare workcell
  std::shared_ptr<const SharedScene> a, b;
  std::latch start(2);
  std::thread one([&] {
    start.arrive_and_wait();
    a = cache.get(spec);
  });
  std::thread two([&] {
    start.arrive_and_wait();
    b = cache.get(spec);
  });
  one.join();
  two.join();
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a, b);
  EXPECT_EQ(cache.compiles(), 1u);
  EXPECT_EQ(cache.hits(), 1u);
}

// Tests that the cache drops the least recently used scene beyond its capacity, and compiles it again
// when it is asked for later.
TEST(SceneCacheTest, LeastRecentlyUsedSceneIsDroppedBeyondCapacity) {
  SceneCache cache(1);
  SceneSpec bare;
  SceneSpec with_part;
  with_part.parts.push_back({"cube", "probe", {0.0, 0.0, 0.8}});
  const auto first = cache.get(bare);
  cache.get(with_part);
  EXPECT_EQ(cache.size(), 1u);
  const auto again = cache.get(bare);
  EXPECT_EQ(cache.compiles(), 3u);
  EXPECT_NE(first, again);
  // the scene an episode still holds outlives its eviction
  EXPECT_EQ(first->model()->nbody, again->model()->nbody);
}

// Tests that a scene MuJoCo rejects is reported with the template's name and not kept, so that the next
// request compiles it again.
TEST(SceneCacheTest, FailedCompileIsReportedAndNotKept) {
  char pattern[] = "/tmp/workcell_scene_cache_test_XXXXXX";
  const char* made = mkdtemp(pattern);
  ASSERT_NE(made, nullptr);
  const std::filesystem::path dir = made;
  {
    std::ofstream out(dir / "workcell.xml");
    out << "<mujoco><worldbody><!-- ARMS --><!-- PARTS --><geom type=\"nonsense\" size=\"1\"/></worldbody>"
           "<actuator><!-- ACTUATORS --></actuator><sensor><!-- SENSORS --></sensor></mujoco>\n";
  }
  SceneCache cache;
  SceneSpec spec;
  spec.models_dir = dir.string();
  for (int attempt = 1; attempt <= 2; ++attempt) {
    try {
      cache.get(spec);
      ADD_FAILURE() << "the broken template compiled";
    } catch (const std::runtime_error& e) {
      EXPECT_THAT(e.what(), ::testing::HasSubstr("MuJoCo failed to compile the scene built from '" +
                                                 (dir / "workcell.xml").string() + "'"));
    }
    EXPECT_EQ(cache.size(), 0u);
    EXPECT_EQ(cache.compiles(), static_cast<std::size_t>(attempt));
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace workcell::sim
