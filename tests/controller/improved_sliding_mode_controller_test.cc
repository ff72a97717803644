// Tests the improved sliding-mode law: it solves the reaching law (eq. 17) in the
// kinematic model, V = (s1^2 + s2^2)/2 does not increase, and its pieces match
// the corrected law (controller/README.md, "The control law") at a hand-checked point.
#include "controller/improved_sliding_mode_controller.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "controller/circle_trajectory.h"
#include "controller/sliding_functions.h"
#include "controller/tracking_error.h"
#include "tests/controller/closed_loop_support.h"

namespace wmr {
namespace {

using closed_loop_test::SurfaceTrace;

SurfaceTrace run_closed_loop(const ImprovedSlidingModeGains& gains, double h, double duration) {
  ImprovedSlidingModeController controller(gains, h);
  return closed_loop_test::run_on_unit_circle(controller, h, duration);
}

// max over t >= 50 ms of |(s[k+1] - s[k]) / h - (-eps sig(s[k]) - gain s[k])|. The
// first 50 ms are left out: the law starts with w' = 0 by definition (controller/README.md),
// and the backward difference takes a few steps to catch up with the true w'.
double reaching_law_residual(const std::vector<double>& s, double eps, double gain, double h) {
  double worst = 0.0;
  for (auto k = static_cast<std::size_t>(std::ceil(0.05 / h)); k + 1 < s.size(); ++k) {
    const double rate = (s[k + 1] - s[k]) / h;
    const double law = -eps * sigmoid_switch(s[k]) - gain * s[k];
    worst = std::max(worst, std::abs(rate - law));
  }
  return worst;
}

TEST(ImprovedSlidingModeController, SurfacesFollowTheReachingLaw) {
  // The law makes s' = -eps sig(s) - h s hold exactly in continuous time. Sampled at
  // step h with Euler integration and a backward-difference w', the one-step rate
  // differs from the law by O(h): the Euler remainder (h/2) s'' and the lag of w'
  // (about h w''). So the residual must (a) be small and (b) shrink about tenfold when
  // h does. Measured: 4.8e-4 at h = 1e-3, 4.8e-5 at h = 1e-4; bound set ~10x above.
  const ImprovedSlidingModeGains gains{1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 0.0, 1e-3};
  const SurfaceTrace coarse = run_closed_loop(gains, 1e-3, 8.0);
  const SurfaceTrace fine = run_closed_loop(gains, 1e-4, 8.0);
  ASSERT_LT(coarse.max_command, 3.0);  // no saturation involved: the law acts unclipped

  const double coarse1 = reaching_law_residual(coarse.s1, gains.eps1, gains.h1, 1e-3);
  const double coarse2 = reaching_law_residual(coarse.s2, gains.eps2, gains.h2, 1e-3);
  const double fine1 = reaching_law_residual(fine.s1, gains.eps1, gains.h1, 1e-4);
  const double fine2 = reaching_law_residual(fine.s2, gains.eps2, gains.h2, 1e-4);
  EXPECT_LT(coarse1, 5e-3);
  EXPECT_LT(coarse2, 5e-3);
  EXPECT_LT(fine1, coarse1 / 5.0);  // first order in h
  EXPECT_LT(fine2, coarse2 / 5.0);
}

TEST(ImprovedSlidingModeController, LyapunovFunctionDoesNotIncrease) {
  // V' = -h1 s1^2 - h2 s2^2 - eps1 s1 sig(s1) - eps2 s2 sig(s2) <= 0 (eq. 22). Per
  // step the sampled V may rise only by the O(h^2) discretisation error: with
  // |s| < 1 and the residual above, |dV| <= |s| * residual * h ~ 1e-7 at h = 1e-4.
  const ImprovedSlidingModeGains gains{1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 0.0, 1e-3};
  const double h = 1e-4;
  const SurfaceTrace trace = run_closed_loop(gains, h, 8.0);
  double worst_rise = 0.0;
  for (std::size_t k = 2; k + 1 < trace.s1.size(); ++k) {
    const double v_now = 0.5 * (trace.s1[k] * trace.s1[k] + trace.s2[k] * trace.s2[k]);
    const double v_next =
        0.5 * (trace.s1[k + 1] * trace.s1[k + 1] + trace.s2[k + 1] * trace.s2[k + 1]);
    worst_rise = std::max(worst_rise, v_next - v_now);
  }
  EXPECT_LT(worst_rise, 1e-7);
  const double v_start = 0.5 * (trace.s1[2] * trace.s1[2] + trace.s2[2] * trace.s2[2]);
  const double v_end =
      0.5 * (trace.s1.back() * trace.s1.back() + trace.s2.back() * trace.s2.back());
  EXPECT_LT(v_end, 1e-3 * v_start);  // and it decays: exponentially at rate >= 2 h_i
}

TEST(ImprovedSlidingModeController, MatchesControlLawAtAHandCheckedPoint) {
  // Reference at the origin heading 0 with u_r = 1, w_r = 0.5, u_r' = 0.2; the robot at
  // (-0.2, -0.1) heading -0.05, so x_e = 0.2 cos(.05) - 0.1 sin(.05), and so on.
  ReferenceSample ref;
  ref.pose = {0.0, 0.0, 0.0};
  ref.u_r = 1.0;
  ref.w_r = 0.5;
  ref.u_r_dot = 0.2;
  const Pose2 robot{-0.2, -0.1, -0.05};
  const ImprovedSlidingModeGains g{0.8, 1.2, 0.3, 0.4, 1.5, 2.0, 0.0, 1e-3};
  ImprovedSlidingModeController controller(g, 0.1);
  const ControllerOutput out = controller.update(ref, robot);

  const TrackingError e = tracking_error(ref.pose, robot);
  // Written out from the corrected law (controller/README.md), eq. 16-20, a = 0 and w' = 0
  // at the first step.
  const double q = 1 + (ref.u_r * e.y_e) * (ref.u_r * e.y_e);
  const double s2 = e.phi_e + std::atan(ref.u_r * e.y_e);
  const double w = (ref.w_r + e.y_e / q * ref.u_r_dot + ref.u_r / q * ref.u_r * std::sin(e.phi_e) +
                    g.eps2 * std::tanh(s2 / 2) + g.h2 * s2) /
                   (1 + ref.u_r / q * e.x_e);
  const double y_e_dot = -e.x_e * w + ref.u_r * std::sin(e.phi_e);
  const double s1 = e.x_e - g.c * std::tanh(g.k * w) * e.y_e;
  const double u = e.y_e * w + ref.u_r * std::cos(e.phi_e) - g.c * std::tanh(g.k * w) * y_e_dot +
                   g.eps1 * std::tanh(s1 / 2) + g.h1 * s1;
  EXPECT_NEAR(out.s2, s2, 1e-14);
  EXPECT_NEAR(out.s1, s1, 1e-14);
  EXPECT_NEAR(out.command.w, w, 1e-14);
  EXPECT_NEAR(out.command.v, u, 1e-14);
  EXPECT_FALSE(out.denominator_guarded);

  // Second call, same inputs: w is unchanged so w' = 0 again and the output repeats.
  const ControllerOutput again = controller.update(ref, robot);
  EXPECT_NEAR(again.command.v, u, 1e-14);
}

TEST(ImprovedSlidingModeController, UsesTheBackwardDifferenceOfW) {
  // Two calls whose w differ: the second u carries -c k f'(k w) w' y_e with
  // w' = (w2 - w1) / h. Compare against a controller fresh at the second point
  // (w' = 0 there): the difference is exactly that term.
  ReferenceSample ref;
  ref.u_r = 1.0;
  ref.w_r = 0.5;
  const Pose2 first{-0.2, -0.1, -0.05};
  const Pose2 second{-0.1, -0.3, 0.1};
  const ImprovedSlidingModeGains g{0.8, 1.2, 0.3, 0.4, 1.5, 2.0, 0.0, 1e-3};
  const double h = 0.1;
  ImprovedSlidingModeController running(g, h);
  const double w1 = running.update(ref, first).command.w;
  const ControllerOutput continued = running.update(ref, second);
  ImprovedSlidingModeController fresh(g, h);
  const ControllerOutput started = fresh.update(ref, second);

  const double w2 = started.command.w;
  ASSERT_DOUBLE_EQ(continued.command.w, w2);
  const double y_e = tracking_error(ref.pose, second).y_e;
  const double f_prime = 1 - std::tanh(g.k * w2) * std::tanh(g.k * w2);
  EXPECT_NEAR(continued.command.v - started.command.v, -g.c * g.k * f_prime * (w2 - w1) / h * y_e,
              1e-12);
}

TEST(ImprovedSlidingModeController, GuardsAVanishingDenominator) {
  // 1 + alpha_y x_e = 0 when x_e = -(1 + (u_r y_e)^2) / u_r: with y_e = 0, u_r = 1,
  // x_e = -1 (the reference 1 m behind the robot). The numerator is then w_r, so the
  // guarded w is w_r / denominator_min.
  ReferenceSample ref;
  ref.u_r = 1.0;
  ref.w_r = 0.5;
  const Pose2 robot{1.0, 0.0, 0.0};
  ImprovedSlidingModeController controller({}, 0.1);
  const ControllerOutput out = controller.update(ref, robot);
  EXPECT_TRUE(out.denominator_guarded);
  EXPECT_TRUE(std::isfinite(out.command.w));
  EXPECT_NEAR(out.command.w, 0.5 / 1e-3, 1e-9);
}

}  // namespace
}  // namespace wmr
