#include "controller/heading_surface.h"

#include <cmath>

namespace wmr {

double heading_surface(const TrackingError& e, double u_r) {
  return e.phi_e + std::atan(u_r * e.y_e);
}

HeadingSurfaceTurnRate heading_surface_turn_rate(const TrackingError& e,
                                                 const ReferenceSample& reference, double lookahead,
                                                 double reaching, double denominator_min) {
  const double u_r = reference.u_r;
  const double w_r = reference.w_r;
  const double a = lookahead;
  const double q = 1.0 + (u_r * e.y_e) * (u_r * e.y_e);
  const double alpha_u = e.y_e / q;  // d arctan(u_r y_e) / d u_r
  const double alpha_y = u_r / q;    // d arctan(u_r y_e) / d y_e

  const double numerator = w_r + alpha_u * reference.u_r_dot +
                           alpha_y * (u_r * std::sin(e.phi_e) + a * w_r * std::cos(e.phi_e)) +
                           reaching;
  double denominator = 1.0 + alpha_y * (e.x_e + a);
  HeadingSurfaceTurnRate result;
  if (std::abs(denominator) < denominator_min) {
    denominator = denominator < 0.0 ? -denominator_min : denominator_min;
    result.guarded = true;
  }
  result.w = numerator / denominator;
  return result;
}

}  // namespace wmr
