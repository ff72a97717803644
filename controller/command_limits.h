#pragma once

namespace wmr {

/// A body-velocity command.
struct BodyVelocity {
  double v{0.0};  // forward speed of the axle centre [m/s]
  double w{0.0};  // yaw rate [rad/s]
};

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
