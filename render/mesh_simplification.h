#pragma once

#include <cstddef>
#include <vector>

#include "render/triangle_mesh.h"

namespace wmr {

/// How far simplification may move a surface: meshoptimizer's error bound, relative to
/// the mesh's largest extent (0.1 %: 0.7 mm on the paper robot's 0.70 m chassis, under
/// half a pixel of a 640x480 follow frame), so that its silhouette stays.
inline constexpr float kSimplificationError = 1e-3f;

/// Surfaces meeting at more than this angle keep a crease when normals are rebuilt [deg].
inline constexpr double kCreaseAngleDegrees = 45.0;

/// A mesh after simplification and what it cost.
struct SimplifiedMesh {
  TriangleMesh mesh;
  float error{0.0f};  // the deviation reached, relative to the largest extent
};

/// `mesh` with at most `target_triangles` triangles where meshoptimizer's edge collapse
/// (meshopt_simplify) reaches it within kSimplificationError; it stops at that bound
/// otherwise, with more triangles. Corners are welded by position (and texture
/// coordinates on a textured mesh, whose seams then stay), and normals are rebuilt from
/// the new faces, smooth across edges flatter than kCreaseAngleDegrees.
/// Returns `mesh` unchanged when it has at most `target_triangles`.
SimplifiedMesh simplify_mesh(const TriangleMesh& mesh, std::size_t target_triangles);

/// The triangle cap c for meshes of `mesh_triangles` each (one entry per drawn mesh) so that
/// sum min(t, c) fits `budget` less `fixed_triangles` (what is not simplified): the
/// largest meshes give up triangles first and none below what the budget needs. Returns
/// the largest mesh's count when everything already fits; at least 1.
std::size_t triangle_cap(std::vector<std::size_t> mesh_triangles, std::size_t fixed_triangles,
                         std::size_t budget);

}  // namespace wmr
