#include "render/mesh_loader.h"

#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <map>
#include <string>
#include <utility>

#include "render/render_error.h"
#include "sim/robot/mesh_file.h"

namespace wmr {
namespace {

struct DiffuseTexture {
  std::shared_ptr<const TextureImage> image;  // null when the material has none
  std::filesystem::path file;                 // "" when embedded
};

// The first diffuse texture of `material`; `cache` holds those read, by the name the
// material gives.
DiffuseTexture read_diffuse_texture(const aiScene& scene, const aiMaterial& material,
                                    const std::filesystem::path& mesh_file,
                                    std::map<std::string, DiffuseTexture>& cache) {
  aiString reference;
  if (material.GetTextureCount(aiTextureType_DIFFUSE) == 0 ||
      material.Get(AI_MATKEY_TEXTURE_DIFFUSE(0), reference) != AI_SUCCESS ||
      reference.length == 0) {
    return {};
  }
  const std::string name = reference.C_Str();
  if (const auto cached = cache.find(name); cached != cache.end()) return cached->second;
  std::shared_ptr<const TextureImage> image;
  std::filesystem::path file;
  try {
    if (const aiTexture* embedded = scene.GetEmbeddedTexture(name.c_str())) {
      if (embedded->mHeight == 0) {  // the bytes of an image file
        image = std::make_shared<const TextureImage>(
            decode_texture_image(reinterpret_cast<const std::uint8_t*>(embedded->pcData),
                                 embedded->mWidth, "the embedded image"));
      } else {  // raw BGRA texels, top row first
        auto raw = std::make_shared<TextureImage>();
        raw->width = static_cast<int>(embedded->mWidth);
        raw->height = static_cast<int>(embedded->mHeight);
        const std::size_t count = std::size_t{embedded->mWidth} * embedded->mHeight;
        raw->rgba.reserve(4 * count);
        for (std::size_t i = 0; i < count; ++i) {
          const aiTexel& texel = embedded->pcData[i];
          raw->rgba.insert(raw->rgba.end(), {texel.r, texel.g, texel.b, texel.a});
        }
        image = std::move(raw);
      }
    } else if (name[0] == '*') {
      throw RenderError("no embedded texture " + name);
    } else {
      file = mesh_file.parent_path() / name;  // an absolute name replaces the folder
      image = std::make_shared<const TextureImage>(load_texture_image(file));
    }
  } catch (const RenderError& e) {
    throw RenderError(mesh_file.string() + ": diffuse texture \"" + name + "\": " + e.what());
  }
  return cache.emplace(name, DiffuseTexture{image, file}).first->second;
}

}  // namespace

LoadedMesh load_mesh(const std::filesystem::path& file, const Eigen::Vector3d& scale) {
  Assimp::Importer importer;
  configure_mesh_importer(&importer);  // Collada's up axis as RViz treats it
  const aiScene* scene =
      importer.ReadFile(file.string(), aiProcess_Triangulate | aiProcess_GenNormals |
                                           aiProcess_PreTransformVertices | aiProcess_SortByPType);
  if (scene == nullptr) {
    throw RenderError(file.string() + ": cannot read the mesh (not a mesh assimp can read)");
  }
  LoadedMesh loaded;
  std::map<std::string, DiffuseTexture> textures;
  // One surface per (material, textured) pair, in first-use order.
  std::map<std::pair<unsigned, bool>, std::size_t> surface_of;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    if (mesh->mNormals == nullptr) continue;  // points or lines only
    const aiMaterial* material = mesh->mMaterialIndex < scene->mNumMaterials
                                     ? scene->mMaterials[mesh->mMaterialIndex]
                                     : nullptr;
    DiffuseTexture texture;
    if (material != nullptr) texture = read_diffuse_texture(*scene, *material, file, textures);
    const aiVector3D* uv = mesh->mTextureCoords[0];
    if (uv == nullptr || mesh->mNumUVComponents[0] < 2) texture = {};
    const bool textured = texture.image != nullptr;
    auto [found, added] =
        surface_of.emplace(std::make_pair(mesh->mMaterialIndex, textured), loaded.surfaces.size());
    if (added) {
      MeshSurface& surface = loaded.surfaces.emplace_back();
      surface.texture = texture.image;
      surface.texture_file = texture.file;
      aiColor4D diffuse;
      if (material != nullptr && material->Get(AI_MATKEY_COLOR_DIFFUSE, diffuse) == AI_SUCCESS) {
        surface.colour = Eigen::Vector4f(diffuse.r, diffuse.g, diffuse.b, diffuse.a);
      }
    }
    TriangleMesh& out = loaded.surfaces[found->second].mesh;
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (unsigned k = 0; k < 3; ++k) {
        const unsigned index = face.mIndices[k];
        const aiVector3D& p = mesh->mVertices[index];
        const aiVector3D& n = mesh->mNormals[index];
        const Eigen::Vector3d position(scale.x() * p.x, scale.y() * p.y, scale.z() * p.z);
        // A non-uniform scale maps normals by its inverse.
        const Eigen::Vector3d normal =
            Eigen::Vector3d(n.x / scale.x(), n.y / scale.y(), n.z / scale.z()).normalized();
        if (textured) {
          // assimp's v runs up from the image's bottom row; t runs down from its top.
          out.add_corner(position, normal, Eigen::Vector2d(uv[index].x, 1.0 - uv[index].y));
        } else {
          out.add_corner(position, normal);
        }
      }
    }
  }
  std::erase_if(loaded.surfaces, [](const MeshSurface& s) { return s.mesh.corner_count() == 0; });
  if (loaded.surfaces.empty()) {
    throw RenderError(file.string() + ": the mesh holds no triangles");
  }
  return loaded;
}

}  // namespace wmr
