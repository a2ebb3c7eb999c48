#pragma once

// COLLADA (.dae) meshes, which MuJoCo 2.2.2 cannot read, turned into OBJ text through Debian's Assimp.
#include <optional>
#include <string>
#include <vector>

namespace workcell::robot::detail {

/// One mesh of a COLLADA file as OBJ text, in metres (the file's <unit>) and in the file's own axes
/// (its <up_axis> is not applied, as ROS tools read a URDF's meshes), with its material's colour.
struct ColladaPart {
  std::string obj;                  ///< "v x y z" and "f a b c" lines
  std::optional<std::string> rgba;  ///< "r g b a" of the material's diffuse colour, when it has one
};

/// The meshes of a COLLADA file, each node's transform applied; with merge, all of them as one part
/// (without colour). Throws std::runtime_error naming the file when Assimp cannot read it or it holds no
/// triangles.
std::vector<ColladaPart> readCollada(const std::string& bytes, const std::string& path, bool merge);

}  // namespace workcell::robot::detail
