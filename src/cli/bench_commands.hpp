#pragma once

#include <CLI/CLI.hpp>

namespace workcell::cli {

/// Adds `workcell bench alloc`.
void addBenchCommands(CLI::App& app);

}  // namespace workcell::cli
