#pragma once

#include "controller/tracking_controller.h"

namespace wmr {

/// Gains of the classic sliding-mode baseline.
struct ClassicSlidingModeGains {
  double eps1{1.0};              // switching gain of s1 [m/s], >= 0
  double eps2{1.0};              // switching gain of s2 [rad/s], >= 0
  double h1{1.0};                // proportional reaching gain of s1 [1/s], >= 0
  double h2{1.0};                // proportional reaching gain of s2 [1/s], >= 0
  double boundary_layer{0.0};    // width of sat(s / width) replacing sgn(s); 0 = pure sgn
  double lookahead{0.0};         // look-ahead offset a [m]
  double denominator_min{1e-3};  // floor on |1 + alpha_y (x_e + a)| [-], > 0
};

/// A classic sliding-mode tracking law: the baseline the paper improves on.
/// Surfaces:  s1 = x_e,  s2 = phi_e + arctan(u_r y_e).
/// Reaching law:  s_i' = -eps_i sgn(s_i) - h_i s_i  (sgn -> sat(s/width) with a
/// boundary layer). Solving with the error dynamics of `tracking_error_rate`:
///   w = [w_r + alpha_u u_r' + alpha_y (u_r sin phi_e + a w_r cos phi_e)
///        + eps2 sgn(s2) + h2 s2] / [1 + alpha_y (x_e + a)]
///   u = y_e w + u_r cos phi_e - a w_r sin phi_e + eps1 sgn(s1) + h1 s1.
class ClassicSlidingModeController final : public TrackingController {
 public:
  explicit ClassicSlidingModeController(const ClassicSlidingModeGains& gains);

  ControllerOutput update(const ReferenceSample& reference, const Pose2& pose) override;
  void reset() override {}
  std::string_view name() const override { return "classic_smc"; }

 private:
  ClassicSlidingModeGains gains_;
};

}  // namespace wmr
