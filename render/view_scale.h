#pragma once

#include <Eigen/Geometry>

#include "sim/scenario/scenario.h"

namespace wmr {

/// The paper robot's size by view_scale's rule: its 0.70 m chassis shell (longer than
/// its 0.504 m track), robots/paper_wmr [m].
inline constexpr double kPaperRobotSize = 0.70;

/// How large the robot is relative to the paper robot, and the sizes of the view that
/// follow it, so that a 0.2 m robot fills a follow frame as the paper robot does:
///
///   L = max(track width, length of the visuals at rest along x), to the millimetre
///   s = L / kPaperRobotSize                        (1 for the paper robot)
///
/// s scales the follow camera's offsets (follow_camera), the reference-point marker,
/// the ground margin of the top view and, in the top and fixed cameras, the widths of
/// the reference path and the trails. At s = 1 every size is the one drawn for the
/// paper robot.
struct ViewScale {
  double robot_size{kPaperRobotSize};  // L [m]
  double ratio{1.0};                   // s, > 0

  double marker_radius() const { return 0.05 * ratio; }  // reference-point ball [m]
  double marker_height() const { return 0.30 * ratio; }  // its centre above the ground [m]
  double ground_margin() const { return 0.6 * ratio; }   // top view, beyond the path [m]

  /// Line widths of the lines on the ground [px]: the paper robot's (dashed reference
  /// 3, ground-truth trail 4, odometry trail 2, drawn over the truth) in the follow
  /// camera, whose distance already scales with the robot; times s in the top and fixed
  /// cameras, but at least 2, 2 and 1 px so that dashes and both trails still show.
  float reference_path_width(CameraMode camera) const;
  float truth_trail_width(CameraMode camera) const;
  float odometry_trail_width(CameraMode camera) const;
};

/// The scale of a robot with drive-wheel `track_width` [m] whose visuals at rest fill
/// `rest_bounds` (RobotVisuals::rest_bounds) [m]. An empty box counts as no length;
/// when L rounds to 0 the scale is the paper robot's.
ViewScale view_scale(double track_width, const Eigen::AlignedBox3d& rest_bounds);

}  // namespace wmr
