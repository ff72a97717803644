#pragma once

#include <array>

#include "sim/world/terrain_config.h"

namespace wmr {

/// The terrain's height above z = 0 at the world point (x, y) [m]: the slope's plane, the
/// heightfield's bilinear interpolation (0 outside it), 0 on flat ground. Obstacles are not
/// terrain. Used to place the robot on the ground at t = 0; contacts use Bullet's shapes.
double terrain_height(const TerrainConfig& terrain, double x, double y);

/// The terrain's upward unit normal at (x, y) (central differences on a heightfield).
std::array<double, 3> terrain_normal(const TerrainConfig& terrain, double x, double y);

}  // namespace wmr
