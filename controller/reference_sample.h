#pragma once

// Installed for plugins (controller/plugin/wmrsim/controller_plugin.h): it includes its
// sibling by file name, so that it resolves the same in the source and the install tree.
#include "pose.h"

namespace wmr {

/// The reference robot's state at one instant (paper eq. 8-10).
struct ReferenceSample {
  Pose2 pose;           // reference pose; theta = atan2(y', x') (eq. 9, k = 0: forward)
  double u_r{0.0};      // reference linear speed [m/s], +sqrt(x'^2 + y'^2) (eq. 8)
  double w_r{0.0};      // reference angular speed [rad/s] (eq. 10)
  double u_r_dot{0.0};  // reference linear acceleration [m/s^2]
};

}  // namespace wmr
