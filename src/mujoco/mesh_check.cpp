// The checks a mesh file's bytes need before MuJoCo 2.2.2 reads them.
#include "workcell/mujoco/mesh_check.hpp"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <locale>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace workcell::mujoco {

std::string meshProblem(const std::string& bytes, const std::string& path) {
  if (bytes.empty()) return "is empty";
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".obj") return {};
  // MuJoCo 2.2.2 trusts an OBJ's face indices (one out of range reads past its vertices): check them all
  std::istringstream in(bytes);
  in.imbue(std::locale::classic());
  std::string line;
  long vertices = 0, faces = 0;
  int number = 0;
  std::vector<long> pending;  // positive indices, checked against the final vertex count
  std::vector<int> pending_line;
  while (std::getline(in, line)) {
    ++number;
    if (line.size() < 2 || (line[1] != ' ' && line[1] != '\t')) continue;
    std::istringstream ls(line.substr(2));
    ls.imbue(std::locale::classic());
    if (line[0] == 'v') {
      double x = 0, y = 0, z = 0;
      if (!(ls >> x >> y >> z) || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
        return "line " + std::to_string(number) + ": a vertex needs three finite numbers";
      }
      ++vertices;
    } else if (line[0] == 'f') {
      std::string token;
      int corners = 0;
      while (ls >> token) {
        long index = 0;
        try {
          index = std::stol(token.substr(0, token.find('/')));
        } catch (const std::exception&) {
          return "line " + std::to_string(number) + ": face index '" + token + "' is not a number";
        }
        if (index == 0 || (index < 0 && -index > vertices)) {
          return "line " + std::to_string(number) + ": face index " + std::to_string(index) + " names no vertex";
        }
        if (index > 0) {
          pending.push_back(index);
          pending_line.push_back(number);
        }
        ++corners;
      }
      if (corners < 3) return "line " + std::to_string(number) + ": a face needs at least three vertices";
      if (++faces > 200000) return "has more than 200000 faces";
    }
  }
  for (std::size_t k = 0; k < pending.size(); ++k) {
    if (pending[k] > vertices) {
      return "line " + std::to_string(pending_line[k]) + ": face index " + std::to_string(pending[k]) + " names no vertex (" +
             std::to_string(vertices) + " vertices)";
    }
  }
  if (vertices < 4 || faces < 1) return "has " + std::to_string(vertices) + " vertices and " + std::to_string(faces) +
                                        " faces; expected a solid (at least 4 vertices)";
  return {};
}

}  // namespace workcell::mujoco
