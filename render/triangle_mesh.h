#pragma once

#include <Eigen/Geometry>
#include <vector>

namespace wmr {

/// A triangle soup ready for glDrawArrays: three corners per triangle, each with a
/// unit normal and, on a textured mesh, texture coordinates. Lengths in metres, in the
/// frame of the shape that made it.
///
/// Invariant: texcoords is empty (untextured) or holds two floats per corner.
struct TriangleMesh {
  std::vector<float> positions;  // x, y, z per corner [m]
  std::vector<float> normals;    // x, y, z per corner, unit length
  std::vector<float> texcoords;  // s, t per corner: s to the right, t down from the
                                 // texture's top row (TextureImage's order), 1 = one image

  std::size_t corner_count() const { return positions.size() / 3; }
  bool textured() const { return !texcoords.empty(); }
  void add_corner(const Eigen::Vector3d& position, const Eigen::Vector3d& normal);
  /// A corner of a textured mesh. REQUIRES: every corner so far was added this way.
  void add_corner(const Eigen::Vector3d& position, const Eigen::Vector3d& normal,
                  const Eigen::Vector2d& texcoord);
  /// Appends `other` transformed by `pose` (normals rotated only). REQUIRES: both
  /// textured or both not, unless this mesh is empty.
  void append(const TriangleMesh& other, const Eigen::Isometry3d& pose);
};

/// A box of `size` (x, y, z) [m] centred on the origin (URDF <box>).
TriangleMesh make_box_mesh(const Eigen::Vector3d& size);

/// A cylinder along z centred on the origin (URDF <cylinder>), `segments` >= 3 facets.
TriangleMesh make_cylinder_mesh(double radius, double length, int segments);

/// A radial strip on both end caps of a cylinder along z, just proud of them: drawn in
/// a contrasting colour it shows a plain cylinder wheel turning.
TriangleMesh make_cylinder_marker_mesh(double radius, double length);

/// A UV sphere centred on the origin (URDF <sphere>).
TriangleMesh make_sphere_mesh(double radius, int slices, int stacks);

}  // namespace wmr
