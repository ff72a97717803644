#include "render/mesh_loader.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>

#include "render/render_error.h"
#include "sim/bullet/mesh_file.h"

namespace wmr {

LoadedMesh load_mesh(const std::filesystem::path& file, const Eigen::Vector3d& scale) {
  Assimp::Importer importer;
  configure_mesh_importer(&importer);  // Collada's up axis as RViz treats it
  const aiScene* scene =
      importer.ReadFile(file.string(), aiProcess_Triangulate | aiProcess_GenNormals |
                                           aiProcess_PreTransformVertices | aiProcess_SortByPType);
  if (scene == nullptr) {
    throw RenderError(file.string() + ": cannot read the mesh (" + importer.GetErrorString() + ")");
  }
  LoadedMesh loaded;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    if (mesh->mNormals == nullptr) continue;  // points or lines only
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (unsigned k = 0; k < 3; ++k) {
        const aiVector3D& p = mesh->mVertices[face.mIndices[k]];
        const aiVector3D& n = mesh->mNormals[face.mIndices[k]];
        const Eigen::Vector3d position(scale.x() * p.x, scale.y() * p.y, scale.z() * p.z);
        // A non-uniform scale maps normals by its inverse.
        const Eigen::Vector3d normal =
            Eigen::Vector3d(n.x / scale.x(), n.y / scale.y(), n.z / scale.z()).normalized();
        loaded.mesh.add_corner(position, normal);
      }
    }
    if (!loaded.colour && mesh->mMaterialIndex < scene->mNumMaterials) {
      aiColor4D diffuse;
      if (scene->mMaterials[mesh->mMaterialIndex]->Get(AI_MATKEY_COLOR_DIFFUSE, diffuse) ==
          AI_SUCCESS) {
        loaded.colour = Eigen::Vector4f(diffuse.r, diffuse.g, diffuse.b, diffuse.a);
      }
    }
  }
  if (loaded.mesh.corner_count() == 0) {
    throw RenderError(file.string() + ": the mesh holds no triangles");
  }
  return loaded;
}

}  // namespace wmr
