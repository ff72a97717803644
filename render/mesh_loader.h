#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "render/texture_image.h"
#include "render/triangle_mesh.h"

namespace wmr {

/// The triangles of a mesh file that share one material.
struct MeshSurface {
  TriangleMesh mesh;                      // textured (texcoords) exactly when `texture` is set
  std::optional<Eigen::Vector4f> colour;  // the material's diffuse colour, linear RGBA in [0, 1]
  std::shared_ptr<const TextureImage> texture;  // the material's first diffuse texture
  std::filesystem::path texture_file;           // where it was read from; "" when embedded or none
};

/// A mesh file read into one surface per material, in the order the file first uses them.
struct LoadedMesh {
  std::vector<MeshSurface> surfaces;  // at least one, each with triangles
};

/// Reads an OBJ, STL, DAE or any other format assimp knows, flattening its node
/// hierarchy and scaling by `scale` (URDF <mesh scale>). Missing normals are computed
/// per face. Collada's <up_axis> is ignored and its <unit> applied, as RViz does
/// (configure_mesh_importer): vertices stay in the link frame as authored.
///
/// Textures: a material's AI_MATKEY_TEXTURE_DIFFUSE(0) (Collada <diffuse><texture>, OBJ
/// map_Kd) is drawn on the triangles that have texture coordinates (the first UV
/// channel); its path is resolved against the mesh file's folder unless absolute, and
/// "*N" names a texture embedded in the file. Triangles without texture coordinates
/// draw in the material colour.
///
/// Throws RenderError naming the file when it cannot be read or holds no triangles, and
/// naming the file and the texture when a texture cannot be found or decoded.
LoadedMesh load_mesh(const std::filesystem::path& file, const Eigen::Vector3d& scale);

}  // namespace wmr
