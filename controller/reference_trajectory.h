#pragma once

#include <Eigen/Core>

#include "controller/pose.h"
#include "controller/reference_sample.h"

namespace wmr {

/// Position and its first two time derivatives of a planar path at one instant.
struct PathDerivatives {
  Eigen::Vector2d position{Eigen::Vector2d::Zero()};      // [m]
  Eigen::Vector2d velocity{Eigen::Vector2d::Zero()};      // [m/s]
  Eigen::Vector2d acceleration{Eigen::Vector2d::Zero()};  // [m/s^2]
};

/// Turns a path's analytic derivatives into the reference robot's state:
///   u_r = |p'|,  theta_r = atan2(y', x'),  w_r = (x' y'' - y' x'') / |p'|^2,
///   u_r' = (x' x'' + y' y'') / |p'|.
/// REQUIRES: |p'| > 0 (a path that stops has no defined heading).
ReferenceSample reference_from_path(const PathDerivatives& path);

/// A time-parameterised reference path for the tracking controller.
class ReferenceTrajectory {
 public:
  virtual ~ReferenceTrajectory() = default;

  /// The path and its analytic first and second derivatives at time t [s].
  virtual PathDerivatives path_at(double t) const = 0;

  /// The reference robot's state at time t [s].
  ReferenceSample sample(double t) const { return reference_from_path(path_at(t)); }
};

}  // namespace wmr
