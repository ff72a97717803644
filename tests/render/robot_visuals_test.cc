// Tests render/robot_visuals.h: a Z_UP Collada visual stays tall along z in its link
// frame, a mesh's texture wins over the URDF colour, mesh errors name the URDF and the
// link, and the rest bounds of the paper robot.
#include "render/robot_visuals.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <regex>

#include "render/render_error.h"
#include "sim/io/input_error.h"
#include "tests/render/render_test_files.h"

namespace wmr {
namespace {

using testing::BoxFile;

class RobotVisualsTest : public testing::ScratchFolderTest {};

// The bounds of `part`'s triangles in its link's frame.
Eigen::AlignedBox3d link_frame_bounds(const VisualPart& part) {
  Eigen::AlignedBox3d box;
  for (std::size_t i = 0; i < part.mesh.corner_count(); ++i) {
    box.extend(part.link_to_visual * Eigen::Vector3d(part.mesh.positions[3 * i],
                                                     part.mesh.positions[3 * i + 1],
                                                     part.mesh.positions[3 * i + 2]));
  }
  return box;
}

TEST_F(RobotVisualsTest, ZUpColladaChassisIsTallAlongZInTheLinkFrame) {
  testing::write_text(dir_ / "meshes" / "tower.dae", testing::box_collada(BoxFile{}));
  const RobotModel model = testing::load_test_robot(
      dir_, testing::box_robot_urdf(1.0, "<mesh filename=\"meshes/tower.dae\"/>"));
  const RobotVisuals visuals(model);
  ASSERT_FALSE(visuals.parts().empty());
  const VisualPart& chassis = visuals.parts()[0];
  EXPECT_EQ(chassis.link, 0);
  const Eigen::AlignedBox3d box = link_frame_bounds(chassis);
  // 0.1 x 0.1 x 0.4 about the visual origin (0.12, 0, 0.12): not turned onto y.
  EXPECT_NEAR(box.sizes().z(), 0.4, 1e-6);
  EXPECT_NEAR(box.sizes().y(), 0.1, 1e-6);
  EXPECT_NEAR(box.center().x(), 0.12, 1e-6);
  EXPECT_NEAR(box.center().z(), 0.12, 1e-6);
}

TEST_F(RobotVisualsTest, MeshTextureIsKeptOverTheUrdfColour) {
  testing::write_png_file(dir_ / "meshes" / "skin.png", testing::TestImage{1, 1, 3, {10, 200, 30}});
  BoxFile box;
  box.texture = "skin.png";
  testing::write_text(dir_ / "meshes" / "skin.dae", testing::box_collada(box));
  const RobotModel model = testing::load_test_robot(
      dir_, testing::box_robot_urdf(1.0, "<mesh filename=\"meshes/skin.dae\"/>"));
  const RobotVisuals visuals(model);
  const VisualPart& chassis = visuals.parts()[0];
  ASSERT_NE(chassis.texture, nullptr);
  EXPECT_EQ(chassis.texture_file, dir_ / "meshes" / "skin.png");
  EXPECT_TRUE(chassis.mesh.textured());
  // The primitives stay untextured.
  for (std::size_t i = 1; i < visuals.parts().size(); ++i) {
    EXPECT_EQ(visuals.parts()[i].texture, nullptr);
    EXPECT_FALSE(visuals.parts()[i].mesh.textured());
  }
}

TEST_F(RobotVisualsTest, MissingTextureNamesTheUrdfLinkMeshAndTexture) {
  BoxFile box;
  box.texture = "gone.png";
  testing::write_text(dir_ / "meshes" / "orphan.dae", testing::box_collada(box));
  const RobotModel model = testing::load_test_robot(
      dir_, testing::box_robot_urdf(1.0, "<mesh filename=\"meshes/orphan.dae\"/>"));
  try {
    const RobotVisuals visuals(model);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_TRUE(std::regex_match(
        e.what(),
        std::regex(".*/robot\\.urdf:[0-9]+: link 'base_link': .*/meshes/orphan\\.dae: diffuse "
                   "texture \"gone\\.png\": .*/meshes/gone\\.png: cannot open the "
                   "texture image \\(No such file or directory\\)")))
        << e.what();
  }
}

TEST_F(RobotVisualsTest, ZeroSizeGeometryIsNotDrawn) {
  // zero_size_geometry.urdf: an empty box on base_footprint, a zero cylinder before the
  // laser's real one (r = 0.03, h = 0.04). Every part drawn has volume; the laser is one.
  const std::filesystem::path package =
      std::filesystem::path(WMRSIM_SOURCE_DIR) / "tests/data/robots/ws/src/wmr_test_description";
  const RobotModel model = load_robot_model(package / "urdf/zero_size_geometry.urdf", {});
  ASSERT_EQ(model.warnings.size(), 3u);
  const RobotVisuals visuals(model);
  ASSERT_FALSE(visuals.parts().empty());
  int laser_sized = 0;
  for (const VisualPart& part : visuals.parts()) {
    const Eigen::Vector3d size = link_frame_bounds(part).sizes();
    EXPECT_GT(size.minCoeff(), 0.01) << "part on link " << part.link;
    if (std::abs(size.z() - 0.04) < 1e-6 && std::abs(size.x() - 0.06) < 1e-3) ++laser_sized;
  }
  EXPECT_EQ(laser_sized, 1);
}

TEST_F(RobotVisualsTest, RestBoundsOfThePaperRobotSpanItsChassisAndWheels) {
  const RobotModel model = load_robot_model(
      std::filesystem::path(WMRSIM_SOURCE_DIR) / "robots" / "paper_wmr" / "paper_wmr.urdf", {});
  const RobotVisuals visuals(model);
  const Eigen::AlignedBox3d& box = visuals.rest_bounds();
  // Chassis shell 0.70 m long centred 0.12 m ahead of the axle; the wheel markers,
  // proud of the tyres, reach y = +-(0.252 + 0.0215); the top (heading arrow) is
  // 0.2205 + 0.002 m above the axle, which is 0.085 m up; the ground at z = 0.
  EXPECT_NEAR(box.min().x(), -0.23, 1e-6);
  EXPECT_NEAR(box.max().x(), 0.47, 1e-6);
  EXPECT_NEAR(box.max().y(), 0.2735, 1e-6);
  EXPECT_NEAR(box.min().y(), -0.2735, 1e-6);
  EXPECT_NEAR(box.min().z(), 0.0, 1e-3);
  EXPECT_NEAR(box.max().z(), 0.085 + 0.2225, 1e-6);
}

}  // namespace
}  // namespace wmr
