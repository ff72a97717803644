#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <optional>

#include "render/triangle_mesh.h"

namespace wmr {

/// A mesh file read into one triangle soup, with the diffuse colour of its first
/// material when the file has one (used when the URDF gives no material).
struct LoadedMesh {
  TriangleMesh mesh;
  std::optional<Eigen::Vector4f> colour;  // linear RGBA in [0, 1]
};

/// Reads an OBJ, STL, DAE or any other format assimp knows, flattening its node
/// hierarchy and scaling by `scale` (URDF <mesh scale>). Missing normals are computed
/// per face. Throws RenderError naming the file when it cannot be read or holds no
/// triangles.
LoadedMesh load_mesh(const std::filesystem::path& file, const Eigen::Vector3d& scale);

}  // namespace wmr
