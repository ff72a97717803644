#pragma once

#include <Eigen/Geometry>

#include "render/triangle_mesh.h"
#include "sim/world/physics_config.h"

namespace wmr {

/// The shape of a scenario's ground as the renderer draws it, in world coordinates.
struct WorldShapes {
  /// True when the ground is not the level plane z = 0 alone (a slope, a heightfield or
  /// obstacles): the robot is then drawn with its height, roll and pitch.
  bool shaped{false};
  /// Maps the level ground's layers (plane, patches, grid, paths, trails) onto a slope:
  /// (x, y, z) -> (x, y, z + h(x, y)), h the slope's height; identity otherwise.
  Eigen::Matrix4d drape{Eigen::Matrix4d::Identity()};
  TriangleMesh obstacles;  // every box, lit
  TriangleMesh surface;    // a heightfield's surface (at most kMaxSurfaceSide samples a side)

  static constexpr std::size_t kMaxSurfaceSide = 256;
};

/// R = Rz(yaw) Ry(pitch) Rx(roll): URDF's rpy and REP-103's attitude, as the physics uses.
Eigen::Matrix3d rotation_from_rpy(double roll, double pitch, double yaw);

/// What `physics` (terrain and obstacles) looks like.
WorldShapes world_shapes(const PhysicsConfig& physics);

}  // namespace wmr
