#include "run_support.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <vector>

#include "arguments.hpp"
#include "guard.hpp"
#include "workcell/alloc/availability_policy.hpp"
#include "workcell/alloc/solver.hpp"
#include "workcell/episode/sweep.hpp"

namespace workcell::cli {

namespace fs = std::filesystem;

void addEpisodeOptions(CLI::App& cmd, EpisodeArgs& a, const EpisodeOptionHelp& help) {
  if (!help.executor.empty()) cmd.add_option("--executor", a.executor, help.executor)->capture_default_str();
  if (!help.solver.empty()) {
    cmd.add_option("--solver", a.solver, help.solver)
        ->check(CLI::IsMember({"auto", "glpk", "lsap"}))
        ->capture_default_str();
  }
  if (!help.seed.empty()) cmd.add_option("--seed", a.seed, help.seed)->capture_default_str();
  if (!help.time_limit.empty()) {
    cmd.add_option("--time-limit", a.time_limit, help.time_limit)->check(finiteNumber() & CLI::Range(0.0, 1e9));
  }
  if (!help.policy.empty()) {
    cmd.add_option("--policy", a.policy, help.policy)
        ->check(CLI::IsMember(alloc::availabilityPolicyNames()))
        ->capture_default_str();
  }
  if (!help.out.empty()) {
    EpisodeArgs* args = &a;
    cmd.add_option("--out", a.out, help.out)->each([args](const std::string&) { args->out_given = true; });
  }
  if (!help.force.empty()) cmd.add_flag("--force", a.force, help.force);
}

void checkOutGiven(const EpisodeArgs& a) {
  if (a.out_given && a.out.empty()) throw std::invalid_argument("--out: expected a folder name, found ''");
}

episode::RunSpec runSpecOf(const EpisodeArgs& a, const job::Job& job, const std::string& policy) {
  episode::RunSpec spec;
  spec.job = &job;
  spec.policy = policy;
  spec.solver = *alloc::parseSolverChoice(a.solver);
  spec.executor = a.executor;
  spec.seed = parseSeed(a.seed);
  spec.time_limit = a.time_limit;
  spec.cancel = &cancelFlag();
  return spec;
}

std::vector<std::string> parsePolicies(const std::string& text, bool trailing_comma_ends) {
  if (text.empty()) throw std::invalid_argument("--policies: " + episode::policyListExpected());
  // every item between commas, empty ones included (so that "none,,wait" names its empty policy)
  std::vector<std::string> items;
  std::size_t from = 0;
  for (std::size_t comma = text.find(','); comma != std::string::npos; comma = text.find(',', from)) {
    items.push_back(text.substr(from, comma - from));
    from = comma + 1;
  }
  if (!(trailing_comma_ends && from == text.size())) items.push_back(text.substr(from));
  episode::checkPolicyNames(items);
  return items;
}

// a seed is a whole number from 0 to 2^64 - 1, written in decimal; anything else is an error
std::uint64_t parseSeed(const std::string& text) {
  const std::string expected = "--seed: expected a whole number from 0 to 18446744073709551615, found '" + text + "'";
  if (text.empty() || text.size() > 20 || text.find_first_not_of("0123456789") != std::string::npos) {
    throw std::invalid_argument(expected);
  }
  std::uint64_t v = 0;
  for (char c : text) {
    const std::uint64_t digit = static_cast<std::uint64_t>(c - '0');
    if (v > (std::numeric_limits<std::uint64_t>::max() - digit) / 10) throw std::invalid_argument(expected);
    v = v * 10 + digit;
  }
  return v;
}

// WIDTHxHEIGHT, each from 16 to 4096
std::pair<int, int> parseFrameSize(const std::string& text) {
  const std::string expected = "--size: expected WIDTHxHEIGHT, each from 16 to 4096, found '" + text + "'";
  const auto x = text.find('x');
  if (x == std::string::npos || x == 0 || x + 1 >= text.size() || x > 4 || text.size() - x - 1 > 4 ||
      text.find_first_not_of("0123456789x") != std::string::npos || text.find('x', x + 1) != std::string::npos) {
    throw std::invalid_argument(expected);
  }
  const int w = std::stoi(text.substr(0, x)), h = std::stoi(text.substr(x + 1));
  if (w < 16 || w > 4096 || h < 16 || h > 4096) throw std::invalid_argument(expected);
  return {w, h};
}

exec::OverlayMode parseOverlayMode(const std::string& text) {
  if (text == "none") return exec::OverlayMode::none;
  if (text == "compact") return exec::OverlayMode::compact;
  if (text == "full") return exec::OverlayMode::full;
  throw std::invalid_argument("--overlay: expected none, compact or full, found '" + text + "'");
}

report::OutputRequest outputRequest(const job::Job& job, const std::string& option, const std::string& given,
                                    const fs::path& fallback, bool force) {
  report::OutputRequest r;
  r.dir = given.empty() ? fallback : fs::path(given);
  r.option = option;
  r.force = force;
  r.command = commandLine();
  r.protected_paths = {job.dir, job.file};
  return r;
}

exec::RecorderSpec recorderSpec(double fps, const std::string& size, const std::string& camera,
                                   exec::OverlayMode overlay) {
  const auto [width, height] = parseFrameSize(size);
  exec::RecorderSpec rec;
  rec.fps = fps;
  rec.width = width;
  rec.height = height;
  rec.camera = camera;
  rec.overlay = overlay;
  return rec;
}

report::OutputRequest framesRequest(const job::Job& job, const std::string& given, bool force) {
  return outputRequest(job, "--render", given, fs::path("out") / (folderName(job) + "-frames"), force);
}

}  // namespace workcell::cli
