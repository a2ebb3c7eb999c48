#include "arguments.hpp"

#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace workcell::cli {

namespace fs = std::filesystem;

const CLI::Validator& finiteNumber() {
  static const CLI::Validator finite(
      [](std::string& text) {
        try {
          std::size_t used = 0;
          const double v = std::stod(text, &used);
          if (used == text.size() && std::isfinite(v)) return std::string();
        } catch (const std::exception&) {
        }
        return "expected a finite number, found '" + text + "'";
      },
      "FINITE");
  return finite;
}

std::string folderName(const job::Job& job) {
  std::error_code ec;
  fs::path dir = fs::weakly_canonical(fs::absolute(job.dir), ec);
  if (ec) dir = fs::absolute(job.dir).lexically_normal();
  if (!dir.has_filename()) dir = dir.parent_path();
  const std::string name = dir.filename().string();
  return name.empty() ? "job" : name;
}

}  // namespace workcell::cli
