// Tests render/scene_renderer.h: the robot, the paths and the overlay land where the
// camera puts them, in their colours (a mesh's texture included), and rendering is
// deterministic.
#include "render/scene_renderer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "render/gl_context.h"
#include "tests/render/render_test_files.h"
#include "tests/render/render_test_support.h"

namespace wmr {
namespace {

using testing::count_pixels;
using testing::near_colour;

class SceneRendererTest : public ::testing::Test {
 protected:
  SceneRendererTest()
      : scenario_(testing::short_circle_scenario(6.3, CameraMode::kTop, 320, 240)),
        renderer_(scenario_, make_offscreen_gl_context(320, 240)) {
    // The robot on the circle's right-hand side at t = pi/2 (the circle of radius 1
    // about (0, 1) starts at the origin heading +x): at (1, 1) heading +y.
    state_.t = 1.5707963;
    state_.pose = {1.0, 1.0, 1.5707963};
    state_.reference = {0.0, 2.0, 3.14159};  // elsewhere, so it cannot cover the chassis
    for (int i = 0; i <= 157; ++i) {
      const double a = 0.01 * i;
      truth_.add(std::sin(a), 1 - std::cos(a));
    }
  }

  Scenario scenario_;
  SceneRenderer renderer_;
  FrameState state_;
  GroundTrail truth_;
  GroundTrail odometry_;
};

TEST_F(SceneRendererTest, ChassisAppearsAtItsProjectedPixelInItsColour) {
  const RgbImage& image = renderer_.render(state_, truth_, odometry_);
  const CameraView camera = renderer_.camera(state_);
  // A lid point clear of the heading arrow: base_link (-0.13, 0.17, 0.22) m; heading
  // +y turns base x to world +y and base y to world -x.
  const Eigen::Vector3d lid(1.0 - 0.17, 1.0 - 0.13, 0.22);
  const Eigen::Vector2d pixel = camera.project(lid, image.width, image.height);
  ASSERT_GT(pixel.x(), 0);
  ASSERT_LT(pixel.x(), image.width);
  ASSERT_GT(pixel.y(), 0);
  ASSERT_LT(pixel.y(), image.height);
  const std::uint8_t* p = image.at(static_cast<int>(pixel.x()), static_cast<int>(pixel.y()));
  // chassis_blue (0.16, 0.38, 0.74) lit from above: blue well ahead of red and green.
  EXPECT_GT(p[2], 120) << "rgb " << int{p[0]} << " " << int{p[1]} << " " << int{p[2]};
  EXPECT_GT(p[2] - p[0], 80);
  EXPECT_GT(p[2] - p[1], 40);

  // 0.6 m further out along world +x there is only ground.
  const Eigen::Vector2d beside = camera.project({1.6, 1.0, 0.0}, image.width, image.height);
  const std::uint8_t* g = image.at(static_cast<int>(beside.x()), static_cast<int>(beside.y()));
  EXPECT_TRUE(near_colour(g, SceneColours::kGround, 12) || near_colour(g, SceneColours::kGrid, 40));
}

TEST_F(SceneRendererTest, ReferencePathAndTrailArePresentInTheirColours) {
  const RgbImage& image = renderer_.render(state_, truth_, odometry_);
  const CameraView camera = renderer_.camera(state_);
  // The dashed reference circle: about 2 pi m at some 60 px/m, three-quarters dashes,
  // 3 px wide; the legend swatch adds a few.
  EXPECT_GT(count_pixels(image, SceneColours::kReference, 10), 400);
  // Three quarters of the circle's points, sampled away from the trail, have the
  // reference colour within 3 px (dashes leave gaps).
  int hits = 0, samples = 0;
  for (double a = 2.0; a < 6.0; a += 0.1, ++samples) {
    const Eigen::Vector2d c =
        camera.project({std::sin(a), 1 - std::cos(a), 0.0}, image.width, image.height);
    bool hit = false;
    for (int dy = -3; dy <= 3 && !hit; ++dy) {
      for (int dx = -3; dx <= 3 && !hit; ++dx) {
        hit = near_colour(image.at(static_cast<int>(c.x()) + dx, static_cast<int>(c.y()) + dy),
                          SceneColours::kReference, 10);
      }
    }
    hits += hit;
  }
  EXPECT_GE(hits, samples * 3 / 4) << hits << " of " << samples;
  EXPECT_GT(count_pixels(image, SceneColours::kTruth, 10), 150);
}

TEST_F(SceneRendererTest, TwoRendersOfOneStateAreIdentical) {
  const RgbImage first = renderer_.render(state_, truth_, odometry_);
  FrameState other = state_;
  other.pose.x += 0.3;
  renderer_.render(other, truth_, odometry_);  // something else in between
  const RgbImage& second = renderer_.render(state_, truth_, odometry_);
  EXPECT_EQ(first.pixels, second.pixels);

  SceneRenderer fresh(scenario_, make_offscreen_gl_context(320, 240));
  EXPECT_EQ(first.pixels, fresh.render(state_, truth_, odometry_).pixels);
}

TEST_F(SceneRendererTest, WheelMarkerMovesWhenTheWheelTurns) {
  const RgbImage still = renderer_.render(state_, truth_, odometry_);
  FrameState turned = state_;
  turned.wheel_angle_r = 1.5;  // about a quarter turn of the right wheel only
  const RgbImage& moved = renderer_.render(turned, truth_, odometry_);
  int changed = 0;
  for (std::size_t i = 0; i < still.pixels.size(); ++i)
    changed += still.pixels[i] != moved.pixels[i];
  EXPECT_GT(changed, 3);
}

// A robot whose chassis is a 0.6 x 0.4 x 0.1 m box mesh textured in four quadrants,
// seen from the top camera.
class TexturedMeshTest : public testing::ScratchFolderTest {
 protected:
  static constexpr std::array<std::array<std::uint8_t, 3>, 4> kQuadrants{
      {{220, 40, 40}, {40, 200, 60}, {40, 70, 220}, {230, 210, 40}}};

  // The frame with the chassis drawn from `mesh_file` (relative to dir_).
  RgbImage render_chassis(const std::string& mesh_file) {
    scenario_ = testing::short_circle_scenario(6.3, CameraMode::kTop, 320, 240);
    scenario_.robot = testing::load_test_robot(
        dir_, testing::box_robot_urdf(1.0, "<mesh filename=\"" + mesh_file + "\"/>"));
    state_.pose = {0.0, 1.0, 0.0};           // the circle's centre, heading +x
    state_.reference = {0.0, 2.0, 3.14159};  // clear of the chassis
    SceneRenderer renderer(scenario_, make_offscreen_gl_context(320, 240));
    camera_ = renderer.camera(state_);
    return renderer.render(state_, GroundTrail(), GroundTrail());
  }

  // The pixel showing the top face's point at (+-0.15, +-0.1) about its centre; the
  // face lies 0.05 m above the visual origin (0.12, 0, 0.12) of base_link.
  const std::uint8_t* top_face_pixel(const RgbImage& image, double dx, double dy) const {
    const RobotVisuals visuals(scenario_.robot);
    const Eigen::Isometry3d base = visuals.link_poses(state_.pose, 0.0, 0.0)[0];
    const Eigen::Vector3d world = base * Eigen::Vector3d(0.12 + dx, dy, 0.17);
    const Eigen::Vector2d pixel = camera_.project(world, image.width, image.height);
    return image.at(static_cast<int>(pixel.x()), static_cast<int>(pixel.y()));
  }

  // Each quadrant of the top face shows its texture colour. The top face is lit to
  // within a few levels of full white (measured: at most 1 off per channel); 24 leaves
  // room for filtering at the quadrant edges while staying far from the next colour.
  void expect_quadrants(const RgbImage& image) {
    // u runs along +x and v along +y; the image's top-left texel sits at u = 0, v = 1:
    // rear left. Then front left, rear right, front right.
    const double points[4][2] = {{-0.15, 0.1}, {0.15, 0.1}, {-0.15, -0.1}, {0.15, -0.1}};
    for (std::size_t q = 0; q < 4; ++q) {
      const std::uint8_t* p = top_face_pixel(image, points[q][0], points[q][1]);
      EXPECT_TRUE(near_colour(p, kQuadrants[q], 24))
          << "quadrant " << q << ": rgb " << int{p[0]} << " " << int{p[1]} << " " << int{p[2]};
    }
  }

  Scenario scenario_;
  FrameState state_;
  CameraView camera_;
};

TEST_F(TexturedMeshTest, TexturedColladaShowsItsTextureColoursWhereTheyMap) {
  testing::write_png_file(dir_ / "meshes" / "skin.png", testing::quadrant_image(64, kQuadrants));
  testing::BoxFile box;
  box.size = {0.6, 0.4, 0.1};
  box.texture = "skin.png";
  testing::write_text(dir_ / "meshes" / "chassis.dae", testing::box_collada(box));
  expect_quadrants(render_chassis("meshes/chassis.dae"));
}

TEST_F(TexturedMeshTest, TexturedObjWithAJpegShowsItsTextureColours) {
  testing::write_jpeg_file(dir_ / "skin.jpg", testing::quadrant_image(64, kQuadrants));
  testing::BoxFile box;
  box.size = {0.6, 0.4, 0.1};
  box.texture = "skin.jpg";
  testing::write_box_obj(dir_, "chassis.obj", "chassis.mtl", box);
  expect_quadrants(render_chassis("chassis.obj"));
}

TEST_F(TexturedMeshTest, UntexturedMeshDrawsInItsUrdfColour) {
  // The same box without a texture: chassis_blue, as in the paper robot test above.
  testing::BoxFile box;
  box.size = {0.6, 0.4, 0.1};
  testing::write_text(dir_ / "chassis.dae", testing::box_collada(box));
  const RgbImage image = render_chassis("chassis.dae");
  for (const double dx : {-0.15, 0.15}) {
    const std::uint8_t* p = top_face_pixel(image, dx, 0.1);
    EXPECT_GT(p[2] - p[0], 80) << "rgb " << int{p[0]} << " " << int{p[1]} << " " << int{p[2]};
    EXPECT_GT(p[2] - p[1], 40);
  }
}

}  // namespace
}  // namespace wmr
