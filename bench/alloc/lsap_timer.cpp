// Times our fast path (LsapSolver) and the benchmark's textbook reference on instance files written
// by lsap_vs_scipy.py, so that SciPy's linear_sum_assignment is measured on the same matrices.
//
//   workcell_lsap_timer [--min-repeat-time SEC] [--repeats N] FILE...
//
// A file holds rows and cols as little-endian int64, then rows * cols little-endian doubles, row
// major; rows are workers, cols are tasks, +inf marks an incapable pair. Each solve is timed as
// Python's timeit does: the loop count grows (1, 2, 5, 10, 20, ...) until one repeat lasts at least
// the minimum repeat time, then the fastest of the repeats, divided by the loop count, is reported.
// The alloc::Problem is built before timing. One tab-separated line per file:
//   FILE  rows  cols  status  ours_objective  ours_us  reference_objective  reference_us
// (reference_objective is "infeasible" when it finds no assignment of min(rows, cols) pairs).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "lsap_reference.hpp"
#include "workcell/alloc/problem.hpp"
#include "workcell/alloc/solver.hpp"

namespace {

using workcell::alloc::LsapSolver;
using workcell::alloc::Problem;
using workcell::alloc::Solution;
using workcell::bench::ReferenceAssignment;
using workcell::bench::referenceAssignment;

// a guard against a corrupt header asking for terabytes
constexpr std::int64_t kMaxSide = 100000;

/// One instance file, in the two forms the solvers take.
struct Instance {
  std::string path;
  int rows = 0;
  int cols = 0;
  std::vector<double> dense;  ///< rows x cols row-major, +inf = incapable.
  Problem problem{0, 0};      ///< Workers = rows, tasks = cols.
};

/// Bad input: the message names the file or argument.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

Instance readInstance(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open");
  std::int64_t header[2] = {0, 0};
  if (!in.read(reinterpret_cast<char*>(header), sizeof header)) {
    throw InputError(path + ": expected a 16-byte header (rows, cols as int64), the file is shorter");
  }
  const std::int64_t rows = header[0];
  const std::int64_t cols = header[1];
  if (rows < 0 || cols < 0 || rows > kMaxSide || cols > kMaxSide) {
    throw InputError(path + ": header gives " + std::to_string(rows) + " x " + std::to_string(cols) +
                     ", expected sides in 0.." + std::to_string(kMaxSide));
  }
  Instance instance;
  instance.path = path;
  instance.rows = static_cast<int>(rows);
  instance.cols = static_cast<int>(cols);
  const auto count = static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
  instance.dense.resize(count);
  const auto bytes = static_cast<std::streamsize>(count * sizeof(double));
  if (!in.read(reinterpret_cast<char*>(instance.dense.data()), bytes)) {
    throw InputError(path + ": expected " + std::to_string(count) + " doubles after the header (" +
                     std::to_string(rows) + " x " + std::to_string(cols) + "), the file is shorter");
  }
  if (in.peek() != std::ifstream::traits_type::eof()) {
    throw InputError(path + ": trailing bytes after " + std::to_string(count) + " doubles");
  }

  instance.problem = Problem(instance.rows, instance.cols);
  for (int i = 0; i < instance.rows; ++i) {
    for (int j = 0; j < instance.cols; ++j) {
      const double c =
          instance.dense[static_cast<std::size_t>(i) * static_cast<std::size_t>(cols) + static_cast<std::size_t>(j)];
      if (c == std::numeric_limits<double>::infinity()) {
        instance.problem.setCapable(i, j, false);
      } else if (std::isfinite(c) && c >= 0) {
        instance.problem.setCost(i, j, c);
      } else {
        throw InputError(path + ": entry (" + std::to_string(i) + ", " + std::to_string(j) + ") is " +
                         std::to_string(c) + ", expected a finite cost >= 0 or +inf (incapable)");
      }
    }
  }
  return instance;
}

/// Fastest seconds per call of fn, timeit-style: loops 1, 2, 5, 10, ... until a repeat lasts minRepeatSeconds.
template <typename Fn>
double bestSecondsPerCall(Fn&& fn, double minRepeatSeconds, int repeats) {
  using Clock = std::chrono::steady_clock;
  const auto timeLoops = [&](long loops) {
    const auto start = Clock::now();
    for (long k = 0; k < loops; ++k) fn();
    return std::chrono::duration<double>(Clock::now() - start).count();
  };
  fn();  // warm caches and the allocator
  long loops = 1;
  double best = 0;
  for (long scale = 1;; scale *= 10) {
    bool enough = false;
    for (const long step : {1L, 2L, 5L}) {
      loops = step * scale;
      best = timeLoops(loops);
      if (best >= minRepeatSeconds) {
        enough = true;
        break;
      }
    }
    if (enough) break;
  }
  for (int r = 1; r < repeats; ++r) best = std::min(best, timeLoops(loops));
  return best / static_cast<double>(loops);
}

// keeps the optimiser from dropping a solve whose result is unused
volatile double gSink = 0;

struct Options {
  double min_repeat_s = 0.05;
  int repeats = 5;
  std::vector<std::string> files;
};

Options parseArguments(int argc, char** argv) {
  Options options;
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    const auto value = [&]() -> std::string {
      if (k + 1 >= argc) throw InputError(arg + ": expected a value after it");
      return argv[++k];
    };
    if (arg == "--min-repeat-time") {
      const std::string text = value();
      char* end = nullptr;
      options.min_repeat_s = std::strtod(text.c_str(), &end);
      if (end == text.c_str() || *end != '\0' || !(options.min_repeat_s > 0) || !std::isfinite(options.min_repeat_s)) {
        throw InputError("--min-repeat-time: expected seconds > 0, got '" + text + "'");
      }
    } else if (arg == "--repeats") {
      const std::string text = value();
      char* end = nullptr;
      const long repeats = std::strtol(text.c_str(), &end, 10);
      if (end == text.c_str() || *end != '\0' || repeats < 1 || repeats > 1000) {
        throw InputError("--repeats: expected an integer in 1..1000, got '" + text + "'");
      }
      options.repeats = static_cast<int>(repeats);
    } else if (arg == "-h" || arg == "--help") {
      std::printf("usage: workcell_lsap_timer [--min-repeat-time SEC] [--repeats N] FILE...\n");
      std::exit(EXIT_SUCCESS);
    } else if (!arg.empty() && arg[0] == '-') {
      throw InputError(arg + ": unknown option (expected --min-repeat-time, --repeats or a file)");
    } else {
      options.files.push_back(arg);
    }
  }
  if (options.files.empty()) throw InputError("no instance file given");
  return options;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<Instance> instances;
  Options options;
  // read every file first, so bad input stops the run before any line is printed
  try {
    options = parseArguments(argc, argv);
    for (const auto& file : options.files) instances.push_back(readInstance(file));
  } catch (const InputError& e) {
    std::fprintf(stderr, "workcell_lsap_timer: %s\n", e.what());
    return 2;
  }

  const LsapSolver solver;
  for (const Instance& instance : instances) {
    const Solution solution = solver.solve(instance.problem);
    const ReferenceAssignment reference = referenceAssignment(instance.rows, instance.cols, instance.dense);
    const double oursSeconds = bestSecondsPerCall([&] { gSink = solver.solve(instance.problem).objective; },
                                                  options.min_repeat_s, options.repeats);
    const double referenceSeconds =
        bestSecondsPerCall([&] { gSink = referenceAssignment(instance.rows, instance.cols, instance.dense).cost; },
                           options.min_repeat_s, options.repeats);
    char referenceObjective[40] = "infeasible";
    if (reference.feasible) std::snprintf(referenceObjective, sizeof referenceObjective, "%.17g", reference.cost);
    std::printf("%s\t%d\t%d\t%s\t%.17g\t%.3f\t%s\t%.3f\n", instance.path.c_str(), instance.rows, instance.cols,
                std::string(toString(solution.status)).c_str(), solution.objective, oursSeconds * 1e6,
                referenceObjective, referenceSeconds * 1e6);
    std::fflush(stdout);
  }
  return 0;
}
