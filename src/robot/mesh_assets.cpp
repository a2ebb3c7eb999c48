// Mesh files of an imported robot: lookup, format checks, ASCII STL conversion and VFS naming.
#include "fragments.hpp"
#include "mesh_assets.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <fstream>
#include <limits>
#include <locale>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "collada.hpp"
#include "workcell/mujoco/mjcf_text.hpp"

namespace workcell::robot::detail {
namespace fs = std::filesystem;

namespace {

std::string readBytes(const std::string& path, const std::string& model_file, const std::string& link) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(model_file + ": link '" + link + "': cannot read mesh file '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}


bool isBinaryStl(const std::string& bytes) {
  if (bytes.size() < 84) return false;
  std::uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 80, 4);
  return bytes.size() == 84 + 50 * static_cast<std::uint64_t>(n);
}

// the vertices of an ASCII STL, three per facet; empty when the text is not ASCII STL
std::vector<float> asciiStlVertices(const std::string& text) {
  std::istringstream in(text);
  in.imbue(std::locale::classic());
  std::string word;
  if (!(in >> word) || lower(word) != "solid") return {};
  std::vector<float> v;
  while (in >> word) {
    if (lower(word) != "vertex") continue;
    float x = 0, y = 0, z = 0;
    if (!(in >> x >> y >> z)) return {};
    v.insert(v.end(), {x, y, z});
  }
  if (v.empty() || v.size() % 9 != 0) return {};
  return v;
}

// binary STL with zero normals: MuJoCo computes its own
std::string binaryStl(const std::vector<float>& v) {
  const auto n = static_cast<std::uint32_t>(v.size() / 9);
  std::string out(84 + 50 * static_cast<std::size_t>(n), '\0');
  const char header[] = "workcell: converted from ASCII STL";
  std::memcpy(out.data(), header, sizeof(header) - 1);
  std::memcpy(out.data() + 80, &n, 4);
  for (std::uint32_t t = 0; t < n; ++t) {
    std::memcpy(out.data() + 84 + 50 * static_cast<std::size_t>(t) + 12, v.data() + 9 * static_cast<std::size_t>(t),
                36);
  }
  return out;
}

void grow(MeshBounds& b, bool& first, double x, double y, double z) {
  const double p[3] = {x, y, z};
  for (int k = 0; k < 3; ++k) {
    b.lo[static_cast<std::size_t>(k)] = first ? p[k] : std::min(b.lo[static_cast<std::size_t>(k)], p[k]);
    b.hi[static_cast<std::size_t>(k)] = first ? p[k] : std::max(b.hi[static_cast<std::size_t>(k)], p[k]);
  }
  first = false;
}

MeshBounds binaryStlBounds(const std::string& bytes) {
  MeshBounds b;
  bool first = true;
  std::uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 80, 4);
  for (std::uint32_t t = 0; t < n; ++t) {
    float f[9];
    std::memcpy(f, bytes.data() + 84 + 50 * static_cast<std::size_t>(t) + 12, sizeof(f));
    for (int k = 0; k < 3; ++k) grow(b, first, f[3 * k], f[3 * k + 1], f[3 * k + 2]);
  }
  return b;
}

MeshBounds objBounds(const std::string& text) {
  MeshBounds b;
  bool first = true;
  std::istringstream in(text);
  in.imbue(std::locale::classic());
  std::string line;
  while (std::getline(in, line)) {
    if (line.size() < 2 || line[0] != 'v' || (line[1] != ' ' && line[1] != '\t')) continue;
    std::istringstream ls(line.substr(2));
    ls.imbue(std::locale::classic());
    double x = 0, y = 0, z = 0;
    if (ls >> x >> y >> z) grow(b, first, x, y, z);
  }
  return b;
}

}  // namespace

namespace {

// a VFS name may not hold '/', and MuJoCo picks the reader by the (lower-case) extension
std::string safeBaseName(const std::string& path) {
  const fs::path p(path);
  std::string stem = p.stem().string();
  for (char& c : stem) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.') c = '_';
  }
  return stem + lower(p.extension().string());
}

}  // namespace

namespace {

// the <name> of a ROS package.xml, or empty when the file is not one
std::string packageName(const fs::path& manifest) {
  std::error_code ec;
  if (!fs::is_regular_file(manifest, ec) || fs::file_size(manifest, ec) > (1u << 20)) return {};
  std::ifstream in(manifest, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  const auto open = s.find("<name>");
  const auto close = open == std::string::npos ? std::string::npos : s.find("</name>", open);
  if (close == std::string::npos) return {};
  std::string name = s.substr(open + 6, close - open - 6);
  const auto first = name.find_first_not_of(" \t\r\n"), last = name.find_last_not_of(" \t\r\n");
  return first == std::string::npos ? std::string() : name.substr(first, last - first + 1);
}

// every package below a folder as ROS finds them: a folder holding a package.xml is a package under the
// name that file gives, and is not looked into further; hidden folders are skipped; bounded in depth and
// in folders visited
void crawlPackages(const fs::path& root, std::map<std::string, fs::path>& out) {
  constexpr int kMaxDepth = 8;
  constexpr int kMaxFolders = 20000;
  int visited = 0;
  std::vector<std::pair<fs::path, int>> stack{{root, 0}};
  while (!stack.empty() && visited < kMaxFolders) {
    const auto [dir, depth] = stack.back();
    stack.pop_back();
    ++visited;
    std::error_code ec;
    if (const std::string name = packageName(dir / "package.xml"); !name.empty()) {
      out.emplace(name, dir);  // the first of a name wins, as in ROS
      continue;
    }
    if (depth >= kMaxDepth) continue;
    std::vector<fs::path> kids;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string leaf = it->path().filename().string();
      if (!leaf.empty() && leaf[0] != '.' && it->is_directory(ec)) kids.push_back(it->path());
    }
    // sorted, pushed in reverse: folders are visited in name order, whatever the file system's order
    std::sort(kids.begin(), kids.end());
    for (auto k = kids.rbegin(); k != kids.rend(); ++k) stack.emplace_back(*k, depth + 1);
  }
}

// the packages of ROS_PACKAGE_PATH (its entries in order), crawled once per value of the variable
const std::map<std::string, fs::path>& rosPackages(const std::string& env) {
  static std::mutex mutex;
  static std::map<std::string, std::map<std::string, fs::path>> known;
  const std::lock_guard lock(mutex);
  if (auto it = known.find(env); it != known.end()) return it->second;
  std::map<std::string, fs::path> found;
  std::istringstream dirs(env);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    std::error_code ec;
    if (!dir.empty() && fs::is_directory(dir, ec)) crawlPackages(dir, found);
  }
  return known.emplace(env, std::move(found)).first->second;
}

// the package a model file lies in: the nearest folder above it with a package.xml naming `name`
std::optional<fs::path> ownPackage(const fs::path& model_dir, const std::string& name) {
  std::error_code ec;
  for (const fs::path& start : {fs::absolute(model_dir, ec), fs::weakly_canonical(model_dir, ec)}) {
    fs::path dir = start;
    for (int k = 0; k < 16 && !dir.empty(); ++k) {
      if (packageName(dir / "package.xml") == name) return dir;
      if (dir == dir.parent_path()) break;
      dir = dir.parent_path();
    }
  }
  return std::nullopt;
}

}  // namespace

std::string resolveMeshUri(const std::string& uri, const std::string& model_file, const std::string& link,
                           const std::map<std::string, std::string>& packages) {
  const fs::path model_dir = fs::path(model_file).parent_path();
  std::vector<std::string> searched;
  auto found = [](const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec);
  };
  const std::string pkg = "package://";
  const std::string file = "file://";
  if (uri.rfind(pkg, 0) == 0) {
    const std::string rest = uri.substr(pkg.size());
    const auto slash = rest.find('/');
    const std::string name = rest.substr(0, slash);
    const std::string relative = slash == std::string::npos ? "" : rest.substr(slash + 1);
    if (const auto it = packages.find(name); it != packages.end()) {
      searched.push_back(it->second);
      if (found(fs::path(it->second) / relative)) return (fs::path(it->second) / relative).lexically_normal().string();
    }
    // the package the model lies in, then ROS_PACKAGE_PATH's packages by their package.xml name, then
    // its folders that hold a folder NAME
    if (const auto own = ownPackage(model_dir, name)) {
      searched.push_back(own->string());
      if (found(*own / relative)) return (*own / relative).lexically_normal().string();
    }
    const char* env = std::getenv("ROS_PACKAGE_PATH");
    const auto& crawled = rosPackages(env != nullptr ? env : "");
    if (const auto it = crawled.find(name); it != crawled.end()) {
      searched.push_back(it->second.string());
      if (found(it->second / relative)) return (it->second / relative).lexically_normal().string();
    }
    std::istringstream dirs(env != nullptr ? env : "");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
      if (dir.empty()) continue;
      const fs::path root = fs::path(dir) / name;
      searched.push_back(root.string());
      std::error_code ec;
      if (fs::is_directory(root, ec) && found(root / relative)) return (root / relative).lexically_normal().string();
    }
    std::string list;
    for (const auto& s : searched) list += (list.empty() ? "" : ", ") + s;
    // appended piece by piece: GCC 12 warns falsely (-Wstringop-overflow) on a literal + a temporary here
    std::string why = model_file + ": link '" + link + "': mesh '" + uri + "' not found; package '" + name +
                      "' searched in " + (list.empty() ? "no folder" : list) +
                      " (model.packages, the package.xml above the model, then ROS_PACKAGE_PATH";
    if (env != nullptr) {
      why += '=';
      why += env;
    } else {
      why += " which is not set";
    }
    why += ')';
    throw std::runtime_error(why);
  }
  const std::string path = uri.rfind(file, 0) == 0 ? uri.substr(file.size()) : uri;
  const fs::path p = fs::path(path).is_absolute() ? fs::path(path) : model_dir / path;
  if (found(p)) return p.lexically_normal().string();
  throw std::runtime_error(model_file + ": link '" + link + "': mesh '" + uri + "' not found; searched " +
                           p.parent_path().lexically_normal().string());
}

MeshFormat meshFormat(const std::string& path) {
  const std::string ext = lower(fs::path(path).extension().string());
  if (ext == ".stl") return {true, "STL"};
  if (ext == ".obj") return {true, "OBJ"};
  if (ext == ".dae") return {false, "COLLADA"};
  return {false, ext.empty() ? "a file without extension" : "a '" + ext + "' file"};
}

MeshLibrary::MeshLibrary(std::string prefix, std::string model_file)
    : prefix_(std::move(prefix)), model_file_(std::move(model_file)) {}

std::string MeshLibrary::add(const std::string& path, const std::array<double, 3>& scale, const std::string& link) {
  if (meshFormat(path).name == "COLLADA") return addCollada(path, scale, link, true).front().first;
  const std::string key = path + "|" + mujoco::mjcf::vec3(scale[0], scale[1], scale[2]);
  if (const auto it = asset_by_key_.find(key); it != asset_by_key_.end()) return it->second;
  if (vfs_name_by_path_.count(path) != 0) return addAsset(path, path, scale);
  const std::string bytes = readBytes(path, model_file_, link);
  if (const std::string problem = mujoco::meshProblem(bytes, path); !problem.empty()) {
    throw std::runtime_error(model_file_ + ": link '" + link + "': mesh '" + path + "' " + problem);
  }
  std::string content = bytes;
  MeshBounds b;
  if (meshFormat(path).name == "STL") {
    if (!isBinaryStl(bytes)) {
      // MuJoCo 2.2.2 reads binary STL only
      const std::vector<float> v = asciiStlVertices(bytes);
      if (v.empty()) {
        throw std::runtime_error(model_file_ + ": link '" + link + "': mesh '" + path + "' is neither binary nor ASCII STL");
      }
      content = binaryStl(v);
    }
    b = binaryStlBounds(content);
  } else {
    b = objBounds(bytes);
  }
  addFile(path, path, bytes, std::move(content), b);
  return addAsset(path, path, scale);
}

std::vector<std::pair<std::string, std::optional<std::string>>> MeshLibrary::addCollada(
    const std::string& path, const std::array<double, 3>& scale, const std::string& link, bool merge) {
  const std::string bytes = readBytes(path, model_file_, link);
  std::vector<ColladaPart> parts;
  try {
    parts = readCollada(bytes, path, merge);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(model_file_ + ": link '" + link + "': " + e.what());
  }
  std::vector<std::pair<std::string, std::optional<std::string>>> out;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    // each part is a file of its own in the VFS: an OBJ named after the COLLADA file and its place in it
    // (appended, not "#" + a temporary: GCC 12 warns falsely on that with -O3)
    std::string key = path, stem = fs::path(path).stem().string();
    if (merge) {
      key += "#all";
    } else {
      key += '#';
      key += std::to_string(k);
      stem += '_';
      stem += std::to_string(k);
    }
    const std::string as_obj = (fs::path(path).parent_path() / (stem + ".obj")).string();
    if (vfs_name_by_path_.count(key) == 0) {
      if (const std::string problem = mujoco::meshProblem(parts[k].obj, as_obj); !problem.empty()) {
        throw std::runtime_error(model_file_ + ": link '" + link + "': mesh '" + path + "' " + problem);
      }
      const MeshBounds b = objBounds(parts[k].obj);
      addFile(key, as_obj, parts[k].obj, parts[k].obj, b);
    }
    out.emplace_back(addAsset(key, as_obj, scale), parts[k].rgba);
  }
  return out;
}

void MeshLibrary::addFile(const std::string& key, const std::string& named_as, const std::string& bytes,
                          std::string content, const MeshBounds& bounds) {
  // the hash of the bytes in the name makes the scene text change whenever a mesh file does
  std::ostringstream name;
  name << prefix_ << std::hex << std::setfill('0') << std::setw(16) << fnv1a64(bytes) << "_" << safeBaseName(named_as);
  file_bounds_[key] = bounds;
  const auto vfs = vfs_name_by_path_.emplace(key, name.str()).first;
  // the same bytes under the same base name from another folder are the same VFS file
  const bool known = std::any_of(files_.begin(), files_.end(),
                                 [&](const mujoco::VirtualFile& f) { return f.name == vfs->second; });
  if (!known) files_.push_back({vfs->second, std::move(content)});
}

std::string MeshLibrary::addAsset(const std::string& key, const std::string& named_as, const std::array<double, 3>& scale) {
  const std::string scale_text = mujoco::mjcf::vec3(scale[0], scale[1], scale[2]);
  const std::string asset_key = key + "|" + scale_text;
  if (const auto it = asset_by_key_.find(asset_key); it != asset_by_key_.end()) return it->second;
  std::string stem = fs::path(named_as).stem().string();
  for (char& c : stem) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') c = '_';
  }
  const int use = ++stem_uses_[stem];
  const std::string asset = prefix_ + "mesh_" + stem + (use > 1 ? "_" + std::to_string(use) : "");
  assets_ += "    <mesh name=\"" + asset + "\" file=\"" + vfs_name_by_path_.at(key) + "\" scale=\"" + scale_text + "\"/>\n";
  asset_by_key_[asset_key] = asset;
  bounds_[asset] = file_bounds_.at(key);
  return asset;
}

}  // namespace workcell::robot::detail
