#include "physics_commands.hpp"

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "guard.hpp"
#include "robot_commands.hpp"
#include "workcell/episode/run.hpp"
#include "workcell/job/job.hpp"
#include "workcell/render/frame_recorder.hpp"
#include "workcell/render/recorder_observer.hpp"
#include "workcell/render/renderer.hpp"
#include "workcell/report/output_folder.hpp"
#include "workcell/robot/joint_planner.hpp"
#include "workcell/sim/physics_executor.hpp"
#include "workcell/sim/registration.hpp"

namespace workcell::cli {

namespace {

using Clock = std::chrono::steady_clock;

void registerPhysics(exec::ExecutorRegistry& registry) {
  sim::registerPhysicsExecutor(registry);
  render::registerFrameRecorder(registry);
}

// reads what the physics executor measured at the end of an episode
class PhysicsProbe final : public exec::EpisodeObserver {
 public:
  // the episode is timed from its first tick: building the workcell (compiling the scene) is not part of it
  void onStart(exec::Executor&) override { start = Clock::now(); }
  std::vector<std::string> onEnd(exec::Executor& executor) override {
    seconds = std::chrono::duration<double>(Clock::now() - start).count();
    if (auto* p = dynamic_cast<sim::PhysicsExecutor*>(&executor)) {
      steps = p->steps();
      timestep = p->model()->opt.timestep;
      physics_seconds = p->physicsSeconds();
    }
    return {};
  }
  long steps = 0;
  double timestep = 0;
  double physics_seconds = 0;
  Clock::time_point start;
  double seconds = 0;
};

episode::RunSpec physicsSpec(const job::Job& job) {
  episode::RunSpec spec;
  spec.job = &job;
  spec.executor = "physics";
  spec.cancel = &cancelFlag();
  return spec;
}

// the physics episode against a bare loop of mj_step on the same compiled model for as many steps
int benchPhysics(const std::string& job_path) {
  const job::Job job = job::loadJob(job_path);
  PhysicsProbe probe;
  episode::RunSpec spec = physicsSpec(job);
  spec.observers.push_back(&probe);
  const robot::PlanningTime planning_before = robot::planningTime();
  const episode::RunResult result = episode::run(spec);
  const robot::PlanningTime planning_after = robot::planningTime();
  const double episode_s = probe.seconds;
  const long steps = probe.steps;
  const double sim_s = steps * probe.timestep;

  sim::PhysicsExecutor bare(job);
  const auto t1 = Clock::now();
  for (long k = 0; k < steps; ++k) mj_step(bare.model(), bare.data());
  const double bare_s = std::chrono::duration<double>(Clock::now() - t1).count();

  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf("job %s: %s, %ld physics steps, %.2f s simulated\n", job.name.c_str(),
              result.success ? "success" : "FAILURE", steps, sim_s);
  std::printf("  physics episode (tree, allocation, control, IK, physics): %.3f s wall\n", episode_s);
  std::printf("  bare mj_step loop, same model, same steps:               %.3f s wall\n", bare_s);
  std::printf("  ratio episode / bare: %.2f (target < 1.3)\n", episode_s / bare_s);
  std::printf("  inside the episode: mj_step %.3f s, everything else %.3f s (%.0f%% of the physics)\n",
              probe.physics_seconds, episode_s - probe.physics_seconds,
              100 * (episode_s - probe.physics_seconds) / probe.physics_seconds);
  const double planning_s = planning_after.sequence_seconds - planning_before.sequence_seconds;
  const long queries = planning_after.planner_queries - planning_before.planner_queries;
  std::printf("  planning (IK, paths, the joint-space planner): %.3f s, %.1f%% of the episode (target <= 10%%); "
              "planner queries %ld, %.3f s\n",
              planning_s, 100 * planning_s / episode_s, queries,
              planning_after.planner_seconds - planning_before.planner_seconds);
  std::printf("  real-time factor of the episode: %.1f\n", sim_s / episode_s);
  std::printf("  peak memory: %.1f MB (target < 200 MB)\n", usage.ru_maxrss / 1024.0);
  return result.success ? 0 : 1;
}

// the default episode without rendering, with rendering, and rendering alone, in one run
int benchRender(const std::string& job_path, double fps, const std::string& size_text) {
  const auto size = render::parseSize(size_text);
  if (!size) throw std::invalid_argument("--size: expected WIDTHxHEIGHT between 16 and 4096, found '" + size_text + "'");
  const job::Job job = job::loadJob(job_path);
  const auto frames_dir =
      std::filesystem::temp_directory_path() / ("workcell_bench_render_" + std::to_string(::getpid()));
  std::filesystem::create_directories(frames_dir);
  exec::RecorderSpec rec;
  rec.dir = frames_dir;
  rec.fps = fps;
  rec.width = size->first;
  rec.height = size->second;

  // each episode is timed from its first tick to the end of the recorder's work, as the rendering
  // alone below is timed from its first frame to its last
  auto timeEpisode = [&](bool rendering) {
    PhysicsProbe probe;
    episode::RunSpec spec = physicsSpec(job);
    spec.observers.push_back(&probe);
    if (rendering) spec.recorder = rec;
    (void)episode::run(spec);
    return probe.seconds;
  };
  const double sim_alone = timeEpisode(false);
  const double both = timeEpisode(true);
  int frames = 0;
  // the frames only, not the contact sheet
  for (const auto& e : std::filesystem::directory_iterator(frames_dir))
    frames += e.path().filename().string().rfind("frame_", 0) == 0 ? 1 : 0;

  // rendering alone: the same number of frames of one state, rendered and written the same way
  sim::PhysicsExecutor still(job);
  render::RecorderOptions ro;
  ro.dir = frames_dir.string();
  ro.width = size->first;
  ro.height = size->second;
  ro.fps = fps;
  double render_alone = 0;
  {
    render::FrameRecorder recorder(still.model(), ro);
    const auto t0 = Clock::now();
    for (int k = 0; k < frames; ++k) recorder.offer(still.data(), k / fps, "bench");
    recorder.finish(still.data(), (frames - 1) / fps, "bench");
    render_alone = std::chrono::duration<double>(Clock::now() - t0).count();
  }
  std::filesystem::remove_all(frames_dir);
  const double larger = std::max(sim_alone, render_alone);
  std::printf("job %s, %d frames of %dx%d at %.1f fps of simulation time\n", job.name.c_str(), frames, size->first,
              size->second, fps);
  std::printf("  episode without rendering: %.3f s\n", sim_alone);
  std::printf("  rendering alone:           %.3f s (%.1f frames/s, PNGs written)\n", render_alone, frames / render_alone);
  std::printf("  episode with rendering:    %.3f s = %.2f x the larger of the two (target <= 1.2)\n", both,
              both / larger);
  return 0;
}

// the job's compiled model as MuJoCo saves it, and the mesh files it names beside it
int exportSceneCommand(const std::string& job_path, const std::string& out_text, bool force) {
  namespace fs = std::filesystem;
  const fs::path out(out_text);
  if (out.extension() != ".xml") {
    throw std::invalid_argument("scene export: --out " + out_text + ": expected a file name ending in .xml");
  }
  std::error_code ec;
  const fs::path dir = out.has_parent_path() ? out.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec)) {
    throw report::OutputRefused("scene export: " + dir.string() + " is not a folder; expected --out in an existing folder");
  }
  if (fs::exists(out, ec) && (!force || !fs::is_regular_file(out, ec))) {
    throw report::OutputRefused("scene export: " + out.string() + " exists; pass --force to replace it");
  }
  const job::Job job = job::loadJob(job_path);
  const sim::ExportedScene scene = sim::exportScene(job);
  // a mesh file beside it is written when absent, kept when it holds the same bytes, else refused:
  // another file of that name is not ours to replace
  std::vector<std::pair<fs::path, const std::string*>> meshes;
  for (const auto& f : scene.files) {
    const fs::path file = dir / fs::path(f.name).filename();
    if (fs::exists(file, ec)) {
      std::ifstream in(file, std::ios::binary);
      std::ostringstream held;
      held << in.rdbuf();
      if (held.str() != f.content) {
        throw report::OutputRefused("scene export: " + file.string() + " exists and differs from the mesh '" + f.name +
                                    "' the model names; expected --out in a folder without it");
      }
      continue;
    }
    meshes.emplace_back(file, &f.content);
  }
  // the model first, then its meshes; a failed write removes what this run wrote
  std::vector<fs::path> written;
  try {
    report::replaceFileChecked(out, scene.xml);
    written.push_back(out);
    for (const auto& [file, content] : meshes) {
      report::replaceFileChecked(file, *content);
      written.push_back(file);
    }
  } catch (...) {
    for (const auto& f : written) fs::remove(f, ec);
    throw;
  }
  std::cout << "wrote " << out.string();
  if (!meshes.empty()) std::cout << " and " << meshes.size() << (meshes.size() == 1 ? " mesh file" : " mesh files");
  std::cout << "\n";
  return 0;
}

}  // namespace

void addPhysics(CLI::App& app) {
  registerPhysics(episode::defaultRegistry());
  addRobotCommands(app);
  auto* bench = app.get_subcommand("bench");
  auto job_path = std::make_shared<std::string>("jobs/kitting");
  auto* physics_cmd = bench->add_subcommand("physics", "Wall time of a physics episode against a bare mj_step loop");
  physics_cmd->add_option("JOB", *job_path, "job folder with a physics workcell")->capture_default_str();
  physics_cmd->callback([job_path] { guarded([&] { return benchPhysics(*job_path); }); });
  auto render_job = std::make_shared<std::string>("jobs/kitting");
  auto render_fps = std::make_shared<double>(10);
  auto render_size = std::make_shared<std::string>("640x480");
  auto* render_cmd = bench->add_subcommand("render", "The default episode without rendering, with it, and rendering alone");
  render_cmd->add_option("JOB", *render_job, "job folder with a physics workcell")->capture_default_str();
  render_cmd->add_option("--fps", *render_fps, "frames per second of simulation time")
      ->check(CLI::Range(0.1, 1000.0))
      ->capture_default_str();
  render_cmd->add_option("--size", *render_size, "frame size")->capture_default_str();
  render_cmd->callback([render_job, render_fps, render_size] {
    guarded([&] { return benchRender(*render_job, *render_fps, *render_size); });
  });

  auto* scene = app.add_subcommand("scene", "The compiled MuJoCo model of a job's workcell");
  scene->require_subcommand(1);
  auto export_job = std::make_shared<std::string>();
  auto export_out = std::make_shared<std::string>();
  auto export_force = std::make_shared<bool>(false);
  auto* export_cmd = scene->add_subcommand(
      "export", "Write the job's compiled model as MuJoCo saves it (mj_saveLastXML), to open in MuJoCo's own tools");
  export_cmd->add_option("JOB", *export_job, "job folder with a physics workcell")->required()->check(CLI::ExistingPath);
  export_cmd->add_option("--out", *export_out, "the model file to write (FILE.xml)")->required();
  export_cmd->add_flag("--force", *export_force, "replace an existing FILE.xml");
  export_cmd->callback([export_job, export_out, export_force] {
    guarded([&] { return exportSceneCommand(*export_job, *export_out, *export_force); });
  });
}

}  // namespace workcell::cli
