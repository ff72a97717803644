#pragma once

#include <Eigen/Core>
#include <array>

#include "controller/pose.h"

namespace wmr {

/// An axis-aligned rectangle of the ground [m].
struct GroundBounds {
  double x_min{0.0};
  double x_max{0.0};
  double y_min{0.0};
  double y_max{0.0};
};

/// A camera as the two OpenGL matrices: world to eye (right-handed, looking down -z)
/// and eye to clip space.
struct CameraView {
  Eigen::Matrix4d view{Eigen::Matrix4d::Identity()};
  Eigen::Matrix4d projection{Eigen::Matrix4d::Identity()};

  /// Where a world point lands in a `width` x `height` image [px]: x to the right, y
  /// down from the top-left corner (pixel (i, j) covers [i, i+1) x [j, j+1)).
  Eigen::Vector2d project(const Eigen::Vector3d& world, int width, int height) const;
};

/// A perspective camera at `eye` looking at `target` with world z up; `fov_y` [rad],
/// `aspect` = width / height. REQUIRES: eye != target, not looking straight down.
CameraView look_at_camera(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, double fov_y,
                          double aspect);

/// The chase camera, turning with the robot's heading: 2.4 s m behind it, 1.2 s m to its
/// right and 1.6 s m up, looking at a point 0.8 s m ahead of it and 0.1 s m up, where s
/// is the robot's size relative to the paper robot (ViewScale::ratio, > 0), so that
/// any robot fills the frame as the paper robot (s = 1) does.
CameraView follow_camera(const Pose2& robot, double aspect, double scale = 1.0);

/// Straight down, orthographic, world x to the right and y up in the image, showing
/// all of `bounds` (centred, the shorter side padded to the image's aspect).
CameraView top_camera(const GroundBounds& bounds, double aspect);

/// A perspective camera at a fixed pose (the scenario's camera_position/target [m]).
CameraView fixed_camera(const std::array<double, 3>& eye, const std::array<double, 3>& target,
                        double aspect);

}  // namespace wmr
