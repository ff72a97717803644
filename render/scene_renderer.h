#pragma once

#include <memory>
#include <string>
#include <vector>

#include "controller/pose.h"
#include "render/camera.h"
#include "render/gl_context.h"
#include "render/ground_trail.h"
#include "render/rgb_image.h"
#include "render/robot_visuals.h"
#include "render/text_painter.h"
#include "render/view_scale.h"
#include "render/world_shapes.h"
#include "sim/scenario/scenario.h"

namespace wmr {

/// What one frame shows of a run at one instant.
struct FrameState {
  double t{0.0};              // [s]
  Pose2 pose;                 // ground truth
  double wheel_angle_l{0.0};  // drive-wheel joint angles [rad]
  double wheel_angle_r{0.0};
  Pose2 reference;             // the reference at t
  double position_error{0.0};  // |reference - ground truth| [m]
  double v{0.0};               // true forward velocity [m/s]
  double w{0.0};               // true yaw rate [rad/s]
  double z{0.0};               // height of the axle centre's ground point [m]
  double roll{0.0};            // of the root link (PlantState) [rad]
  double pitch{0.0};
};

/// The colours of the world, shared by the scene, its legend and the tests.
struct SceneColours {
  static constexpr Rgb8 kReference{230, 159, 0};  // dashed reference path and its point
  static constexpr Rgb8 kTruth{204, 26, 38};      // ground-truth trail
  static constexpr Rgb8 kOdometry{0, 150, 110};   // odometry trail
  static constexpr Rgb8 kGround{217, 217, 212};
  static constexpr Rgb8 kGrid{150, 150, 150};  // 1 m lines
  static constexpr Rgb8 kSky{236, 241, 247};
  static constexpr Rgb8 kObstacle{176, 150, 118};  // obstacle boxes, lit
};

/// Colour of a friction patch of coefficient `mu`: icy blue at 0 through to brown
/// at 1.2 and above, so low-grip ground reads as ice.
Rgb8 friction_tint(double mu);

/// Draws a scenario's world, robot and overlay (render/README.md):
/// - ground with 1 m grid lines, friction patches tinted by mu;
/// - the whole reference path (dashed), the ground-truth and odometry trails so far,
///   a marker at the current reference point, a legend naming the three colours;
/// - the robot from its URDF visuals at the true pose, drive wheels at their angles;
/// - an overlay: time, controller, mode, position error, v and w.
/// Camera: the scenario's render.camera (follow, top or fixed). The follow camera, the
/// reference marker and the trails scale with the robot's size (ViewScale).
///
/// Rendering is deterministic: one state and trails give the same image, byte for
/// byte, on one machine. Not thread safe; the context must be current on the calling
/// thread (context().make_current()).
class SceneRenderer {
 public:
  /// Builds the static scene in `context` (current on the calling thread). Throws
  /// RenderError when a visual mesh or the font cannot be loaded.
  SceneRenderer(const Scenario& scenario, std::unique_ptr<OffscreenGlContext> context);
  /// The same with the robot's visuals already loaded (RobotVisuals needs no GL context:
  /// a caller may load them on another thread while it creates the context).
  SceneRenderer(const Scenario& scenario, std::unique_ptr<OffscreenGlContext> context,
                RobotVisuals robot);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  /// Renders one frame; the image stays valid until the next call.
  const RgbImage& render(const FrameState& state, const GroundTrail& truth,
                         const GroundTrail& odometry);
  /// Renders one frame into `image` (resized as needed), so that a caller can hand
  /// images to another thread without copying them.
  void render(const FrameState& state, const GroundTrail& truth, const GroundTrail& odometry,
              RgbImage& image);

  /// The camera render() uses for `state`.
  CameraView camera(const FrameState& state) const;

  /// The ground the top camera frames: the reference path and initial pose with a margin.
  const GroundBounds& path_bounds() const { return path_bounds_; }

  /// The robot's size and what scales with it.
  const ViewScale& view_scale() const { return view_; }

  OffscreenGlContext& context() { return *context_; }

 private:
  void draw_overlay(const FrameState& state, RgbImage& image);

  const Scenario& scenario_;
  std::unique_ptr<OffscreenGlContext> context_;
  RobotVisuals robot_;
  ViewScale view_;
  TextPainter text_;
  GroundBounds path_bounds_;
  std::vector<unsigned> part_lists_;     // one GL display list per robot visual part
  std::vector<unsigned> part_textures_;  // its GL texture, 0 when untextured
  unsigned ground_list_{0};              // ground, patches, grid and reference path
  unsigned marker_list_{0};              // the reference-point marker at the origin
  WorldShapes world_;                    // terrain and obstacles as drawn
  unsigned obstacle_list_{0};            // every obstacle box (0: none)
  unsigned surface_list_{0};             // a heightfield's surface (0: none)
  RgbImage image_;                       // render()'s own image
};

}  // namespace wmr
