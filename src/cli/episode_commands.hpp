#pragma once

#include <CLI/CLI.hpp>

namespace workcell::cli {

/// Adds `workcell run`, `workcell compare` and `workcell tree build`.
void addEpisodeCommands(CLI::App& app);

}  // namespace workcell::cli
