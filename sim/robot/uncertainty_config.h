#pragma once

#include <array>

namespace wmr {

/// How the simulated robot differs from its URDF, the nominal robot that the controller
/// and the odometry keep using: each factor is true / nominal (1: no error).
struct UncertaintyConfig {
  std::array<double, 2> wheel_radius_scale{1.0, 1.0};  // left, right drive wheels [-], > 0
  double track_width_scale{1.0};  // drive joints' lateral distance from the axle centre [-], > 0
  double mass_scale{1.0};         // every URDF link's mass and inertia (not a payload) [-], > 0
};

}  // namespace wmr
