#include "controller/improved_sliding_mode_controller.h"

#include <cmath>

#include "controller/heading_surface.h"
#include "controller/sliding_functions.h"
#include "controller/tracking_error.h"

namespace wmr {

ImprovedSlidingModeController::ImprovedSlidingModeController(const ImprovedSlidingModeGains& gains,
                                                             double control_period)
    : gains_(gains), control_period_(control_period) {}

ControllerOutput ImprovedSlidingModeController::update(const ReferenceSample& reference,
                                                       const Pose2& pose) {
  const ImprovedSlidingModeGains& g = gains_;
  const double a = g.lookahead;
  const TrackingError e = tracking_error(reference.pose, pose, a);

  ControllerOutput out;
  out.s2 = heading_surface(e, reference.u_r);
  const double reaching2 = g.eps2 * sigmoid_switch(out.s2) + g.h2 * out.s2;
  const HeadingSurfaceTurnRate turn =
      heading_surface_turn_rate(e, reference, a, reaching2, g.denominator_min);
  const double w = turn.w;
  out.denominator_guarded = turn.guarded;

  const double w_dot = previous_w_ ? (w - *previous_w_) / control_period_ : 0.0;
  previous_w_ = w;

  const double f = shaping(g.k * w);
  const double f_prime = shaping_derivative(g.k * w);
  // y_e' does not depend on u, so any u may be passed here.
  const double y_e_dot = tracking_error_rate(e, 0.0, w, reference.u_r, reference.w_r, a).y_e;
  out.s1 = e.x_e - g.c * f * e.y_e;

  const double u = e.y_e * w + reference.u_r * std::cos(e.phi_e) -
                   a * reference.w_r * std::sin(e.phi_e) - g.c * g.k * f_prime * w_dot * e.y_e -
                   g.c * f * y_e_dot + g.eps1 * sigmoid_switch(out.s1) + g.h1 * out.s1;
  out.command = {u, w};
  return out;
}

}  // namespace wmr
