#pragma once

#include <array>
#include <limits>
#include <string>

namespace wmr {

/// An external wrench on the robot during [start, start + duration), e.g. a push, a
/// gust or a tug on a link: what the paper's sliding-mode law claims to reject.
struct DisturbanceConfig {
  enum class Type { kForce, kTorque, kRandomForce };
  enum class Frame { kWorld, kBody };  // the axes `value` and `stddev` are given in
  Type type{Type::kForce};
  double start{0.0};                                         // [s], >= 0
  double duration{std::numeric_limits<double>::infinity()};  // [s], > 0
  std::array<double, 3> value{0.0, 0.0, 0.0};                // force [N] or torque [N m]
  // Random force: each axis a seeded Ornstein-Uhlenbeck process of this standard deviation
  // and correlation time (a gust that changes over ~correlation_time).
  std::array<double, 3> stddev{0.0, 0.0, 0.0};  // [N], >= 0
  double correlation_time{0.5};                 // [s], > 0
  Frame frame{Frame::kWorld};
  std::string link;  // the URDF link it acts on, at its centre of mass; empty: the base's
};

}  // namespace wmr
