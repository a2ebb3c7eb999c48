#pragma once

#include <CLI/CLI.hpp>

namespace workcell::cli {

/// Registers the physics executor and the frame recorder with the episode library, adds `workcell robot`, and adds
/// `workcell bench physics` and `workcell bench render` (builds with MuJoCo only).
void addPhysics(CLI::App& app);

}  // namespace workcell::cli
