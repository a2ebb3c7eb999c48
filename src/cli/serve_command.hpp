#pragma once

#include <CLI/CLI.hpp>

namespace workcell::cli {

/// Adds `workcell serve`: one episode at a chosen pace, with a page for the people in the loop.
void addServeCommand(CLI::App& app);

}  // namespace workcell::cli
