#include "render/world_shapes.h"

#include <algorithm>
#include <cmath>

namespace wmr {
namespace {

Eigen::Isometry3d box_pose(const ObstacleConfig& box) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = rotation_from_rpy(box.rpy[0], box.rpy[1], box.rpy[2]);
  pose.translation() = Eigen::Vector3d(box.position[0], box.position[1], box.position[2]);
  return pose;
}

/// A heightfield's surface on a grid of at most kMaxSurfaceSide samples a side (every
/// stride-th sample of the image), normals from the grid's central differences.
TriangleMesh heightfield_surface(const TerrainConfig& terrain) {
  const HeightGrid& grid = *terrain.grid;
  const std::size_t stride = std::max<std::size_t>(
      1, (std::max(grid.columns, grid.rows) + WorldShapes::kMaxSurfaceSide - 1) /
             WorldShapes::kMaxSurfaceSide);
  const double dx = terrain.size[0] / static_cast<double>(grid.columns - 1);
  const double dy = terrain.size[1] / static_cast<double>(grid.rows - 1);
  const double x0 = terrain.centre[0] - 0.5 * terrain.size[0];
  const double y0 = terrain.centre[1] - 0.5 * terrain.size[1];
  const auto height = [&](std::size_t c, std::size_t r) {
    return grid.height[std::min(r, grid.rows - 1) * grid.columns + std::min(c, grid.columns - 1)];
  };
  const auto corner = [&](std::size_t c, std::size_t r) {
    return Eigen::Vector3d(x0 + dx * static_cast<double>(c), y0 + dy * static_cast<double>(r),
                           height(c, r));
  };
  const auto normal = [&](std::size_t c, std::size_t r) {
    const std::size_t cl = c >= stride ? c - stride : 0,
                      cr = std::min(c + stride, grid.columns - 1);
    const std::size_t rd = r >= stride ? r - stride : 0, ru = std::min(r + stride, grid.rows - 1);
    const double gx = (height(cr, r) - height(cl, r)) / (dx * static_cast<double>(cr - cl));
    const double gy = (height(c, ru) - height(c, rd)) / (dy * static_cast<double>(ru - rd));
    return Eigen::Vector3d(-gx, -gy, 1.0).normalized();
  };
  TriangleMesh mesh;
  for (std::size_t r = 0; r + 1 < grid.rows; r += stride) {
    const std::size_t r1 = std::min(r + stride, grid.rows - 1);
    for (std::size_t c = 0; c + 1 < grid.columns; c += stride) {
      const std::size_t c1 = std::min(c + stride, grid.columns - 1);
      for (const auto& [cc, rr] : {std::pair{c, r}, std::pair{c1, r}, std::pair{c1, r1},
                                   std::pair{c, r}, std::pair{c1, r1}, std::pair{c, r1}}) {
        mesh.add_corner(corner(cc, rr), normal(cc, rr));
      }
    }
  }
  return mesh;
}

}  // namespace

Eigen::Matrix3d rotation_from_rpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

WorldShapes world_shapes(const PhysicsConfig& physics) {
  WorldShapes shapes;
  const TerrainConfig& terrain = physics.terrain;
  shapes.shaped = terrain.type != TerrainConfig::Type::kFlat || !physics.obstacles.empty();
  if (terrain.type == TerrainConfig::Type::kSlope) {
    // h(x, y) = tan(angle) (x cos(uphill) + y sin(uphill)) (TerrainConfig).
    const double rise = std::tan(terrain.angle);
    shapes.drape(2, 0) = rise * std::cos(terrain.uphill);
    shapes.drape(2, 1) = rise * std::sin(terrain.uphill);
  }
  if (terrain.type == TerrainConfig::Type::kHeightfield && terrain.grid) {
    shapes.surface = heightfield_surface(terrain);
  }
  for (const ObstacleConfig& box : physics.obstacles) {
    shapes.obstacles.append(make_box_mesh(Eigen::Vector3d(box.size[0], box.size[1], box.size[2])),
                            box_pose(box));
  }
  return shapes;
}

}  // namespace wmr
