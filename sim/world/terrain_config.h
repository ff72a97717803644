#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

namespace wmr {

/// The farthest a ground body reaches from the origin, and its largest dimension [m]: a
/// 10 km world, far past any test track, short of where Bullet's contact tolerances (1e-3 m
/// and below) are lost to round-off.
inline constexpr double kMaxGroundExtent = 1e4;

/// Heights on a regular grid, row 0 at the grid's minimum y, column 0 at its minimum x.
struct HeightGrid {
  std::size_t columns{0};      // samples along x, >= 2
  std::size_t rows{0};         // samples along y, >= 2
  std::vector<double> height;  // rows * columns, row-major [m] above the ground plane z = 0
};

/// The ground's shape under the robot (the friction is PhysicsConfig's, looked up at the
/// contact's x, y on every kind of terrain).
struct TerrainConfig {
  enum class Type { kFlat, kSlope, kHeightfield };
  Type type{Type::kFlat};
  // Slope: a plane through the origin rising at `angle` towards the heading `uphill`:
  // z = tan(angle) (x cos(uphill) + y sin(uphill)).
  double angle{0.0};   // [rad], in [0, 1.2]
  double uphill{0.0};  // [rad]
  // Heightfield: `grid` spread over size[0] x size[1] metres centred on `centre`, read
  // from the grey levels of `file` (0 to max_height).
  std::filesystem::path file;
  double max_height{0.0};  // [m], > 0
  std::shared_ptr<const HeightGrid> grid;
  std::array<double, 2> size{20.0, 20.0};  // [m], > 0
  std::array<double, 2> centre{0.0, 0.0};  // [m]
};

/// A static box on the ground (a step, a bump, or a ramp when pitched).
struct ObstacleConfig {
  std::array<double, 3> size{1.0, 1.0, 0.05};       // edge lengths along its own x, y, z [m], > 0
  std::array<double, 3> position{0.0, 0.0, 0.025};  // its centre in the world [m]
  std::array<double, 3> rpy{0.0, 0.0, 0.0};         // roll, pitch, yaw (URDF order) [rad]
  std::optional<double> friction;                   // its Coulomb coefficient; unset: the ground's
};

}  // namespace wmr
