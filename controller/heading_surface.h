#pragma once

#include "controller/reference_trajectory.h"
#include "controller/tracking_error.h"

namespace wmr {

/// The heading sliding surface both sliding-mode laws share (paper eq. 16):
///   s2 = phi_e + arctan(u_r y_e).
double heading_surface(const TrackingError& e, double u_r);

/// The turn rate that makes s2 follow  s2' = -reaching  exactly (eq. 18-20), with
/// alpha_u = y_e / (1 + (u_r y_e)^2) and alpha_y = u_r / (1 + (u_r y_e)^2):
///   w = [w_r + alpha_u u_r' + alpha_y (u_r sin phi_e + a w_r cos phi_e) + reaching]
///       / [1 + alpha_y (x_e + a)].
/// The denominator can cross zero; its magnitude is held at or above
/// denominator_min (> 0), keeping its sign, and `guarded` says when that happened.
struct HeadingSurfaceTurnRate {
  double w{0.0};  // [rad/s]
  bool guarded{false};
};
HeadingSurfaceTurnRate heading_surface_turn_rate(const TrackingError& e,
                                                 const ReferenceSample& reference, double lookahead,
                                                 double reaching, double denominator_min);

}  // namespace wmr
