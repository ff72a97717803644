#pragma once

#include "controller/command_limits.h"

namespace wmr {

/// Angular speeds of the two drive wheels [rad/s], positive driving forward.
struct WheelSpeeds {
  double left{0.0};
  double right{0.0};
};

/// Differential-drive kinematics of wheel radius r and track width b:
///   w_R = (v + w b/2) / r,  w_L = (v - w b/2) / r,
///   v = r (w_R + w_L) / 2,  w = r (w_R - w_L) / b.
class DifferentialDrive {
 public:
  /// wheel_radius r [m] > 0, track_width b [m] > 0 (distance between wheel contacts).
  DifferentialDrive(double wheel_radius, double track_width);

  WheelSpeeds wheel_speeds(const BodyVelocity& body) const;
  BodyVelocity body_velocity(const WheelSpeeds& wheels) const;

  /// Wheel speeds for `body`, scaled down together when either would exceed
  /// wheel_speed_max [rad/s]: the ratio w_R / w_L, and so the commanded curvature
  /// w / v, is kept while the speed along the path drops.
  WheelSpeeds limited_wheel_speeds(const BodyVelocity& body, double wheel_speed_max) const;

  double wheel_radius() const { return wheel_radius_; }
  double track_width() const { return track_width_; }

 private:
  double wheel_radius_;  // [m]
  double track_width_;   // [m]
};

}  // namespace wmr
