#pragma once

// Installed for plugins (controller/plugin/wmrsim/controller_plugin.h): no includes.

namespace wmr {

/// A body-velocity command.
struct BodyVelocity {
  double v{0.0};  // forward speed of the axle centre [m/s]
  double w{0.0};  // yaw rate [rad/s]
};

}  // namespace wmr
