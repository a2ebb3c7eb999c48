#pragma once

#include <CLI/CLI.hpp>

namespace workcell::cli {

/// Adds `workcell tree check|export|...` to the application.
void addTreeCommands(CLI::App& app);

}  // namespace workcell::cli
