#include "run_support.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <vector>

#include "guard.hpp"

namespace workcell::cli {

namespace fs = std::filesystem;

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

}  // namespace workcell::cli
