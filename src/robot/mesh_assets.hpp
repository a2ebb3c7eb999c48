#pragma once

// Mesh files of an imported robot: finding them, checking MuJoCo can read them, naming them in the VFS.
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <utility>
#include <string>
#include <string_view>
#include <vector>

#include "workcell/hash.hpp"
#include "workcell/mujoco/compile.hpp"
#include "workcell/mujoco/mesh_check.hpp"

namespace workcell::robot::detail {


/// Resolves a URDF mesh URI (package://NAME/rest, file://path, absolute or relative to the model's folder)
/// to an existing file. Throws std::runtime_error naming model_file, the link, the URI and every folder
/// searched.
std::string resolveMeshUri(const std::string& uri, const std::string& model_file, const std::string& link,
                           const std::map<std::string, std::string>& packages);

/// The mesh formats MuJoCo 2.2.2 reads (binary STL, OBJ), or a name for one it cannot ("COLLADA").
struct MeshFormat {
  bool readable = false;
  std::string name;  ///< "STL", "OBJ", "COLLADA", or "a '.ext' file"
};

/// The format of a mesh file, from its extension.
MeshFormat meshFormat(const std::string& path);

/// Axis-aligned bounds of a mesh's vertices in its file's coordinates (unscaled).
struct MeshBounds {
  std::array<double, 3> lo{0, 0, 0};
  std::array<double, 3> hi{0, 0, 0};
};

/// The meshes one arm uses: one <mesh> asset per (file, scale), one VFS file per file.
class MeshLibrary {
 public:
  /// Asset names start with prefix; messages name model_file.
  MeshLibrary(std::string prefix, std::string model_file);

  /// Adds (once) the readable mesh at path with a scale and returns its asset name. ASCII STL files are
  /// converted to binary STL, which is all MuJoCo 2.2.2 reads. Throws naming the model file and link.
  /// A COLLADA file is read through Assimp and added as one OBJ of all its meshes.
  std::string add(const std::string& path, const std::array<double, 3>& scale, const std::string& link);

  /// Adds (once) the meshes of a COLLADA file, each an OBJ of its own (merge: one OBJ of them all), and
  /// returns each one's asset name with its material's colour ("r g b a") when it has one.
  std::vector<std::pair<std::string, std::optional<std::string>>> addCollada(const std::string& path,
                                                                            const std::array<double, 3>& scale,
                                                                            const std::string& link, bool merge);

  /// Bounds of the mesh added as asset (scale not applied).
  const MeshBounds& bounds(const std::string& asset) const { return bounds_.at(asset); }

  /// The <mesh> elements, one line each.
  const std::string& assets() const { return assets_; }

  /// The files the assets name.
  std::vector<mujoco::VirtualFile> takeFiles() { return std::move(files_); }

 private:
  // a mesh file's bytes (content: what MuJoCo gets) under key, named in the VFS after named_as
  void addFile(const std::string& key, const std::string& named_as, const std::string& bytes, std::string content,
               const MeshBounds& bounds);
  // a <mesh> asset of the file added under key at a scale, once per (key, scale)
  std::string addAsset(const std::string& key, const std::string& named_as, const std::array<double, 3>& scale);

  std::string prefix_;
  std::string model_file_;
  std::string assets_;
  std::vector<mujoco::VirtualFile> files_;
  std::map<std::string, std::string> vfs_name_by_path_;
  std::map<std::string, MeshBounds> file_bounds_;  // by path (a COLLADA part's: path#k)
  std::map<std::string, std::string> asset_by_key_;  // path + scale -> asset name
  std::map<std::string, MeshBounds> bounds_;         // by asset name
  std::map<std::string, int> stem_uses_;
};

}  // namespace workcell::robot::detail
