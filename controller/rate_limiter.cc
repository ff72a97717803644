#include "controller/rate_limiter.h"

#include <algorithm>
#include <cmath>

namespace wmr {

RateLimiter::RateLimiter(const CommandRateLimits& limits, double period,
                         const BodyVelocity& initial)
    : period_(period),
      v_{limits.v_acceleration, limits.v_jerk, initial.v, initial.v},
      w_{limits.w_acceleration, limits.w_jerk, initial.w, initial.w} {}

double RateLimiter::Channel::limit(double u, double h) {
  if (std::isinf(acceleration_max) && std::isinf(jerk_max)) {
    before_last = last;
    last = u;
    return u;
  }
  const double previous_acceleration = (last - before_last) / h;
  double acceleration = (u - last) / h;
  acceleration = std::clamp(acceleration, previous_acceleration - jerk_max * h,
                            previous_acceleration + jerk_max * h);
  acceleration = std::clamp(acceleration, -acceleration_max, acceleration_max);
  before_last = last;
  last += acceleration * h;
  return last;
}

BodyVelocity RateLimiter::limit(const BodyVelocity& command) {
  return {v_.limit(command.v, period_), w_.limit(command.w, period_)};
}

}  // namespace wmr
