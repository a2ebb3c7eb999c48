#pragma once

#include <CLI/CLI.hpp>

namespace workcell::cli {

/// Adds `workcell robot check MODEL`: imports a URDF or MJCF arm, prints its chain, limits, mass, tool
/// frame and reach, and with --mjcf writes the converted model (builds with MuJoCo only).
void addRobotCommands(CLI::App& app);

}  // namespace workcell::cli
