// What the commands that run episodes share: parsing of their common options, their output folders,
// and the progress line.
#pragma once

#include <unistd.h>

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "workcell/episode/run.hpp"
#include "workcell/job/job.hpp"
#include "workcell/report/output_folder.hpp"

namespace workcell::cli {

/// The options the commands that run episodes share (run, compare, serve, sweep), as given.
struct EpisodeArgs {
  std::string executor = "auto";
  std::string policy = "remaining";
  std::string solver = "auto";
  std::string seed = "0";
  double time_limit = 0;
  std::string out;
  bool out_given = false;  // --out was on the command line (an empty value is then an error)
  bool force = false;
};

/// How a command words the shared options; an empty text leaves the option out of the command.
struct EpisodeOptionHelp {
  std::string executor = "how tasks are executed (auto: physics when the job has a physics workcell, else nominal)";
  std::string solver = "allocation solver";
  std::string seed = "seed of the episode's random generator (0 to 2^64-1)";
  std::string time_limit;
  std::string policy;
  std::string out;
  std::string force = "replace an earlier workcell output of the same name";
};

/// Adds the shared options to a command, in one order, each with its one check.
void addEpisodeOptions(CLI::App& cmd, EpisodeArgs& args, const EpisodeOptionHelp& help);

/// --out given as '' is refused: an empty name is never the default folder by accident.
void checkOutGiven(const EpisodeArgs& args);

/// The RunSpec of the shared options with this job and policy; interrupted by the process's cancel flag.
episode::RunSpec runSpecOf(const EpisodeArgs& args, const job::Job& job, const std::string& policy);

/// The policies of --policies in the order given, each known and listed once. With
/// trailing_comma_ends, a comma at the very end closes the list instead of adding an empty item (compare
/// has always read "none,binary," as none and binary).
std::vector<std::string> parsePolicies(const std::string& text, bool trailing_comma_ends);

/// --seed: a whole number from 0 to 2^64 - 1, in decimal; anything else is an error.
std::uint64_t parseSeed(const std::string& text);

/// --size: WIDTHxHEIGHT, each from 16 to 4096.
std::pair<int, int> parseFrameSize(const std::string& text);

/// --overlay: none, compact or full.
exec::OverlayMode parseOverlayMode(const std::string& text);

/// An output folder of a command: `given`, or `fallback` when empty; the job's own files are protected.
report::OutputRequest outputRequest(const job::Job& job, const std::string& option, const std::string& given,
                                    const std::filesystem::path& fallback, bool force);

/// A recorder of frames at `fps` per simulated second, of --size `size`, through `camera`, with `overlay`;
/// where the frames go (its dir) is the caller's.
exec::RecorderSpec recorderSpec(double fps, const std::string& size, const std::string& camera,
                                   exec::OverlayMode overlay);

/// The output folder of the frames of --render: `given`, or out/FOLDER-frames after the job folder.
report::OutputRequest framesRequest(const job::Job& job, const std::string& given, bool force);

/// Shows simulated time and the real-time factor on a terminal, a few times a second; silent otherwise.
class Progress {
 public:
  explicit Progress(std::string label) : label_(std::move(label)), tty_(isatty(STDERR_FILENO) != 0) {}
  ~Progress() {
    if (shown_) std::fprintf(stderr, "\r%70s\r", "");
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

}  // namespace workcell::cli
