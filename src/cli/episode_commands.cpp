#include "episode_commands.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <ext/stdio_filebuf.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>

#include "arguments.hpp"
#include "guard.hpp"
#include "run_support.hpp"
#include "workcell/alloc/availability_policy.hpp"
#include "workcell/bt/xml_writer.hpp"
#include "workcell/episode/episode.hpp"
#include "workcell/episode/nodes.hpp"
#include "workcell/episode/run.hpp"
#include "workcell/job/job.hpp"
#include "workcell/report/output_folder.hpp"
#include "workcell/report/run_report.hpp"
#include "workcell/report/text_channel.hpp"

namespace workcell::cli {

namespace fs = std::filesystem;

namespace {

struct RunArgs : EpisodeArgs {
  std::string job;
  std::string policies = "none,binary,remaining";
  std::string human_in;   // text channel: reports from this file ("-" = stdin)
  std::string human_out;  // text channel: task messages to this file ("-" = stdout)
  std::string render_dir;  // frames of the episode, when set
  double fps = 10;
  std::string size = "640x480";
  std::string camera = "auto";
  std::string overlay = "compact";
  std::string video;
};

// a file the text channel writes: a new file, a pipe or a device, never an existing file's content
void checkChannelOutput(const std::string& path, bool force) {
  std::error_code ec;
  const auto st = fs::status(path, ec);
  if (fs::is_regular_file(st) && fs::file_size(path, ec) > 0 && !force) {
    throw report::OutputRefused("--human-out '" + path + "': the file exists and is not empty; pass --force to "
                                "replace it, or name a new file");
  }
  if (fs::is_directory(st)) throw report::OutputRefused("--human-out '" + path + "': is a folder; expected a file");
}

// a file the text channel reads: an existing file, a pipe or a device, not a folder
void checkChannelInput(const std::string& path) {
  std::error_code ec;
  const auto st = fs::status(path, ec);
  if (!fs::exists(st)) throw std::invalid_argument("--human-in '" + path + "': no such file");
  if (fs::is_directory(st)) throw std::invalid_argument("--human-in '" + path + "': is a folder; expected a file of reports");
}

// removes a file this run created unless the run gets to keep it
class CreatedFile {
 public:
  void track(const fs::path& p) {
    std::error_code ec;
    if (!fs::exists(p, ec)) path_ = p;
  }
  void keep() { path_.clear(); }
  ~CreatedFile() {
    std::error_code ec;
    if (!path_.empty() && fs::is_regular_file(path_, ec)) fs::remove(path_, ec);
  }

 private:
  fs::path path_;
};

int run(const RunArgs& a) {
  checkOutGiven(a);
  if (!a.video.empty() && a.render_dir.empty() && a.executor == "nominal") {
    throw std::invalid_argument("--video: rendering needs the physics executor (a job with a physics workcell)");
  }
  const exec::OverlayMode overlay = parseOverlayMode(a.overlay);
  const job::Job job = job::loadJob(a.job);
  episode::RunSpec spec = runSpecOf(a, job, a.policy);
  const std::string name = folderName(job);
  // every destination is checked, and its staging folder made, before the episode starts
  report::OutputFolder out(outputRequest(job, "--out", a.out, fs::path("out") / name, a.force));
  std::optional<report::OutputFolder> frames;
  // the video is encoded beside its destination under a name of this run's, and moved in at the end
  fs::path video_staged;
  CreatedFile video_guard;
  if (!a.render_dir.empty() || !a.video.empty()) {
    exec::RecorderSpec rec = recorderSpec(a.fps, a.size, a.camera, overlay);
    frames.emplace(framesRequest(job, a.render_dir, a.force));
    rec.dir = frames->path();
    if (!a.video.empty()) {
      std::error_code ec;
      if (fs::exists(fs::symlink_status(a.video, ec)) && !a.force) {
        throw report::OutputRefused("--video '" + a.video + "': the file exists; pass --force to replace it");
      }
      if (fs::is_directory(fs::symlink_status(a.video, ec))) {
        throw report::OutputRefused("--video '" + a.video + "': is a folder; expected a file name ending in .mp4");
      }
      const fs::path video = a.video;
      video_staged = video.parent_path() / (".workcell-" + std::to_string(::getpid()) + "-" + video.filename().string());
      video_guard.track(video_staged);
      rec.video = video_staged.string();
    }
    spec.recorder = rec;
  }
  // the reports are read through a file descriptor the signal handler can end (see guard.hpp)
  std::unique_ptr<__gnu_cxx::stdio_filebuf<char>> in_buf;
  std::unique_ptr<std::istream> in_file;
  std::ofstream out_file;
  CreatedFile created;
  const std::ostream* human_out = nullptr;  // where the text channel writes, when there is one
  if (!a.human_in.empty()) {
    report::HumanChannel channel;
    if (a.human_in == "-") {
      channel.in = &std::cin;
      channel.interactive = isatty(STDIN_FILENO) != 0;
      setInterruptibleInput(STDIN_FILENO);
    } else {
      checkChannelInput(a.human_in);
      const int fd = ::open(a.human_in.c_str(), O_RDONLY | O_CLOEXEC);
      if (fd < 0) {
        throw std::invalid_argument("--human-in '" + a.human_in + "': cannot open the file: " + std::strerror(errno));
      }
      in_buf = std::make_unique<__gnu_cxx::stdio_filebuf<char>>(fd, std::ios::in);
      in_file = std::make_unique<std::istream>(in_buf.get());
      channel.in = in_file.get();
      setInterruptibleInput(fd);
    }
    channel.in_name = a.human_in == "-" ? "<stdin>" : a.human_in;
    if (!a.human_out.empty() && a.human_out != "-") {
      checkChannelOutput(a.human_out, a.force);
      created.track(a.human_out);
      out_file.open(a.human_out);
      if (!out_file) throw std::invalid_argument("--human-out '" + a.human_out + "': cannot open the file");
      channel.out = &out_file;
    } else {
      channel.out = &std::cout;
    }
    human_out = channel.out;
    spec.wrap = report::textChannelWrap(job, channel);
  } else if (!a.human_out.empty()) {
    throw std::invalid_argument("--human-out: goes with --human-in (the text channel)");
  }

  Progress progress(job.name + " (" + a.policy + ")");
  spec.on_advance = [&progress](double t) { progress(t); };
  const episode::RunResult r = episode::run(spec);
  if (cancelFlag().load()) throw episode::Interrupted();
  report::writeRunOutputs(r, out);
  out.commit();
  if (frames) frames->commit();
  if (!video_staged.empty()) {
    std::error_code ec;
    fs::rename(video_staged, a.video, ec);
    if (ec) throw report::WriteError("cannot move the video into " + a.video + ": " + ec.message());
    video_guard.keep();
  }
  created.keep();
  std::ostream& text = human_out == &std::cout ? std::cerr : std::cout;
  report::printRun(text, r);
  text << "wrote " << (out.destination() / "events.jsonl").string() << ", summary.json, gantt.svg";
  if (frames) text << "; frames in " << frames->destination().string();
  text << "\n";
  return r.success ? 0 : 1;
}

int compare(const RunArgs& a) {
  checkOutGiven(a);
  const std::vector<std::string> policies = parsePolicies(a.policies, true);
  const job::Job job = job::loadJob(a.job);
  report::OutputFolder out(outputRequest(job, "--out", a.out, fs::path("out") / (folderName(job) + "-compare"), a.force));
  std::vector<episode::RunResult> results;
  for (const auto& p : policies) {
    episode::RunSpec spec = runSpecOf(a, job, p);
    Progress progress(job.name + " (" + p + ")");
    spec.on_advance = [&progress](double t) { progress(t); };
    results.push_back(episode::run(spec));
  }
  if (cancelFlag().load()) throw episode::Interrupted();
  report::writeCompareOutputs(results, out);
  out.commit();
  report::printCompare(std::cout, results);
  std::cout << "wrote " << (out.destination() / "compare.csv").string() << ", gantt.svg\n";
  return 0;
}

int buildTree(const std::string& job_path, bool to_stdout, bool force) {
  const job::Job job = job::loadJob(job_path);
  const bt::TreeDocument tree = episode::standardTree(job);
  episode::checkTreeCoversJob(job, tree);
  episode::checkJobTree(job, tree);
  const std::string xml = episode::standardTreeXml(job);
  if (to_stdout) {
    std::cout << xml;
    return 0;
  }
  // tree.xml is the job's own file: replaced only when asked
  const fs::path file = job.dir / "tree.xml";
  std::error_code ec;
  if (fs::exists(file, ec) && !force) {
    throw report::OutputRefused("tree build: " + file.string() + " exists; pass --force to replace it, or --stdout");
  }
  report::replaceFileChecked(file, xml);
  std::cout << "wrote " << file.string() << "\n";
  return 0;
}

// JOB and the options run and compare share; `out` words --out, `policy` --policy (run only)
void addRunOptions(CLI::App& cmd, RunArgs& a, const std::string& out, const std::string& policy) {
  cmd.add_option("JOB", a.job, "job folder (holding job.yaml and tree.xml)")->required()->check(CLI::ExistingPath);
  EpisodeOptionHelp help;
  help.solver = "allocation solver (auto: the exact assignment fast path unless budgets)";
  help.time_limit = "simulated seconds after which an episode fails (default: 10 x the job's nominal length + 60)";
  help.out = out;
  help.policy = policy;
  addEpisodeOptions(cmd, a, help);
}

}  // namespace

void addEpisodeCommands(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();

  auto* run_cmd = app.add_subcommand("run", "Run one episode of a job and write events.jsonl, summary.json, gantt.svg");
  addRunOptions(*run_cmd, *args, "output folder (default out/FOLDER, FOLDER being the job folder's name)",
                "availability policy");
  run_cmd->add_option("--human-in", args->human_in,
                      "play the human workers over text: read their reports from FILE (- for stdin); nominal executor");
  run_cmd->add_option("--human-out", args->human_out, "where the human workers' task messages go (default stdout)");
  run_cmd->add_option("--render", args->render_dir, "render the physics episode to DIR/frame_000000.png, ...");
  run_cmd->add_option("--fps", args->fps, "frames per second of simulation time")
      ->check(finiteNumber() & CLI::Range(0.1, 1000.0))
      ->capture_default_str();
  run_cmd->add_option("--size", args->size, "frame size WIDTHxHEIGHT")->capture_default_str();
  run_cmd
      ->add_option("--camera", args->camera,
                   "auto (frames the whole cell from the people's side), a camera of the scene (overview, cam_left, "
                   "cam_right, cam_human), or free:x,y,z:tx,ty,tz")
      ->capture_default_str();
  run_cmd
      ->add_option("--overlay", args->overlay,
                   "text over the frames: none, compact (time and running tasks) or full (time and every worker)")
      ->capture_default_str();
  run_cmd->add_option("--video", args->video, "also encode FILE.mp4 with ffmpeg (frames go to --render or out/FOLDER-frames)");
  run_cmd->callback([args] { guarded([&] { return run(*args); }); });

  auto* cmp = app.add_subcommand("compare", "Run a job under several availability policies and compare them");
  addRunOptions(*cmp, *args, "output folder (default out/FOLDER-compare)", "");
  cmp->add_option("--policies", args->policies, "comma-separated policies")->capture_default_str();
  cmp->callback([args] { guarded([&] { return compare(*args); }); });

  // tree build sits with the other tree commands
  auto* tree = app.get_subcommand("tree");
  auto* build = tree->add_subcommand("build", "Generate JOB/tree.xml from JOB/job.yaml (the standard RoleAllocator + PAH shape)");
  auto job_path = std::make_shared<std::string>();
  auto to_stdout = std::make_shared<bool>(false);
  auto force = std::make_shared<bool>(false);
  build->add_option("JOB", *job_path, "job folder")->required()->check(CLI::ExistingPath);
  build->add_flag("--stdout", *to_stdout, "print the tree instead of writing JOB/tree.xml");
  build->add_flag("--force", *force, "replace an existing JOB/tree.xml");
  build->callback([job_path, to_stdout, force] { guarded([&] { return buildTree(*job_path, *to_stdout, *force); }); });
}

}  // namespace workcell::cli
