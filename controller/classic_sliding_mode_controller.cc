#include "controller/classic_sliding_mode_controller.h"

#include <cmath>

#include "controller/heading_surface.h"
#include "controller/sliding_functions.h"
#include "controller/tracking_error.h"

namespace wmr {

ClassicSlidingModeController::ClassicSlidingModeController(const ClassicSlidingModeGains& gains)
    : gains_(gains) {}

ControllerOutput ClassicSlidingModeController::update(const ReferenceSample& reference,
                                                      const Pose2& pose) {
  const ClassicSlidingModeGains& g = gains_;
  const double a = g.lookahead;
  const TrackingError e = tracking_error(reference.pose, pose, a);

  ControllerOutput out;
  out.s1 = e.x_e;
  out.s2 = heading_surface(e, reference.u_r);
  const double reaching2 = g.eps2 * switching(out.s2, g.boundary_layer) + g.h2 * out.s2;
  const HeadingSurfaceTurnRate turn =
      heading_surface_turn_rate(e, reference, a, reaching2, g.denominator_min);
  out.denominator_guarded = turn.guarded;

  const double u = e.y_e * turn.w + reference.u_r * std::cos(e.phi_e) -
                   a * reference.w_r * std::sin(e.phi_e) +
                   g.eps1 * switching(out.s1, g.boundary_layer) + g.h1 * out.s1;
  out.command = {u, turn.w};
  return out;
}

}  // namespace wmr
