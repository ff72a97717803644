#pragma once

#include <limits>

#include "controller/body_velocity.h"

namespace wmr {

/// Limits on how fast the command may change (ros2's speed_limiter: acceleration and jerk
/// per channel); infinite: no limit.
struct CommandRateLimits {
  double v_acceleration{std::numeric_limits<double>::infinity()};  // [m/s^2], > 0
  double w_acceleration{std::numeric_limits<double>::infinity()};  // [rad/s^2], > 0
  double v_jerk{std::numeric_limits<double>::infinity()};          // [m/s^3], > 0
  double w_jerk{std::numeric_limits<double>::infinity()};          // [rad/s^3], > 0
};

/// Acceleration and jerk limits on a command sent every period h, per channel (v, w):
/// with u0 and u1 the last two commands sent,
///   jerk:         a = (u - u0) / h is kept within (u0 - u1) / h +- j_max h,
///   acceleration: a within +- a_max,
/// so u = u0 + a h. The first command starts from the given velocity at rest in
/// acceleration. A channel whose limits are both infinite passes unchanged (bit for bit).
class RateLimiter {
 public:
  RateLimiter(const CommandRateLimits& limits, double period, const BodyVelocity& initial);

  /// The command to send instead of `command`; remembers it.
  BodyVelocity limit(const BodyVelocity& command);

 private:
  struct Channel {
    double acceleration_max, jerk_max;
    double last, before_last;  // u0, u1
    double limit(double u, double h);
  };
  double period_;
  Channel v_, w_;
};

}  // namespace wmr
