#pragma once

#include <Eigen/Geometry>
#include <vector>

namespace wmr {

/// A triangle soup ready for glDrawArrays: three corners per triangle, each with a
/// unit normal. Lengths in metres, in the frame of the shape that made it.
struct TriangleMesh {
  std::vector<float> positions;  // x, y, z per corner [m]
  std::vector<float> normals;    // x, y, z per corner, unit length

  std::size_t corner_count() const { return positions.size() / 3; }
  void add_corner(const Eigen::Vector3d& position, const Eigen::Vector3d& normal);
  /// Appends `other` transformed by `pose` (normals rotated only).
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
