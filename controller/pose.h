#pragma once

// Installed for plugins (controller/plugin/wmrsim/controller_plugin.h): no includes.

namespace wmr {

/// A planar pose: position of the axle centre and heading.
struct Pose2 {
  double x{0.0};      // [m]
  double y{0.0};      // [m]
  double theta{0.0};  // [rad], counter-clockwise from the world x axis
};

}  // namespace wmr
