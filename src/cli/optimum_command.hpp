#pragma once

#include <CLI/CLI.hpp>

namespace workcell::cli {

/// `workcell optimum JOB`: the offline optimum of a job's groups at nominal durations, and each
/// policy's gap to it.
void addOptimumCommand(CLI::App& app);

}  // namespace workcell::cli
