#pragma once

#include <CLI/CLI.hpp>

namespace workcell::cli {

/// `workcell sweep JOB... --policies ... --seeds ...` and `workcell sweep merge DIR...`.
void addSweepCommands(CLI::App& app);

}  // namespace workcell::cli
