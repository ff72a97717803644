#pragma once

#include <array>

namespace wmr {

/// Extra mass rigidly attached to the chassis.
struct PayloadConfig {
  double mass{0.0};                  // [kg], > 0 when present
  std::array<double, 3> position{};  // of its centre of mass in base_link [m]
  std::array<double, 3> inertia{};   // principal moments about its COM, ixx iyy izz [kg m^2]
};

}  // namespace wmr
