#include "collada.hpp"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace workcell::robot::detail {

namespace {

// appends a mesh's triangles as OBJ lines, its vertices numbered after `base` earlier ones
void appendObj(const aiMesh& mesh, std::string& obj, unsigned& base) {
  char line[96];
  for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
    const aiVector3D& p = mesh.mVertices[v];
    std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", p.x, p.y, p.z);
    obj += line;
  }
  for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
    const aiFace& face = mesh.mFaces[f];
    if (face.mNumIndices != 3) continue;  // points and lines left by triangulation
    std::snprintf(line, sizeof line, "f %u %u %u\n", base + face.mIndices[0] + 1, base + face.mIndices[1] + 1,
                  base + face.mIndices[2] + 1);
    obj += line;
  }
  base += mesh.mNumVertices;
}

bool hasTriangles(const aiMesh& mesh) {
  for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
    if (mesh.mFaces[f].mNumIndices == 3) return true;
  }
  return false;
}

}  // namespace

std::vector<ColladaPart> readCollada(const std::string& bytes, const std::string& path, bool merge) {
  Assimp::Importer importer;
  // a URDF's mesh is in its link's axes whatever the file's up axis says; its unit still holds
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = importer.ReadFileFromMemory(
      bytes.data(), bytes.size(),
      aiProcess_Triangulate | aiProcess_PreTransformVertices | aiProcess_JoinIdenticalVertices |
          aiProcess_SortByPType | aiProcess_FindInvalidData,
      "dae");
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw std::runtime_error("COLLADA mesh '" + path + "' could not be read (" + importer.GetErrorString() + ")");
  }
  std::vector<ColladaPart> parts;
  unsigned base = 0;
  for (unsigned k = 0; k < scene->mNumMeshes; ++k) {
    const aiMesh& mesh = *scene->mMeshes[k];
    if (!hasTriangles(mesh)) continue;
    if (merge) {
      if (parts.empty()) parts.emplace_back();
      appendObj(mesh, parts.front().obj, base);
      continue;
    }
    ColladaPart part;
    unsigned own = 0;
    appendObj(mesh, part.obj, own);
    aiColor4D colour;
    if (mesh.mMaterialIndex < scene->mNumMaterials &&
        scene->mMaterials[mesh.mMaterialIndex]->Get(AI_MATKEY_COLOR_DIFFUSE, colour) == AI_SUCCESS) {
      char text[64];
      auto unit = [](float c) { return std::isfinite(c) ? std::fmin(1.0f, std::fmax(0.0f, c)) : 1.0f; };
      std::snprintf(text, sizeof text, "%.3g %.3g %.3g %.3g", unit(colour.r), unit(colour.g), unit(colour.b),
                    unit(colour.a) > 0 ? unit(colour.a) : 1.0f);
      part.rgba = text;
    }
    parts.push_back(std::move(part));
  }
  if (parts.empty()) throw std::runtime_error("COLLADA mesh '" + path + "' holds no triangles");
  return parts;
}

}  // namespace workcell::robot::detail
