#pragma once

// Compiling MJCF from memory through MuJoCo's virtual file system: no temporary files.
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "workcell/mujoco/handles.hpp"

namespace workcell::mujoco {

/// One in-memory file the model may refer to (an <include>, a mesh, a texture).
struct VirtualFile {
  std::string name;     ///< the name the MJCF uses for it, e.g. "arm.xml" or "meshes/base.stl"
  std::string content;  ///< its bytes
};

/// Thrown when MJCF text does not compile; what() names the file and gives MuJoCo's reason.
class CompileError : public std::runtime_error {
 public:
  /// `file` is the name the caller gave; `reason` is MuJoCo's message.
  CompileError(const std::string& file, const std::string& reason);
  /// The name the caller gave the text.
  const std::string& file() const noexcept { return file_; }
  /// MuJoCo's message alone.
  const std::string& reason() const noexcept { return reason_; }

 private:
  std::string file_;
  std::string reason_;
};

/// Compiles MJCF text held in memory. `file` names the text in error messages (a path is fine; the
/// model is placed at the VFS root under its base name, and `extra` files sit beside it by name).
/// A compiler warning on success goes to the current MessageScope. Thread-safe.
ModelPtr compileModel(const std::string& xml, const std::string& file,
                      const std::vector<VirtualFile>& extra = {});

/// Compiles as compileModel() does, lets `adjust` change the compiled model's options, and returns the
/// model as MuJoCo writes it (mj_saveLastXML: the parsed MJCF updated from the model), all under the
/// parser's lock. Throws CompileError when it does not compile or cannot be saved. Thread-safe.
std::string savedModelXml(const std::string& xml, const std::string& file, const std::vector<VirtualFile>& extra,
                          const std::function<void(mjModel*)>& adjust);

}  // namespace workcell::mujoco
