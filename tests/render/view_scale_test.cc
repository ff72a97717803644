// Tests render/view_scale.h: the size rule (1 for the paper robot), what scales with it,
// and its effect on frames: a 0.2 m robot fills a follow frame as the paper robot does,
// and the reference marker keeps its size beside it.
#include "render/view_scale.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "render/gl_context.h"
#include "render/scene_renderer.h"
#include "tests/render/render_test_files.h"
#include "tests/render/render_test_support.h"

namespace wmr {
namespace {

Eigen::AlignedBox3d box_of_length(double length) {
  return Eigen::AlignedBox3d(Eigen::Vector3d(-0.3 * length, -0.1, 0.0),
                             Eigen::Vector3d(0.7 * length, 0.1, 0.2));
}

TEST(ViewScaleTest, PaperRobotIsScaleOneAndKeepsItsSizes) {
  const RobotModel paper = load_robot_model(
      std::filesystem::path(WMRSIM_SOURCE_DIR) / "robots" / "paper_wmr" / "paper_wmr.urdf", {});
  const ViewScale scale = view_scale(paper.track_width, RobotVisuals(paper).rest_bounds());
  // Its chassis shell (0.70 m) is longer than its track (0.504 m).
  EXPECT_EQ(scale.robot_size, 0.70);
  EXPECT_EQ(scale.ratio, 1.0);  // exactly: the paper robot's frames are unchanged
  EXPECT_EQ(scale.marker_radius(), 0.05);
  EXPECT_EQ(scale.marker_height(), 0.30);
  EXPECT_EQ(scale.ground_margin(), 0.6);
  for (const CameraMode camera : {CameraMode::kFollow, CameraMode::kTop, CameraMode::kFixed}) {
    EXPECT_EQ(scale.reference_path_width(camera), 3.0f);
    EXPECT_EQ(scale.truth_trail_width(camera), 4.0f);
    EXPECT_EQ(scale.odometry_trail_width(camera), 2.0f);
  }
}

TEST(ViewScaleTest, SizeIsTheLargerOfTrackAndLengthToTheMillimetre) {
  EXPECT_DOUBLE_EQ(view_scale(0.5, box_of_length(0.3)).robot_size, 0.5);     // track wins
  EXPECT_DOUBLE_EQ(view_scale(0.15, box_of_length(0.35)).robot_size, 0.35);  // length wins
  EXPECT_DOUBLE_EQ(view_scale(0.15, box_of_length(0.35)).ratio, 0.5);
  EXPECT_DOUBLE_EQ(view_scale(0.15, box_of_length(0.20004)).robot_size, 0.2);
  EXPECT_DOUBLE_EQ(view_scale(0.15, Eigen::AlignedBox3d()).robot_size, 0.15);  // no visuals
  EXPECT_EQ(view_scale(0.0, Eigen::AlignedBox3d()).ratio, 1.0);                // nothing to go by
  const ViewScale half = view_scale(0.15, box_of_length(0.35));
  EXPECT_DOUBLE_EQ(half.marker_radius(), 0.025);
  EXPECT_DOUBLE_EQ(half.marker_height(), 0.15);
  EXPECT_DOUBLE_EQ(half.ground_margin(), 0.3);
}

TEST(ViewScaleTest, LineWidthsScaleOutsideTheFollowCamera) {
  ViewScale scale{0.35, 0.5};
  // The follow camera's distance already scales: its widths stay.
  EXPECT_EQ(scale.reference_path_width(CameraMode::kFollow), 3.0f);
  EXPECT_EQ(scale.truth_trail_width(CameraMode::kFollow), 4.0f);
  EXPECT_EQ(scale.odometry_trail_width(CameraMode::kFollow), 2.0f);
  EXPECT_EQ(scale.truth_trail_width(CameraMode::kTop), 2.0f);
  EXPECT_EQ(scale.odometry_trail_width(CameraMode::kFixed), 1.0f);
  scale = {1.4, 2.0};
  EXPECT_EQ(scale.reference_path_width(CameraMode::kTop), 6.0f);
  EXPECT_EQ(scale.truth_trail_width(CameraMode::kTop), 8.0f);
  EXPECT_EQ(scale.odometry_trail_width(CameraMode::kTop), 4.0f);
  scale = {0.07, 0.1};  // never thinner than 2, 2 and 1 px
  EXPECT_EQ(scale.reference_path_width(CameraMode::kFixed), 2.0f);
  EXPECT_EQ(scale.truth_trail_width(CameraMode::kFixed), 2.0f);
  EXPECT_EQ(scale.odometry_trail_width(CameraMode::kFixed), 1.0f);
}

// The pixel box of what is drawn in robot colours (saturated or dark, not the reference
// orange) in a 640 x 480 follow frame, inside the area the status panel (top) and the
// legend (bottom left) leave free.
struct PixelBox {
  int x_min{640}, x_max{-1}, y_min{480}, y_max{-1};
  int count{0};
  int width() const { return x_max - x_min + 1; }
  int height() const { return y_max - y_min + 1; }
};

constexpr int kWidth = 640, kHeight = 480;
constexpr int kFreeX = 170, kFreeTop = 110, kFreeBottom = 400;

PixelBox robot_pixels(const RgbImage& image) {
  PixelBox box;
  for (int y = kFreeTop; y < kFreeBottom; ++y) {
    for (int x = kFreeX; x < image.width; ++x) {
      const std::uint8_t* p = image.at(x, y);
      const int hi = std::max({p[0], p[1], p[2]}), lo = std::min({p[0], p[1], p[2]});
      if ((hi - lo <= 40 && hi >= 110) || testing::near_colour(p, SceneColours::kReference, 40)) {
        continue;
      }
      box = {std::min(box.x_min, x), std::max(box.x_max, x), std::min(box.y_min, y),
             std::max(box.y_max, y), box.count + 1};
    }
  }
  return box;
}

// The pixels that differ between two frames.
PixelBox changed_pixels(const RgbImage& a, const RgbImage& b) {
  PixelBox box;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      if (std::equal(a.at(x, y), a.at(x, y) + 3, b.at(x, y))) continue;
      box = {std::min(box.x_min, x), std::max(box.x_max, x), std::min(box.y_min, y),
             std::max(box.y_max, y), box.count + 1};
    }
  }
  return box;
}

class FollowFrameScaleTest : public testing::ScratchFolderTest {
 protected:
  // Follow frames of `robot` at a pose clear of the reference path (3 m right of the
  // circle), with the reference marker `marker_ahead` robot sizes ahead and half a size
  // to the left, or behind the camera when unset.
  struct Frames {
    RgbImage image;
    double ratio{0.0};
  };
  Frames render(const RobotModel& robot, std::optional<double> marker_ahead) {
    Scenario scenario = testing::short_circle_scenario(6.3, CameraMode::kFollow, kWidth, kHeight);
    scenario.robot = robot;
    SceneRenderer renderer(scenario, make_offscreen_gl_context(kWidth, kHeight));
    const double size = renderer.view_scale().robot_size;
    FrameState state;
    state.pose = {0.0, -3.0, 0.0};
    const double ahead = marker_ahead.value_or(-20.0);
    state.reference = {ahead * size, -3.0 + (marker_ahead ? 0.5 * size : 0.0), 0.0};
    return {renderer.render(state, GroundTrail(), GroundTrail()), renderer.view_scale().ratio};
  }
  RobotModel small_robot() {
    return testing::load_test_robot(dir_ / "small", testing::box_robot_urdf(0.2 / 0.7));
  }
  RobotModel paper_robot() {
    return load_robot_model(
        std::filesystem::path(WMRSIM_SOURCE_DIR) / "robots" / "paper_wmr" / "paper_wmr.urdf", {});
  }
};

// Its box in the frame, as fractions of the image, within the free area.
void expect_inside_free_area(const PixelBox& box) {
  EXPECT_GT(box.count, 0);
  EXPECT_GT(box.x_min, kFreeX);
  EXPECT_GT(box.y_min, kFreeTop);
  EXPECT_LT(box.y_max, kFreeBottom - 1);
  EXPECT_LT(box.x_max, kWidth - 1);
}

TEST_F(FollowFrameScaleTest, SmallRobotFillsAFollowFrameAsThePaperRobotDoes) {
  const Frames small = render(small_robot(), std::nullopt);
  EXPECT_NEAR(small.ratio, 0.2 / 0.7, 1e-12);
  const PixelBox paper = robot_pixels(render(paper_robot(), std::nullopt).image);
  const PixelBox box = robot_pixels(small.image);
  expect_inside_free_area(paper);
  expect_inside_free_area(box);
  // Measured: the paper robot 110 x 88 px of 640 x 480 (0.17 x 0.18 of the image), the
  // 0.2 m box robot in its proportions 117 x 91 px (square corners, no white arrow).
  // 10 % apart at most; a camera that kept the paper robot's distance would show the
  // 0.2 m robot at 0.29 of the paper robot's size.
  EXPECT_NEAR(static_cast<double>(box.width()) / paper.width(), 1.0, 0.10)
      << box.width() << " px wide, the paper robot " << paper.width();
  EXPECT_NEAR(static_cast<double>(box.height()) / paper.height(), 1.0, 0.10)
      << box.height() << " px high, the paper robot " << paper.height();
  // And in the same place: centres within 10 px.
  EXPECT_NEAR((box.x_min + box.x_max) / 2.0, (paper.x_min + paper.x_max) / 2.0, 10.0);
  EXPECT_NEAR((box.y_min + box.y_max) / 2.0, (paper.y_min + paper.y_max) / 2.0, 10.0);
}

TEST_F(FollowFrameScaleTest, ScaledCopyOfARobotGivesTheSameFollowFrame) {
  // The box robot at k = 1 (0.70 m, s = 1) and at 0.2 m: the same shape, so the same
  // pixels but for rasterisation (measured: the same edges; 2 px allowed).
  const PixelBox large = robot_pixels(
      render(testing::load_test_robot(dir_ / "large", testing::box_robot_urdf(1.0)), std::nullopt)
          .image);
  const PixelBox small = robot_pixels(render(small_robot(), std::nullopt).image);
  expect_inside_free_area(large);
  EXPECT_NEAR(small.x_min, large.x_min, 2);
  EXPECT_NEAR(small.x_max, large.x_max, 2);
  EXPECT_NEAR(small.y_min, large.y_min, 2);
  EXPECT_NEAR(small.y_max, large.y_max, 2);
  EXPECT_NEAR(small.count, large.count, 0.03 * large.count);
}

TEST_F(FollowFrameScaleTest, ReferenceMarkerKeepsItsSizeBesideTheRobot) {
  // The marker, 1.5 robot sizes ahead and half a size left, is what changes when it
  // moves out of view. The camera and the marker both scale with the robot, so its
  // pixels match the paper robot's (measured: at most 1 px apart at each edge); an
  // unscaled 0.05 m ball at 0.30 m would stand 3.5 times as large beside the 0.2 m robot.
  const RobotModel small = small_robot(), paper = paper_robot();
  const RgbImage paper_without = render(paper, std::nullopt).image;
  const PixelBox a = changed_pixels(render(paper, 1.5).image, paper_without);
  const RgbImage small_without = render(small, std::nullopt).image;
  const PixelBox b = changed_pixels(render(small, 1.5).image, small_without);
  ASSERT_GT(a.height(), 20) << "the marker is out of view";
  EXPECT_NEAR(b.x_min, a.x_min, 2);
  EXPECT_NEAR(b.x_max, a.x_max, 2);
  EXPECT_NEAR(b.y_min, a.y_min, 2);
  EXPECT_NEAR(b.y_max, a.y_max, 2);
}

}  // namespace
}  // namespace wmr
