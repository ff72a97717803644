// Tests render/robot_visuals.h: a Z_UP Collada visual stays tall along z in its link
// frame, a mesh's texture wins over the URDF colour, mesh errors name the URDF and the
// link, the rest bounds of the paper robot, and a heavy chassis mesh simplified to the
// triangle budget.
#include "render/robot_visuals.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include "render/mesh_simplification.h"
#include "render/render_error.h"
#include "sim/io/input_error.h"
#include "sim/io/warning.h"
#include "tests/render/render_test_files.h"
#include "tests/support/warning_capture.h"

namespace wmr {
namespace {

using testing::BoxFile;

// Writes `mesh` as a binary STL in millimetres, as CAD tools export it.
void write_binary_stl_mm(const std::filesystem::path& file, const TriangleMesh& mesh) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary);
  const std::string header(80, ' ');
  out.write(header.data(), 80);
  const auto count = static_cast<std::uint32_t>(mesh.corner_count() / 3);
  out.write(reinterpret_cast<const char*>(&count), 4);
  for (std::size_t t = 0; t < count; ++t) {
    float record[12];
    for (int k = 0; k < 3; ++k) record[k] = mesh.normals[9 * t + static_cast<std::size_t>(k)];
    for (std::size_t k = 0; k < 9; ++k) record[3 + k] = 1000.0f * mesh.positions[9 * t + k];
    out.write(reinterpret_cast<const char*>(record), sizeof record);
    const std::uint16_t attributes = 0;
    out.write(reinterpret_cast<const char*>(&attributes), 2);
  }
}

class RobotVisualsTest : public testing::ScratchFolderTest {
 protected:
  /// The visuals of the box robot whose chassis is `mesh`, written to dir_/meshes/NAME in
  /// millimetres, and the warnings building them gave.
  std::pair<RobotVisuals, std::vector<std::string>> chassis_visuals(const std::string& name,
                                                                    const TriangleMesh& mesh) {
    write_binary_stl_mm(dir_ / "meshes" / name, mesh);
    const RobotModel model = testing::load_test_robot(
        dir_, testing::box_robot_urdf(
                  1.0, "<mesh filename=\"meshes/" + name + "\" scale=\"0.001 0.001 0.001\"/>"));
    const testing::WarningCapture capture;
    RobotVisuals built(model);
    return {std::move(built), capture.lines};
  }
};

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

std::size_t drawn_triangles(const RobotVisuals& visuals) {
  std::size_t total = 0;
  for (const VisualPart& part : visuals.parts()) total += part.mesh.corner_count() / 3;
  return total;
}

TEST_F(RobotVisualsTest, HeavyChassisMeshIsSimplifiedToTheTriangleBudget) {
  // A 0.1 m sphere of 90,000 triangles as the chassis; the two wheel cylinders (40
  // facets: 4 x 40 triangles) and their markers (4 triangles) draw 328 more.
  const double r = 0.1;
  const auto [visuals, warnings] = chassis_visuals("heavy.stl", make_sphere_mesh(r, 300, 150));
  EXPECT_TRUE(warnings.empty()) << (warnings.empty() ? "" : warnings.front());
  // Down to the budget, and not far below it: the chassis keeps what the wheels leave.
  const std::size_t chassis = visuals.parts()[0].mesh.corner_count() / 3;
  EXPECT_LE(drawn_triangles(visuals), kRobotTriangleBudget);
  EXPECT_GE(chassis, (kRobotTriangleBudget - 328) * 95 / 100);
  // Its silhouette stays: the sphere's diameter within three times the error bound
  // (relative to the extent 2r; see mesh_simplification_test for why three).
  const Eigen::Vector3d size = link_frame_bounds(visuals.parts()[0]).sizes();
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_NEAR(size[axis], 2 * r, 3 * kSimplificationError * 2 * r) << "axis " << axis;
  }
}

TEST_F(RobotVisualsTest, MeshTheErrorBoundStopsAboveItsShareIsNamedInAWarning) {
  // Bumps of 5 % of the radius, 60 around and 30 up: each costs more than the bound
  // (0.1 % of the extent) to flatten, so the mesh keeps more than the budget leaves it.
  const double r = 0.1;
  const TriangleMesh sphere = make_sphere_mesh(r, 300, 150);
  TriangleMesh bumpy;
  for (std::size_t i = 0; i < sphere.corner_count(); ++i) {
    const Eigen::Vector3d d = Eigen::Vector3d(sphere.positions[3 * i], sphere.positions[3 * i + 1],
                                              sphere.positions[3 * i + 2])
                                  .normalized();
    const double bump = 1 + 0.05 * std::sin(60 * std::atan2(d.y(), d.x())) * std::sin(30 * d.z());
    bumpy.add_corner(r * bump * d, d);
  }
  const auto [visuals, warnings] = chassis_visuals("bumpy.stl", bumpy);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_TRUE(std::regex_match(
      warnings[0], std::regex(".*/robot\\.urdf: link 'base_link': mesh .*/meshes/bumpy\\.stl: "
                              "simplified from 90000 to [0-9]+ triangles, not 9672: fewer would "
                              "move its surface by over 0\\.1 % of its size \\(frames render "
                              "slower\\)")))
      << warnings[0];
  EXPECT_GT(drawn_triangles(visuals), kRobotTriangleBudget);
}

TEST_F(RobotVisualsTest, ThePaperRobotDrawsUnderTheBudget) {
  // So its frames are drawn from its meshes as they are, unsimplified.
  const RobotModel model = load_robot_model(
      std::filesystem::path(WMRSIM_SOURCE_DIR) / "robots" / "paper_wmr" / "paper_wmr.urdf", {});
  EXPECT_LT(drawn_triangles(RobotVisuals(model)), kRobotTriangleBudget);
}

}  // namespace
}  // namespace wmr
