#include "sim/robot/mesh_file.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <stdexcept>

namespace wmr {

void configure_mesh_importer(void* importer) {
  static_cast<Assimp::Importer*>(importer)->SetPropertyBool(
      AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
}

std::shared_ptr<const MeshPoints> read_mesh_points(const std::filesystem::path& file) {
  Assimp::Importer importer;
  configure_mesh_importer(&importer);
  const aiScene* scene =
      importer.ReadFile(file.string(), aiProcess_Triangulate | aiProcess_PreTransformVertices |
                                           aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (scene == nullptr) {
    // Not the importer's own message: it can quote the file's first bytes, and the
    // file may be anything a URDF names.
    throw std::runtime_error("not a mesh assimp can read");
  }
  auto out = std::make_shared<MeshPoints>();
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      if (mesh->mFaces[f].mNumIndices == 3) ++out->triangles;
    }
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      out->points.emplace_back(p.x, p.y, p.z);
    }
  }
  if (out->triangles == 0) throw std::runtime_error("the mesh holds no triangles");
  for (const Eigen::Vector3d& p : out->points) {
    if (!p.allFinite()) throw std::runtime_error("the mesh has a vertex that is not finite");
  }
  return out;
}

}  // namespace wmr
