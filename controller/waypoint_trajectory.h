#pragma once

#include <cstddef>
#include <vector>

#include "controller/cubic_spline.h"
#include "controller/reference_trajectory.h"

namespace wmr {

/// A path through waypoints q_0..q_n (n >= 1) driven at constant speed V.
///
/// Shape: P(s) = (X(s), Y(s)), each the natural cubic spline (controller/cubic_spline.h)
/// through its coordinates over the cumulative chord length s_0 = 0,
/// s_{i+1} = s_i + |q_{i+1} - q_i|, which keeps |P'(s)| near 1 between unevenly spaced
/// points. Natural ends: nothing in a list of points fixes the curvature at its ends,
/// and zero curvature there makes the path leave the first point and reach the last
/// one straight (it continues straight past both ends, still C²); the natural spline
/// is also the one that bends least (it minimises the integral of |P''|^2 over s).
///
/// Timing: with the arc length sigma(s) = integral_0^s |P'(r)| dr, the reference at time
/// t is P(s(t)) where sigma(s(t)) = V t, so
///   p' = P' s',  s' = V / |P'|,      p'' = P'' s'^2 + P' s'',  s'' = -V^2 (P' . P'') / |P'|^4,
/// hence |p'| = V exactly (to rounding), u_r' = 0 and w_r = V times the curvature. The
/// position is where the arc length reaches V t to within the quadrature of sigma
/// (5-point Gauss-Legendre on 8 sub-intervals of each waypoint interval) and the
/// Newton solve for s (to 1e-12 m): far below a micrometre for any sensible spacing.
/// REQUIRES (checked where it matters, not here): P' never vanishes, i.e. the points
/// do not double back so sharply that the spline stops and turns.
class WaypointTrajectory final : public ReferenceTrajectory {
 public:
  /// points [m], speed V [m/s]. Throws std::invalid_argument when there are fewer than
  /// 2 points, a point is not finite or equals the one before it (naming its index), the
  /// polygon through them is longer than the largest double, or V is not a positive
  /// finite number.
  WaypointTrajectory(const std::vector<Eigen::Vector2d>& points, double speed);

  PathDerivatives path_at(double t) const override;

  /// Arc length of the spline from the first to the last point [m].
  double length() const { return arc_at_point_.back(); }
  /// length() / V [s]: when the reference reaches the last point.
  double end_time() const { return length() / speed_; }
  /// Arc length [m] from the first point to each point; point i is reached at
  /// arc_lengths()[i] / V.
  const std::vector<double>& arc_lengths() const { return arc_at_point_; }

 private:
  struct Geometry {
    Eigen::Vector2d position;  // P(s) [m]
    Eigen::Vector2d first;     // P'(s) [-]
    Eigen::Vector2d second;    // P''(s) [1/m]
  };

  Geometry geometry(std::size_t piece, double s) const;
  /// integral of |P'| over [from, to] within one piece [m], by Gauss-Legendre on
  /// `subintervals` equal panels.
  double arc_on_piece(std::size_t piece, double from, double to, int subintervals) const;
  /// The parameter s at which the arc length is `arc`, 0 < arc < length().
  double parameter_at(double arc) const;

  double speed_;  // V [m/s]
  CubicSpline x_;
  CubicSpline y_;
  std::vector<double> arc_at_point_;  // sigma(s_i) [m]
  std::vector<double> arc_at_panel_;  // sigma at each of the kSubintervals panels' ends [m]
};

}  // namespace wmr
