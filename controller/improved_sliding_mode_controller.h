#pragma once

#include <optional>

#include "controller/tracking_controller.h"

namespace wmr {

/// Gains of the improved sliding-mode law (paper section 2.4-2.5).
struct ImprovedSlidingModeGains {
  double c{1.0};                 // weight of the virtual feedback c f(k w) y_e [-], >= 0
  double k{1.0};                 // slope of the shaping function f(k w) [s/rad], >= 0
  double eps1{1.0};              // sigmoid reaching gain of s1 [m/s], >= 0
  double eps2{1.0};              // sigmoid reaching gain of s2 [rad/s], >= 0
  double h1{1.0};                // proportional reaching gain of s1 [1/s], >= 0
  double h2{1.0};                // proportional reaching gain of s2 [1/s], >= 0
  double lookahead{0.0};         // look-ahead offset a [m]; the paper sets a = 0
  double denominator_min{1e-3};  // floor on |1 + alpha_y (x_e + a)| [-], > 0
};

/// The paper's improved sliding-mode tracking law, eq. 16-20 with the signs of
/// README.md beside this file, "The control law". Surfaces (eq. 16), f = tanh:
///   s1 = x_e - c f(k w) y_e,    s2 = phi_e + arctan(u_r y_e).
/// Reaching law (eq. 17), sig(s) = (1 - e^-s)/(1 + e^-s):
///   s_i' = -eps_i sig(s_i) - h_i s_i.
/// Law (eq. 19), alpha_u = y_e / (1 + (u_r y_e)^2), alpha_y = u_r / (1 + (u_r y_e)^2):
///   w = [w_r + alpha_u u_r' + alpha_y (u_r sin phi_e + a w_r cos phi_e)
///        + eps2 sig(s2) + h2 s2] / [1 + alpha_y (x_e + a)]
///   u = y_e w + u_r cos phi_e - a w_r sin phi_e - c k f'(k w) w' y_e - c f(k w) y_e'
///       + eps1 sig(s1) + h1 s1.
/// The law is implicit in w (s1 holds f(k w)): w is computed first, then used in
/// f(k w), in y_e' (error dynamics) and in the backward difference
/// w' = (w[k] - w[k-1]) / h over the control period h, w[k-1] being the previous
/// unsaturated w; w' = 0 at the first step.
class ImprovedSlidingModeController final : public TrackingController {
 public:
  /// REQUIRES: control_period h [s] > 0; gains as documented.
  ImprovedSlidingModeController(const ImprovedSlidingModeGains& gains, double control_period);

  ControllerOutput update(const ReferenceSample& reference, const Pose2& pose) override;
  void reset() override { previous_w_.reset(); }
  std::string_view name() const override { return "improved_smc"; }

 private:
  ImprovedSlidingModeGains gains_;
  double control_period_;             // [s]
  std::optional<double> previous_w_;  // unsaturated w of the previous step [rad/s]
};

}  // namespace wmr
