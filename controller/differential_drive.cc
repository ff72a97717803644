#include "controller/differential_drive.h"

#include <algorithm>
#include <cmath>

namespace wmr {

DifferentialDrive::DifferentialDrive(double wheel_radius, double track_width)
    : wheel_radius_(wheel_radius), track_width_(track_width) {}

WheelSpeeds DifferentialDrive::wheel_speeds(const BodyVelocity& body) const {
  const double half_track = 0.5 * track_width_;
  return {(body.v - body.w * half_track) / wheel_radius_,
          (body.v + body.w * half_track) / wheel_radius_};
}

BodyVelocity DifferentialDrive::body_velocity(const WheelSpeeds& wheels) const {
  return {0.5 * wheel_radius_ * (wheels.right + wheels.left),
          wheel_radius_ * (wheels.right - wheels.left) / track_width_};
}

WheelSpeeds DifferentialDrive::limited_wheel_speeds(const BodyVelocity& body,
                                                    double wheel_speed_max) const {
  const WheelSpeeds wheels = wheel_speeds(body);
  const double largest = std::max(std::abs(wheels.left), std::abs(wheels.right));
  if (largest <= wheel_speed_max) return wheels;
  const double scale = wheel_speed_max / largest;
  return {wheels.left * scale, wheels.right * scale};
}

}  // namespace wmr
