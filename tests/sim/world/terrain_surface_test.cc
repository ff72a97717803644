// Tests the terrain's height and normal against the closed forms of a plane.
#include "sim/world/terrain_surface.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace wmr {
namespace {

TEST(TerrainSurface, SlopeRisesTowardsUphillWithItsUnitNormal) {
  // z = tan(a) (x cos u + y sin u); n = (-sin a cos u, -sin a sin u, cos a) is a unit
  // vector normal to both tangents (1, 0, dz/dx) and (0, 1, dz/dy).
  TerrainConfig t;
  t.type = TerrainConfig::Type::kSlope;
  t.angle = 0.3;
  t.uphill = 0.7;
  EXPECT_NEAR(terrain_height(t, 2.0, -1.0), std::tan(0.3) * (2.0 * std::cos(0.7) - std::sin(0.7)),
              1e-12);
  const auto n = terrain_normal(t, 5.0, 5.0);
  EXPECT_NEAR(n[0] * n[0] + n[1] * n[1] + n[2] * n[2], 1.0, 1e-12);
  const double gx = std::tan(0.3) * std::cos(0.7), gy = std::tan(0.3) * std::sin(0.7);
  EXPECT_NEAR(n[0] + n[2] * gx, 0.0, 1e-12);
  EXPECT_NEAR(n[1] + n[2] * gy, 0.0, 1e-12);
}

TEST(TerrainSurface, HeightfieldInterpolatesItsSamplesAndIsZeroOutside) {
  // A 3 x 2 grid over 4 m x 2 m centred at (10, 0): columns at x = 8, 10, 12, rows at
  // y = -1, 1. Samples z = 0.1 x' + 0.2 y' (x', y' from the grid's corner) are a plane, which
  // bilinear interpolation reproduces exactly; its normal is (-0.1, -0.2, 1) / |.|.
  auto grid = std::make_shared<HeightGrid>();
  grid->columns = 3;
  grid->rows = 2;
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 3; ++c) grid->height.push_back(0.1 * 2.0 * c + 0.2 * 2.0 * r);
  }
  TerrainConfig t;
  t.type = TerrainConfig::Type::kHeightfield;
  t.grid = grid;
  t.size = {4.0, 2.0};
  t.centre = {10.0, 0.0};
  EXPECT_NEAR(terrain_height(t, 8.0, -1.0), 0.0, 1e-12);
  EXPECT_NEAR(terrain_height(t, 12.0, 1.0), 0.8, 1e-12);
  EXPECT_NEAR(terrain_height(t, 9.3, 0.25), 0.1 * 1.3 + 0.2 * 1.25, 1e-12);
  EXPECT_EQ(terrain_height(t, 12.5, 0.0), 0.0);
  const auto n = terrain_normal(t, 10.0, 0.0);
  const double norm = std::sqrt(0.01 + 0.04 + 1.0);
  EXPECT_NEAR(n[0], -0.1 / norm, 1e-9);
  EXPECT_NEAR(n[1], -0.2 / norm, 1e-9);
  EXPECT_NEAR(n[2], 1.0 / norm, 1e-9);
}

}  // namespace
}  // namespace wmr
