#pragma once

#include "controller/body_velocity.h"

namespace wmr {

/// Symmetric limits on the commanded body velocity (paper section 3: 1.5 m/s, 1.5 rad/s).
struct CommandLimits {
  double v_max{1.5};  // [m/s], > 0
  double w_max{1.5};  // [rad/s], > 0
};

/// Clamps v and w independently to their limits, as the paper's limits act.
BodyVelocity saturate(const BodyVelocity& command, const CommandLimits& limits);

/// True when the command lies inside the limits (bounds included).
bool within_limits(const BodyVelocity& command, const CommandLimits& limits);

}  // namespace wmr
