#include "render/mesh_simplification.h"

#include <meshoptimizer.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace wmr {
namespace {

Eigen::Vector3d position(const std::vector<float>& positions, unsigned vertex) {
  return Eigen::Vector3d(positions[3 * vertex], positions[3 * vertex + 1],
                         positions[3 * vertex + 2]);
}

// Unit normals of each corner of `indices`: the area-weighted mean of the faces around
// its vertex that lie within the crease angle of its own face.
std::vector<Eigen::Vector3d> corner_normals(const std::vector<unsigned>& indices,
                                            const std::vector<float>& positions,
                                            std::size_t vertex_count) {
  const std::size_t triangles = indices.size() / 3;
  std::vector<Eigen::Vector3d> area_normal(triangles), unit(triangles);
  for (std::size_t t = 0; t < triangles; ++t) {
    const Eigen::Vector3d a = position(positions, indices[3 * t]);
    const Eigen::Vector3d b = position(positions, indices[3 * t + 1]);
    const Eigen::Vector3d c = position(positions, indices[3 * t + 2]);
    area_normal[t] = (b - a).cross(c - a);  // twice the area long
    const double length = area_normal[t].norm();
    unit[t] = length > 0 ? Eigen::Vector3d(area_normal[t] / length) : Eigen::Vector3d::UnitZ();
  }
  // The faces around each vertex, as offsets into one list.
  std::vector<std::size_t> first(vertex_count + 1, 0);
  for (const unsigned v : indices) ++first[v + 1];
  for (std::size_t v = 0; v < vertex_count; ++v) first[v + 1] += first[v];
  std::vector<std::size_t> faces(indices.size()), filled(first.begin(), first.end() - 1);
  for (std::size_t i = 0; i < indices.size(); ++i) faces[filled[indices[i]]++] = i / 3;

  const double smooth = std::cos(kCreaseAngleDegrees * std::numbers::pi / 180.0);
  std::vector<Eigen::Vector3d> normals(indices.size());
  for (std::size_t i = 0; i < indices.size(); ++i) {
    const Eigen::Vector3d& own = unit[i / 3];
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::size_t k = first[indices[i]]; k < first[indices[i] + 1]; ++k) {
      if (unit[faces[k]].dot(own) >= smooth) sum += area_normal[faces[k]];
    }
    const double length = sum.norm();
    normals[i] = length > 0 ? Eigen::Vector3d(sum / length) : own;
  }
  return normals;
}

}  // namespace

SimplifiedMesh simplify_mesh(const TriangleMesh& mesh, std::size_t target_triangles) {
  const std::size_t corners = mesh.corner_count();
  if (corners / 3 <= target_triangles) return {mesh, 0.0f};
  // Corners weld where their positions agree to a millionth of the mesh's size: exporters
  // leave seams whose two sides differ in the last bits, and an unwelded seam is an open
  // border along which the collapses leave long slivers off the surface.
  Eigen::AlignedBox3f box;
  for (std::size_t i = 0; i < corners; ++i) {
    box.extend(Eigen::Vector3f(mesh.positions[3 * i], mesh.positions[3 * i + 1],
                               mesh.positions[3 * i + 2]));
  }
  const float quantum = std::max(box.sizes().maxCoeff(), 1e-30f) * 1e-6f;
  std::vector<long> weld_key(3 * corners);
  for (std::size_t i = 0; i < 3 * corners; ++i)
    weld_key[i] = std::lround(mesh.positions[i] / quantum);
  std::vector<meshopt_Stream> streams{{weld_key.data(), 3 * sizeof(long), 3 * sizeof(long)}};
  if (mesh.textured()) {
    streams.push_back({mesh.texcoords.data(), 2 * sizeof(float), 2 * sizeof(float)});
  }
  // The soup has no indices: the remap of corner i, its welded vertex, is the index buffer.
  std::vector<unsigned> remap(corners);
  const std::size_t vertices = meshopt_generateVertexRemapMulti(
      remap.data(), nullptr, corners, corners, streams.data(), streams.size());
  std::vector<unsigned> indices = remap;
  std::vector<float> positions(3 * vertices), texcoords(mesh.textured() ? 2 * vertices : 0);
  meshopt_remapVertexBuffer(positions.data(), mesh.positions.data(), corners, 3 * sizeof(float),
                            remap.data());
  if (mesh.textured()) {
    meshopt_remapVertexBuffer(texcoords.data(), mesh.texcoords.data(), corners, 2 * sizeof(float),
                              remap.data());
  }

  // Triangles that welding folded to a line or a point (a UV sphere's pole fans) draw
  // nothing and would take a normal from no face of their own.
  std::size_t filled = 0;
  for (std::size_t t = 0; t < corners / 3; ++t) {
    const unsigned a = indices[3 * t], b = indices[3 * t + 1], c = indices[3 * t + 2];
    if (a == b || b == c || a == c) continue;
    indices[filled++] = a;
    indices[filled++] = b;
    indices[filled++] = c;
  }
  indices.resize(filled);

  SimplifiedMesh out;
  std::vector<unsigned> kept(indices.size());
  kept.resize(meshopt_simplify(kept.data(), indices.data(), indices.size(), positions.data(),
                               vertices, 3 * sizeof(float), 3 * target_triangles,
                               kSimplificationError, 0, &out.error));
  // Edge collapses can fold a sliver over (a pole's fan of thin triangles): the
  // original normals welded into its vertices say which way it faces.
  std::vector<Eigen::Vector3d> original_normal(vertices, Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i < corners; ++i) {
    original_normal[remap[i]] +=
        Eigen::Vector3d(mesh.normals[3 * i], mesh.normals[3 * i + 1], mesh.normals[3 * i + 2]);
  }
  for (std::size_t t = 0; t < kept.size() / 3; ++t) {
    const unsigned a = kept[3 * t], b = kept[3 * t + 1], c = kept[3 * t + 2];
    const Eigen::Vector3d face = (position(positions, b) - position(positions, a))
                                     .cross(position(positions, c) - position(positions, a));
    if (face.dot(original_normal[a] + original_normal[b] + original_normal[c]) < 0) {
      std::swap(kept[3 * t + 1], kept[3 * t + 2]);
    }
  }
  const std::vector<Eigen::Vector3d> normals = corner_normals(kept, positions, vertices);
  for (std::size_t i = 0; i < kept.size(); ++i) {
    const unsigned v = kept[i];
    if (mesh.textured()) {
      out.mesh.add_corner(position(positions, v), normals[i],
                          Eigen::Vector2d(texcoords[2 * v], texcoords[2 * v + 1]));
    } else {
      out.mesh.add_corner(position(positions, v), normals[i]);
    }
  }
  return out;
}

std::size_t triangle_cap(std::vector<std::size_t> mesh_triangles, std::size_t fixed_triangles,
                         std::size_t budget) {
  if (mesh_triangles.empty()) return 1;
  std::sort(mesh_triangles.begin(), mesh_triangles.end());
  std::size_t left = budget > fixed_triangles ? budget - fixed_triangles : 0;
  // Water filling: meshes under the cap keep all theirs, the rest share what is left.
  for (std::size_t i = 0; i < mesh_triangles.size(); ++i) {
    const std::size_t sharing = mesh_triangles.size() - i;
    if (mesh_triangles[i] * sharing > left) return std::max<std::size_t>(1, left / sharing);
    left -= mesh_triangles[i];
  }
  return mesh_triangles.back();
}

}  // namespace wmr
