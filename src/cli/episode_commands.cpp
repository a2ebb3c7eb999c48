#include "episode_commands.hpp"

#include <unistd.h>

#include <cmath>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "workcell/alloc/availability_policy.hpp"
#include "workcell/bt/errors.hpp"
#include "workcell/episode/episode.hpp"
#include "workcell/episode/nodes.hpp"
#include "workcell/episode/nominal_executor.hpp"
#include "workcell/episode/text_channel.hpp"
#include "workcell/job/job.hpp"
#include "workcell/report/gantt.hpp"
#ifdef WORKCELL_HAS_SIM
#include "workcell/render/frame_recorder.hpp"
#include "workcell/render/renderer.hpp"
#include "workcell/sim/physics_executor.hpp"
#endif

namespace workcell::cli {

namespace fs = std::filesystem;

namespace {

struct RunArgs {
  std::string job;
  std::string executor = "auto";
  std::string policy = "remaining";
  std::string solver = "auto";
  std::uint64_t seed = 0;
  std::string out;
  std::string policies = "none,binary,remaining";
  std::string human_in;   // text channel: reports from this file ("-" = stdin)
  std::string human_out;  // text channel: task messages to this file ("-" = stdout)
  std::string render_dir;  // frames of the episode, when set
  double fps = 10;
  std::string size = "640x480";
  std::string camera = "overview";
  std::string video;
};

std::string fmt(double v, int decimals = 1) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// a bad job, tree or argument: one line on stderr and exit code 2, nothing written
template <typename F>
void guarded(F&& f) {
  int code = 0;
  try {
    code = f();
  } catch (const job::JobError& e) {
    std::cerr << e.what() << "\n";
    code = 2;
  } catch (const bt::RuntimeError& e) {
    std::cerr << e.what() << "\n";
    code = 2;
  }
  throw CLI::RuntimeError(code);
}

// auto: the physics workcell when the job has one (robots with mounts), else the nominal executor
std::string executorFor(const RunArgs& a, const job::Job& job) {
  if (a.executor != "auto") return a.executor;
  for (const auto& w : job.workers) {
    if (w.mount) return "physics";
  }
  return "nominal";
}

episode::EpisodeOptions optionsOf(const RunArgs& a, const job::Job& job, const std::string& policy) {
  episode::EpisodeOptions o;
  o.policy = policy;
  o.solver = *alloc::parseSolverChoice(a.solver);
  o.seed = a.seed;
  o.executor = executorFor(a, job);
  return o;
}

// shows simulated time and the real-time factor on a terminal, a few times a second; silent otherwise
class Progress {
 public:
  explicit Progress(std::string label) : label_(std::move(label)), tty_(isatty(STDERR_FILENO) != 0) {}
  ~Progress() {
    if (shown_) std::fprintf(stderr, "\r%60s\r", "");
  }
  void operator()(double sim_time) {
    if (!tty_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    const double wall = std::chrono::duration<double>(now - start_).count();
    std::fprintf(stderr, "\r%s: %.1f s simulated, %.1fx real time   ", label_.c_str(), sim_time,
                 wall > 0 ? sim_time / wall : 0.0);
    shown_ = true;
  }

 private:
  std::string label_;
  bool tty_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_ = start_;
};

// runs one episode with the executor the options name, showing progress on a terminal
episode::EpisodeResult runOne(const job::Job& job, const bt::TreeDocument& tree, episode::EpisodeOptions o,
                              const RunArgs* text = nullptr) {
  if (text != nullptr && !text->human_in.empty()) {
    // a person (or a program) plays the human workers over text; robots run nominally
    if (o.executor != "nominal") throw job::JobError("--human-in: the text channel works with --executor nominal");
    std::ifstream in_file;
    std::ofstream out_file;
    if (text->human_in != "-") {
      in_file.open(text->human_in);
      if (!in_file) throw job::JobError(text->human_in + ":0: --human-in: cannot open the file");
    }
    if (!text->human_out.empty() && text->human_out != "-") {
      out_file.open(text->human_out);
      if (!out_file) throw job::JobError(text->human_out + ":0: --human-out: cannot open the file");
    }
    std::istream& in = text->human_in == "-" ? std::cin : in_file;
    std::ostream& out = text->human_out.empty() || text->human_out == "-" ? std::cout : out_file;
    auto channel = std::make_unique<episode::TextChannelExecutor>(
        job, std::make_unique<episode::NominalExecutor>(job, o.seed), in, out);
    return episode::runEpisode(job, tree, o, std::move(channel));
  }
  if (o.executor == "nominal") {
    if (text != nullptr && (!text->render_dir.empty() || !text->video.empty())) {
      throw job::JobError("--render/--video: rendering needs the physics executor (a job with a physics workcell)");
    }
    return episode::runEpisode(job, tree, o);
  }
  auto progress = std::make_shared<Progress>(job.name + " (" + o.policy + ")");
  o.on_advance = [progress](double t) { (*progress)(t); };
#ifdef WORKCELL_HAS_SIM
  std::unique_ptr<sim::PhysicsExecutor> physics;
  try {
    sim::PhysicsOptions po;
    po.seed = o.seed;
    physics = std::make_unique<sim::PhysicsExecutor>(job, po);
  } catch (const std::runtime_error& e) {
    throw job::JobError(std::string(e.what()));
  }
  const bool rendering = text != nullptr && (!text->render_dir.empty() || !text->video.empty());
  if (!rendering) return episode::runEpisode(job, tree, o, std::move(physics));

  // rendering: every check (camera, size, ffmpeg) happens here, before any simulation
  render::RecorderOptions ro;
  const auto size = render::parseSize(text->size);
  if (!size) throw job::JobError("--size: expected WIDTHxHEIGHT between 16 and 4096, found '" + text->size + "'");
  ro.width = size->first;
  ro.height = size->second;
  ro.fps = text->fps;
  if (text->camera.rfind("free:", 0) == 0) {
    // free:x,y,z:tx,ty,tz -- a camera at a position looking at a target
    double v[6];
    if (std::sscanf(text->camera.c_str(), "free:%lf,%lf,%lf:%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5]) != 6) {
      throw job::JobError("--camera: expected a scene camera or free:x,y,z:tx,ty,tz, found '" + text->camera + "'");
    }
    ro.camera.free = true;
    ro.camera.position = {v[0], v[1], v[2]};
    ro.camera.target = {v[3], v[4], v[5]};
  } else {
    ro.camera.name = text->camera;
  }
  ro.video = text->video;
  ro.dir = text->render_dir.empty() ? (fs::path("out") / (job.name + "-frames")).string() : text->render_dir;
  std::unique_ptr<render::FrameRecorder> recorder;
  try {
    recorder = std::make_unique<render::FrameRecorder>(physics->model(), ro);
  } catch (const std::exception& e) {
    throw job::JobError(e.what());
  }
  sim::PhysicsExecutor* ex = physics.get();
  auto overlay = [ex](double t) {
    char head[48];
    std::snprintf(head, sizeof head, "t = %.2f s\n", t);
    return head + ex->activity();
  };
  // frames are taken on a fixed grid of simulation time; the recorder renders them on its own thread
  ex->setStepObserver([recorder = recorder.get(), overlay](const mjData* d, double t) {
    if (recorder->due(t)) recorder->offer(d, t, overlay(t));
  });
  recorder->offer(ex->data(), 0, overlay(0));
  episode::Episode ep(job, tree, o, std::move(physics));
  ep.run();
  recorder->finish(ex->data(), ex->clock().now(), overlay(ex->clock().now()));
  std::cerr << "rendered " << recorder->framesWritten() << " frames into " << ro.dir
            << (ro.video.empty() ? "" : " and " + ro.video) << "\n";
  return ep.finish();
#else
  throw job::JobError("--executor physics: this build of workcell has no MuJoCo (WORKCELL_WITH_SIM=OFF)");
#endif
}

int run(const RunArgs& a) {
  const job::Job job = job::loadJob(a.job);
  const bt::TreeDocument tree = episode::loadJobTree(job);
  const episode::EpisodeOptions options = optionsOf(a, job, a.policy);
  const episode::EpisodeResult r = runOne(job, tree, options, &a);
  const fs::path out = a.out.empty() ? fs::path("out") / job.name : fs::path(a.out);
  episode::writeEpisodeOutputs(r, out);

  std::cout << job.name << ": " << (r.success ? "success" : "FAILURE") << ", makespan " << fmt(r.makespan)
            << " s (policy " << a.policy << ", solver " << a.solver << ", " << options.executor << " executor, seed "
            << a.seed << ")\n";
  if (!r.success) std::cout << "  failure: " << r.failure << "\n";
  std::cout << "  task           worker     start      end\n";
  for (const auto& t : r.summary["tasks"]) {
    char line[128];
    std::snprintf(line, sizeof line, "  %-14s %-8s %7.1f  %7.1f%s\n", t["task"].get<std::string>().c_str(),
                  t["worker"].get<std::string>().c_str(), t["start"].get<double>(), t["end"].get<double>(),
                  t.contains("failed") ? "  (failed)" : "");
    std::cout << line;
  }
  std::cout << "  " << r.summary["solves"].get<int>() << " allocation solves in "
            << fmt(r.summary["solve_time_ms"].get<double>(), 3) << " ms\n";
  if (r.summary.contains("parts_expected")) {
    std::cout << "  parts placed " << r.summary["parts_placed"].get<int>() << " of "
              << r.summary["parts_expected"].get<int>() << ", lost " << r.summary["parts_lost"].get<int>() << "\n";
  }
  std::cout << "wrote " << (out / "events.jsonl").string() << ", summary.json, gantt.svg\n";
  return r.success ? 0 : 1;
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

int compare(const RunArgs& a) {
  const std::vector<std::string> policies = splitList(a.policies);
  for (const auto& p : policies) {
    if (!alloc::makeAvailabilityPolicy(p)) {
      std::cerr << "--policies: unknown policy '" << p << "'; expected a comma-separated list of none, binary, remaining\n";
      return 2;
    }
  }
  if (policies.empty()) {
    std::cerr << "--policies: expected a comma-separated list of none, binary, remaining\n";
    return 2;
  }
  const job::Job job = job::loadJob(a.job);
  const bt::TreeDocument tree = episode::loadJobTree(job);
  std::vector<episode::EpisodeResult> results;
  for (const auto& p : policies) results.push_back(runOne(job, tree, optionsOf(a, job, p)));

  // the table: makespan, idle time per worker, solves
  std::ostringstream csv;
  csv << "policy,status,makespan,solves";
  for (const auto& w : job.workers) csv << ",idle_" << w.name;
  csv << "\n";
  std::cout << job.name << ": " << policies.size() << " policies, " << executorFor(a, job) << " executor, solver " << a.solver
            << ", seed " << a.seed << "\n";
  std::cout << "  policy      status   makespan  solves";
  for (const auto& w : job.workers) std::cout << "  idle " << w.name;
  std::cout << "\n";
  for (std::size_t k = 0; k < policies.size(); ++k) {
    const auto& r = results[k];
    char line[96];
    std::snprintf(line, sizeof line, "  %-10s  %-7s  %8.1f  %6d", policies[k].c_str(), r.success ? "success" : "FAILURE",
                  r.makespan, r.summary["solves"].get<int>());
    std::cout << line;
    csv << policies[k] << "," << (r.success ? "success" : "failure") << "," << r.makespan << ","
        << r.summary["solves"].get<int>();
    for (const auto& w : r.summary["workers"]) {
      std::snprintf(line, sizeof line, "  %7.1f", w["idle"].get<double>());
      std::cout << line;
      csv << "," << w["idle"].get<double>();
    }
    std::cout << "\n";
    csv << "\n";
  }
  std::vector<report::GanttPanel> panels;
  for (std::size_t k = 0; k < policies.size(); ++k) {
    report::GanttPanel p = results[k].gantt;
    p.title = "policy: " + policies[k];
    panels.push_back(std::move(p));
  }
  const fs::path out = a.out.empty() ? fs::path("out") / (job.name + "-compare") : fs::path(a.out);
  episode::writeFolderAtomically(out, [&](const fs::path& tmp) {
    std::ofstream(tmp / "compare.csv") << csv.str();
    std::ofstream(tmp / "gantt.svg") << report::ganttSvg(panels);
    for (std::size_t k = 0; k < policies.size(); ++k) {
      std::ofstream(tmp / ("summary-" + policies[k] + ".json")) << results[k].summary.dump(2) << "\n";
    }
  });
  std::cout << "wrote " << (out / "compare.csv").string() << ", gantt.svg\n";
  return 0;
}

int buildTree(const std::string& job_path, bool to_stdout) {
  const job::Job job = job::loadJob(job_path);
  const std::string xml = episode::standardTreeXml(job);
  episode::checkJobTree(job, bt::parseTreeText(xml, (job.dir / "tree.xml").string()));
  if (to_stdout) {
    std::cout << xml;
    return 0;
  }
  const fs::path file = job.dir / "tree.xml";
  const fs::path tmp = job.dir / ".tree.xml.tmp";
  std::ofstream(tmp) << xml;
  fs::rename(tmp, file);
  std::cout << "wrote " << file.string() << "\n";
  return 0;
}

void addRunOptions(CLI::App& cmd, RunArgs& a) {
  cmd.add_option("JOB", a.job, "job folder (holding job.yaml and tree.xml)")->required()->check(CLI::ExistingPath);
  cmd.add_option("--executor", a.executor,
                 "how tasks are executed (auto: physics when the job has a physics workcell, else nominal)")
      ->check(CLI::IsMember({"auto", "nominal", "physics"}))
      ->capture_default_str();
  cmd.add_option("--solver", a.solver, "allocation solver (auto: the exact assignment fast path unless budgets)")
      ->check(CLI::IsMember({"auto", "glpk", "lsap"}))
      ->capture_default_str();
  cmd.add_option("--seed", a.seed, "seed of the episode's random generator")->capture_default_str();
}

}  // namespace

void addEpisodeCommands(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();

  auto* run_cmd = app.add_subcommand("run", "Run one episode of a job and write events.jsonl, summary.json, gantt.svg");
  addRunOptions(*run_cmd, *args);
  run_cmd->add_option("--policy", args->policy, "availability policy")
      ->check(CLI::IsMember({"none", "binary", "remaining"}))
      ->capture_default_str();
  run_cmd->add_option("--out", args->out, "output folder (default out/NAME)");
  run_cmd->add_option("--human-in", args->human_in,
                      "play the human workers over text: read their reports from FILE (- for stdin); nominal executor");
  run_cmd->add_option("--human-out", args->human_out, "where the human workers' task messages go (default stdout)");
  run_cmd->add_option("--render", args->render_dir, "render the physics episode to DIR/frame_000000.png, ...");
  run_cmd->add_option("--fps", args->fps, "frames per second of simulation time")->check(CLI::Range(0.1, 1000.0))
      ->capture_default_str();
  run_cmd->add_option("--size", args->size, "frame size WIDTHxHEIGHT")->capture_default_str();
  run_cmd->add_option("--camera", args->camera, "a camera of the scene (overview, cam_left, cam_right, cam_human), or free:x,y,z:tx,ty,tz")
      ->capture_default_str();
  run_cmd->add_option("--video", args->video, "also encode FILE.mp4 with ffmpeg (frames go to --render or out/NAME-frames)");
  run_cmd->callback([args] { guarded([&] { return run(*args); }); });

  auto* cmp = app.add_subcommand("compare", "Run a job under several availability policies and compare them");
  addRunOptions(*cmp, *args);
  cmp->add_option("--policies", args->policies, "comma-separated policies")->capture_default_str();
  cmp->add_option("--out", args->out, "output folder (default out/NAME-compare)");
  cmp->callback([args] { guarded([&] { return compare(*args); }); });

  // tree build sits with the other tree commands
  auto* tree = app.get_subcommand("tree");
  auto* build = tree->add_subcommand("build", "Generate JOB/tree.xml from JOB/job.yaml (the standard RoleAllocator + PAH shape)");
  auto job_path = std::make_shared<std::string>();
  auto to_stdout = std::make_shared<bool>(false);
  build->add_option("JOB", *job_path, "job folder")->required()->check(CLI::ExistingPath);
  build->add_flag("--stdout", *to_stdout, "print the tree instead of writing JOB/tree.xml");
  build->callback([job_path, to_stdout] { guarded([&] { return buildTree(*job_path, *to_stdout); }); });
}

}  // namespace workcell::cli
