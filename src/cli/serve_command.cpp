#include "serve_command.hpp"

#include <stdlib.h>

#include <cctype>
#include <chrono>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <set>
#include <sstream>
#include <thread>

#include "arguments.hpp"
#include "workcell/alloc/availability_policy.hpp"
#include "workcell/alloc/solver.hpp"
#include "guard.hpp"
#include "run_support.hpp"
#include "workcell/episode/run.hpp"
#include "workcell/job/job.hpp"
#include "workcell/report/output_folder.hpp"
#include "workcell/report/run_report.hpp"
#include "workcell/serve/live_board.hpp"
#include "workcell/serve/live_executor.hpp"
#include "workcell/serve/server.hpp"

namespace workcell::cli {

namespace fs = std::filesystem;

namespace {

struct ServeArgs : EpisodeArgs {
  std::string job;
  int port = 8765;
  std::string bind = "127.0.0.1";
  std::string token;
  double speed = 1.0;
  std::string humans;
  std::string render_dir;
  double fps = 5;
  std::string size = "480x360";
  std::string camera = "auto";
  std::string overlay = "compact";
  double linger = -1;  // seconds to go on serving after the episode; < 0: until interrupted
};

// the human workers a person at the browser plays: each a human worker of the job, named once
std::set<std::string> browserPeople(const job::Job& job, const std::string& list) {
  std::set<std::string> people;
  if (list.empty()) return people;
  std::string humans;
  for (const auto& w : job.workers) {
    if (w.kind == job::WorkerKind::kHuman) humans += (humans.empty() ? "" : ", ") + w.name;
  }
  std::stringstream ss(list);
  for (std::string name; std::getline(ss, name, ',');) {
    const job::Worker* w = job.findWorker(name);
    if (w == nullptr || w->kind != job::WorkerKind::kHuman) {
      throw std::invalid_argument("--human: '" + name + "' is not a human worker of " + job.file.string() +
                                  "; expected a comma-separated list of: " + (humans.empty() ? "(none)" : humans));
    }
    if (!people.insert(name).second) throw std::invalid_argument("--human: '" + name + "' is named twice");
  }
  if (!list.empty() && list.back() == ',') throw std::invalid_argument("--human: the list ends with a comma");
  return people;
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// a private folder for the live view's frames when they are not kept (--render not given)
class ScratchFolder {
 public:
  ScratchFolder() {
    std::string tmpl = (fs::temp_directory_path() / "workcell-serve-XXXXXX").string();
    if (::mkdtemp(tmpl.data()) == nullptr) throw report::WriteError("cannot make a folder for the live view's frames");
    path_ = tmpl;
  }
  ~ScratchFolder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// the token as it goes into a URL's query
std::string percentEncoded(const std::string& text) {
  static const char* const kHex = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : text) {
    if (std::isalnum(c) != 0 || c == '-' || c == '_' || c == '.' || c == '~') {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += kHex[c >> 4U];
      out += kHex[c & 15U];
    }
  }
  return out;
}

// says where the page is once every input has been checked, just before the first tick
class Announce final : public exec::EpisodeObserver {
 public:
  explicit Announce(std::string line) : line_(std::move(line)) {}
  void onStart(exec::Executor&) override { std::cout << line_ << std::endl; }

 private:
  std::string line_;
};

int serve(const ServeArgs& a) {
  checkOutGiven(a);
  const exec::OverlayMode overlay = parseOverlayMode(a.overlay);
  const job::Job job = job::loadJob(a.job);
  const std::set<std::string> people = browserPeople(job, a.humans);
  const std::string executor = episode::defaultRegistry().resolve(a.executor, job);
  if (!people.empty() && executor != "nominal") {
    throw std::invalid_argument("--human: a person at the browser plays human workers of the nominal executor; in the "
                                "physics workcell the people are simulated (use --executor nominal)");
  }
  episode::RunSpec spec = runSpecOf(a, job, a.policy);
  // the live executor needs the limit, so it is set here rather than by run()
  if (spec.time_limit <= 0) spec.time_limit = episode::defaultTimeLimit(job);

  const std::string name = folderName(job);
  report::OutputFolder out(outputRequest(job, "--out", a.out, fs::path("out") / name, a.force));
  serve::LiveBoard board(job, people);
  std::optional<report::OutputFolder> frames;
  std::unique_ptr<ScratchFolder> scratch;
  if (executor == "physics") {
    exec::RecorderSpec rec = recorderSpec(a.fps, a.size, a.camera, overlay);
    if (!a.render_dir.empty()) {
      frames.emplace(framesRequest(job, a.render_dir, a.force));
      rec.dir = frames->path();
    } else {
      scratch = std::make_unique<ScratchFolder>();
      rec.dir = scratch->path();
    }
    rec.on_frame = [&board](const fs::path& frame) { board.setFrame(readFile(frame)); };
    spec.recorder = rec;
  } else if (!a.render_dir.empty()) {
    throw std::invalid_argument("--render: rendering needs the physics executor (a job with a physics workcell)");
  }
  const double speed = a.speed;
  spec.wrap = [&](std::unique_ptr<exec::Executor> inner) -> std::unique_ptr<exec::Executor> {
    return std::make_unique<serve::LiveExecutor>(job, std::move(inner), board, speed, spec.time_limit, &cancelFlag());
  };

  serve::ServerOptions so;
  so.bind = a.bind;
  so.port = a.port;
  so.token = a.token;
  serve::Server server(board, so);
  server.start();
  std::string url = "http://" + (a.bind.find(':') != std::string::npos ? "[" + a.bind + "]" : a.bind) + ":" +
                    std::to_string(server.port()) + "/";
  if (!a.token.empty()) url += "?token=" + percentEncoded(a.token);
  std::ostringstream line;
  line << "serving " << job.name << " at " << url << " (" << speed << "x real time";
  if (!people.empty()) {
    line << "; at the page you play";
    for (const auto& p : people) line << " " << p;
  }
  line << ")";
  Announce announce(line.str());
  spec.observers.push_back(&announce);

  Progress progress(job.name + " (serve)");
  spec.on_advance = [&progress](double t) { progress(t); };
  const episode::RunResult r = episode::run(spec);
  if (cancelFlag().load()) throw episode::Interrupted();
  board.absorb(r.events);
  board.finish(r);
  report::writeRunOutputs(r, out);
  out.commit();
  if (frames) frames->commit();
  report::printRun(std::cout, r);
  std::cout << "wrote " << (out.destination() / "events.jsonl").string() << ", summary.json, gantt.svg";
  if (frames) std::cout << "; frames in " << frames->destination().string();
  std::cout << std::endl;
  // the page goes on showing the end until the person is done looking
  if (a.linger != 0) {
    if (a.linger < 0) std::cout << "the episode has ended; the page stays up until Ctrl-C" << std::endl;
    const auto until = std::chrono::steady_clock::now() +
                       std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                           std::chrono::duration<double>(a.linger < 0 ? 3.2e7 : a.linger));
    while (!cancelFlag().load() && std::chrono::steady_clock::now() < until) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    clearCancel();  // Ctrl-C here ends the page, not the episode: its outputs are written
  }
  server.stop();
  return r.success ? 0 : 1;
}

}  // namespace

void addServeCommand(CLI::App& app) {
  auto a = std::make_shared<ServeArgs>();
  auto* cmd = app.add_subcommand(
      "serve", "Run one episode at a chosen pace and serve a page: the live view, the Gantt, the events, and a panel "
               "per person");
  cmd->add_option("JOB", a->job, "job folder (holding job.yaml and tree.xml)")->required()->check(CLI::ExistingPath);
  cmd->add_option("--port", a->port, "TCP port (0: any free one, printed)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  cmd->add_option("--bind", a->bind, "address to listen on; other than loopback needs --token")->capture_default_str();
  cmd->add_option("--token", a->token, "a secret every request must carry (Authorization: Bearer T, or ?token=T)");
  EpisodeOptionHelp help;
  help.time_limit = "simulated seconds after which the episode fails";
  help.policy = "availability policy";
  help.out = "output folder (default out/FOLDER), written as `run` writes it";
  addEpisodeOptions(*cmd, *a, help);
  cmd->add_option("--speed", a->speed, "simulated seconds per real second")
      ->check(finiteNumber() & CLI::Range(0.01, 1000.0))
      ->capture_default_str();
  cmd->add_option("--human", a->humans, "human workers a person plays at the page, NAME[,NAME] (nominal executor)");
  cmd->add_option("--render", a->render_dir, "also keep the live view's frames in DIR (physics)");
  cmd->add_option("--fps", a->fps, "frames of the live view per simulated second")
      ->check(finiteNumber() & CLI::Range(0.1, 60.0))
      ->capture_default_str();
  cmd->add_option("--size", a->size, "size of the live view, WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--camera", a->camera, "camera of the live view (as for run)")->capture_default_str();
  cmd->add_option("--overlay", a->overlay, "text over the live view: none, compact or full")->capture_default_str();
  cmd->add_option("--linger", a->linger, "seconds to go on serving once the episode ended (default: until Ctrl-C)")
      ->check(finiteNumber() & CLI::Range(-1.0, 1e6));
  cmd->callback([a] { guarded([&] { return serve(*a); }); });
}

}  // namespace workcell::cli
