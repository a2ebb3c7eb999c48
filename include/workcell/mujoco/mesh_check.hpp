#pragma once

#include <string>

namespace workcell::mujoco {

/// What makes a mesh file's bytes unsafe to hand to MuJoCo 2.2.2 ("is empty", "line 9: face index 2000000000
/// names no vertex", ...), or empty when nothing does. OBJ files are checked line by line; `path` gives the
/// format by its extension.
std::string meshProblem(const std::string& bytes, const std::string& path);

}  // namespace workcell::mujoco
