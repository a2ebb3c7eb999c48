#include "workcell/mujoco/compile.hpp"

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>

#include "workcell/mujoco/messages.hpp"

namespace workcell::mujoco {
namespace {

// MuJoCo's VFS keeps file names without their folder
std::string baseName(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// frees the VFS's file buffers whichever way the compile ends
struct VfsDeleter {
  void operator()(mjVFS* vfs) const noexcept {
    mj_deleteVFS(vfs);
    delete vfs;
  }
};

void addFile(mjVFS* vfs, const std::string& name, const std::string& content, const std::string& file) {
  const int rc = mj_makeEmptyFileVFS(vfs, name.c_str(), static_cast<int>(content.size()));
  if (rc == 2) throw CompileError(file, "two in-memory files are named '" + name + "'");
  if (rc != 0) throw CompileError(file, "the MuJoCo VFS has no room for '" + name + "'");
  const int idx = mj_findFileVFS(vfs, name.c_str());
  if (idx < 0) throw CompileError(file, "the MuJoCo VFS lost '" + name + "'");
  if (!content.empty()) std::memcpy(vfs->filedata[idx], content.data(), content.size());
}

}  // namespace

CompileError::CompileError(const std::string& file, const std::string& reason)
    : std::runtime_error("MuJoCo could not compile '" + file + "': " + reason), file_(file), reason_(reason) {}

namespace {

// the parser keeps its last model in a global (for mj_saveLastXML); one compile at a time
std::mutex& compileMutex() {
  static std::mutex compile_mutex;
  return compile_mutex;
}

using VfsPtr = std::unique_ptr<mjVFS, VfsDeleter>;

// the text as the main file of a new VFS, its extra files beside it; main gets the main file's VFS name
VfsPtr makeVfs(const std::string& xml, const std::string& file, const std::vector<VirtualFile>& extra, std::string& main) {
  main = baseName(file);
  if (main.empty()) main = "model.xml";
  if (main.size() >= mjMAXVFSNAME) throw CompileError(file, "the file name is too long for the MuJoCo VFS");
  // mjVFS is about 2 MB of fixed arrays: keep it off the stack
  VfsPtr vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  addFile(vfs.get(), main, xml, file);
  for (const auto& f : extra) addFile(vfs.get(), baseName(f.name), f.content, file);
  return vfs;
}

}  // namespace

std::string savedModelXml(const std::string& xml, const std::string& file, const std::vector<VirtualFile>& extra,
                          const std::function<void(mjModel*)>& adjust) {
  installMessageHandlers();
  std::string main;
  const VfsPtr vfs = makeVfs(xml, file, extra, main);
  // MuJoCo saves to a named file only: one in a private folder of the temporary folder (mkdtemp: no one
  // else's file or link can be there), read back and removed however this ends
  std::string pattern = (std::filesystem::temp_directory_path() / "workcell-saved-XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr) throw CompileError(file, "cannot make a private temporary folder to save it");
  struct Remove {
    std::filesystem::path folder;
    ~Remove() {
      std::error_code ec;
      std::filesystem::remove_all(folder, ec);
    }
  } const remove{pattern};
  const std::filesystem::path tmp = remove.folder / "model.xml";
  char err[2048] = "";
  std::string out;
  {
    const std::lock_guard lock(compileMutex());
    ModelPtr m(mj_loadXML(main.c_str(), vfs.get(), err, sizeof(err)));
    if (!m) throw CompileError(file, err[0] != '\0' ? err : "no reason given");
    if (adjust) adjust(m.get());
    err[0] = '\0';
    const int ok = mj_saveLastXML(tmp.string().c_str(), m.get(), err, sizeof(err));
    std::ifstream in(tmp, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    out = text.str();
    if (ok == 0 || out.empty()) {
      throw CompileError(file, std::string("MuJoCo could not save it: ") + (err[0] != '\0' ? err : "no reason given"));
    }
  }
  return out;
}

ModelPtr compileModel(const std::string& xml, const std::string& file, const std::vector<VirtualFile>& extra) {
  installMessageHandlers();
  std::string main;
  const VfsPtr vfs = makeVfs(xml, file, extra, main);
  char err[2048] = "";
  mjModel* m = nullptr;
  {
    const std::lock_guard lock(compileMutex());
    m = mj_loadXML(main.c_str(), vfs.get(), err, sizeof(err));
  }
  if (m == nullptr) throw CompileError(file, err[0] != '\0' ? err : "no reason given");
  // on success MuJoCo leaves a compiler warning, if any, in the error text
  if (err[0] != '\0') reportWarning("compiling '" + file + "': " + err);
  return ModelPtr(m);
}

}  // namespace workcell::mujoco
