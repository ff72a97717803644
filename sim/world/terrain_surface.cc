#include "sim/world/terrain_surface.h"

#include <algorithm>
#include <cmath>

namespace wmr {
namespace {

double grid_height(const TerrainConfig& terrain, double x, double y) {
  const HeightGrid& grid = *terrain.grid;
  // Grid coordinates: column 0 at centre_x - size_x / 2, row 0 at centre_y - size_y / 2.
  const double u = (x - terrain.centre[0] + 0.5 * terrain.size[0]) / terrain.size[0] *
                   static_cast<double>(grid.columns - 1);
  const double v = (y - terrain.centre[1] + 0.5 * terrain.size[1]) / terrain.size[1] *
                   static_cast<double>(grid.rows - 1);
  if (!(u >= 0.0 && v >= 0.0 && u <= static_cast<double>(grid.columns - 1) &&
        v <= static_cast<double>(grid.rows - 1))) {
    return 0.0;
  }
  const std::size_t i = std::min(static_cast<std::size_t>(u), grid.columns - 2);
  const std::size_t j = std::min(static_cast<std::size_t>(v), grid.rows - 2);
  const double fu = u - static_cast<double>(i), fv = v - static_cast<double>(j);
  const auto at = [&](std::size_t c, std::size_t r) { return grid.height[r * grid.columns + c]; };
  return (1 - fu) * (1 - fv) * at(i, j) + fu * (1 - fv) * at(i + 1, j) +
         (1 - fu) * fv * at(i, j + 1) + fu * fv * at(i + 1, j + 1);
}

}  // namespace

double terrain_height(const TerrainConfig& terrain, double x, double y) {
  switch (terrain.type) {
    case TerrainConfig::Type::kFlat:
      return 0.0;
    case TerrainConfig::Type::kSlope:
      return std::tan(terrain.angle) *
             (x * std::cos(terrain.uphill) + y * std::sin(terrain.uphill));
    case TerrainConfig::Type::kHeightfield:
      return grid_height(terrain, x, y);
  }
  return 0.0;
}

std::array<double, 3> terrain_normal(const TerrainConfig& terrain, double x, double y) {
  if (terrain.type == TerrainConfig::Type::kSlope) {
    const double s = std::sin(terrain.angle);
    return {-s * std::cos(terrain.uphill), -s * std::sin(terrain.uphill), std::cos(terrain.angle)};
  }
  if (terrain.type == TerrainConfig::Type::kFlat) return {0.0, 0.0, 1.0};
  // Half a cell each way.
  const HeightGrid& grid = *terrain.grid;
  const double hx = 0.5 * terrain.size[0] / static_cast<double>(grid.columns - 1);
  const double hy = 0.5 * terrain.size[1] / static_cast<double>(grid.rows - 1);
  const double gx = (grid_height(terrain, x + hx, y) - grid_height(terrain, x - hx, y)) / (2 * hx);
  const double gy = (grid_height(terrain, x, y + hy) - grid_height(terrain, x, y - hy)) / (2 * hy);
  const double norm = std::sqrt(gx * gx + gy * gy + 1.0);
  return {-gx / norm, -gy / norm, 1.0 / norm};
}

}  // namespace wmr
