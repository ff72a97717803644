// world_shapes: what the frames draw of a scenario's terrain and obstacles.
#include "render/world_shapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

namespace wmr {
namespace {

Eigen::AlignedBox3d bounds(const TriangleMesh& mesh) {
  Eigen::AlignedBox3d box;
  for (std::size_t c = 0; c < mesh.corner_count(); ++c) {
    box.extend(
        Eigen::Vector3d(mesh.positions[3 * c], mesh.positions[3 * c + 1], mesh.positions[3 * c + 2])
            .cast<double>());
  }
  return box;
}

TEST(WorldShapes, LevelGroundIsNotShaped) {
  const WorldShapes shapes = world_shapes(PhysicsConfig{});
  EXPECT_FALSE(shapes.shaped);
  EXPECT_TRUE(shapes.drape.isIdentity());
  EXPECT_EQ(shapes.obstacles.corner_count(), 0u);
  EXPECT_EQ(shapes.surface.corner_count(), 0u);
}

TEST(WorldShapes, ASlopeDrapesTheGroundAtItsHeight) {
  // 0.2 rad rising towards +y: h(x, y) = tan(0.2) y, whatever x.
  PhysicsConfig physics;
  physics.terrain.type = TerrainConfig::Type::kSlope;
  physics.terrain.angle = 0.2;
  physics.terrain.uphill = std::numbers::pi / 2;
  const WorldShapes shapes = world_shapes(physics);
  EXPECT_TRUE(shapes.shaped);
  const Eigen::Vector4d on_ground = shapes.drape * Eigen::Vector4d(3.0, 2.0, 0.01, 1.0);
  EXPECT_DOUBLE_EQ(on_ground.x(), 3.0);
  EXPECT_DOUBLE_EQ(on_ground.y(), 2.0);
  EXPECT_NEAR(on_ground.z(), 0.01 + std::tan(0.2) * 2.0, 1e-12);
}

TEST(WorldShapes, ObstaclesAreBoxesWhereThePhysicsPutsThem) {
  // A 1 x 0.5 x 0.2 box at (2, 3, 0.1) turned 90 degrees about z: its x extent is 0.5.
  ObstacleConfig box;
  box.size = {1.0, 0.5, 0.2};
  box.position = {2.0, 3.0, 0.1};
  box.rpy = {0.0, 0.0, std::numbers::pi / 2};
  PhysicsConfig physics;
  physics.obstacles = {box, box};
  const WorldShapes shapes = world_shapes(physics);
  EXPECT_TRUE(shapes.shaped);
  EXPECT_EQ(shapes.obstacles.corner_count(), 2 * make_box_mesh({1, 1, 1}).corner_count());
  const Eigen::AlignedBox3d b = bounds(shapes.obstacles);
  EXPECT_NEAR(b.min().x(), 1.75, 1e-6);
  EXPECT_NEAR(b.max().x(), 2.25, 1e-6);
  EXPECT_NEAR(b.min().y(), 2.5, 1e-6);
  EXPECT_NEAR(b.max().y(), 3.5, 1e-6);
  EXPECT_NEAR(b.min().z(), 0.0, 1e-6);
  EXPECT_NEAR(b.max().z(), 0.2, 1e-6);
}

TEST(WorldShapes, AHeightfieldSurfaceSpansItsSizeAndHeights) {
  // 3 x 2 samples over 4 m x 2 m centred on (1, 0): x from -1 to 3, y from -1 to 1; one
  // sample 0.3 m high, the rest 0. 2 x 1 cells, two triangles each.
  auto grid = std::make_shared<HeightGrid>();
  grid->columns = 3;
  grid->rows = 2;
  grid->height = {0.0, 0.0, 0.0, 0.0, 0.3, 0.0};
  PhysicsConfig physics;
  physics.terrain.type = TerrainConfig::Type::kHeightfield;
  physics.terrain.grid = grid;
  physics.terrain.size = {4.0, 2.0};
  physics.terrain.centre = {1.0, 0.0};
  const WorldShapes shapes = world_shapes(physics);
  EXPECT_EQ(shapes.surface.corner_count(), 2u * 2u * 3u);
  const Eigen::AlignedBox3d b = bounds(shapes.surface);
  EXPECT_NEAR(b.min().x(), -1.0, 1e-6);
  EXPECT_NEAR(b.max().x(), 3.0, 1e-6);
  EXPECT_NEAR(b.min().y(), -1.0, 1e-6);
  EXPECT_NEAR(b.max().y(), 1.0, 1e-6);
  EXPECT_NEAR(b.max().z(), 0.3, 1e-6);
}

}  // namespace
}  // namespace wmr
