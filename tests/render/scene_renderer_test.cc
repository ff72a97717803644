// Tests render/scene_renderer.h: the robot, the paths and the overlay land where the
// camera puts them, in their colours, and rendering is deterministic.
#include "render/scene_renderer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "render/gl_context.h"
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

}  // namespace
}  // namespace wmr
