// What the commands that run episodes share: parsing of their common options, their output folders,
// and the progress line.
#pragma once

#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>

#include "workcell/episode/run.hpp"
#include "workcell/job/job.hpp"
#include "workcell/report/output_folder.hpp"

namespace workcell::cli {

/// --seed: a whole number from 0 to 2^64 - 1, in decimal; anything else is an error.
std::uint64_t parseSeed(const std::string& text);

/// --size: WIDTHxHEIGHT, each from 16 to 4096.
std::pair<int, int> parseFrameSize(const std::string& text);

/// --overlay: none, compact or full.
exec::OverlayMode parseOverlayMode(const std::string& text);

/// An output folder of a command: `given`, or `fallback` when empty; the job's own files are protected.
report::OutputRequest outputRequest(const job::Job& job, const std::string& option, const std::string& given,
                                    const std::filesystem::path& fallback, bool force);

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
