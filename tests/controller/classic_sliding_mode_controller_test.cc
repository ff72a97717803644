// Tests the classic sliding-mode baseline: it returns the reference command on the
// reference, sgn(s) and the boundary-layer sat(s / width) give the switching terms the
// header states, the surfaces follow s' = -eps sw(s) - h s in the kinematic model, and
// the law matches its header formula (with look-ahead) at a hand-checked point.
#include "controller/classic_sliding_mode_controller.h"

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

// Sums of a handful of O(1) terms: a few ulps of 1.
constexpr double kTight = 1e-14;

ReferenceSample reference_at(const Pose2& pose, double u_r, double w_r, double u_r_dot = 0.0) {
  ReferenceSample ref;
  ref.pose = pose;
  ref.u_r = u_r;
  ref.w_r = w_r;
  ref.u_r_dot = u_r_dot;
  return ref;
}

TEST(ClassicSlidingModeController, NameIsClassicSmc) {
  EXPECT_EQ(ClassicSlidingModeController({}).name(), "classic_smc");
}

TEST(ClassicSlidingModeController, OnTheReferenceItCommandsTheReference) {
  // Robot on the reference: x_e = y_e = phi_e = 0, so s1 = s2 = 0, sgn(0) = 0 and
  // alpha_u = 0, alpha_y = u_r. Then
  //   w = (w_r + u_r a w_r) / (1 + u_r a) = w_r,   u = 0 w + u_r - a w_r sin 0 = u_r,
  // for any look-ahead a.
  const Pose2 pose{1.0, 2.0, 0.7};
  const ReferenceSample ref = reference_at(pose, 0.8, -0.4, 0.5);
  {
    // a = 0: the error is exactly 0, so even pure sgn adds nothing.
    ClassicSlidingModeController controller({});
    const ControllerOutput out = controller.update(ref, pose);
    EXPECT_EQ(out.s1, 0.0);
    EXPECT_EQ(out.s2, 0.0);
    EXPECT_NEAR(out.command.v, 0.8, kTight);
    EXPECT_NEAR(out.command.w, -0.4, kTight);
    EXPECT_FALSE(out.denominator_guarded);
  }
  {
    // a = 0.3: the error is still exactly 0 (tracking_error takes the differences
    // before adding the look-ahead offsets), so pure sgn adds nothing either.
    ClassicSlidingModeGains gains;
    gains.lookahead = 0.3;
    ClassicSlidingModeController controller(gains);
    const ControllerOutput out = controller.update(ref, pose);
    EXPECT_EQ(out.s1, 0.0);
    EXPECT_EQ(out.s2, 0.0);
    EXPECT_NEAR(out.command.v, 0.8, kTight);
    EXPECT_NEAR(out.command.w, -0.4, kTight);
  }
}

TEST(ClassicSlidingModeController, AlongTrackErrorUsesSgnOrSat) {
  // Reference 0.01 m straight ahead of the robot (both heading 0), w_r = 0: x_e = 0.01,
  // y_e = phi_e = 0, so s1 = 0.01, s2 = 0, w = 0 / (1 + u_r x_e) = 0 and
  //   u = u_r + eps1 sw(s1) + h1 s1 = 1 + 0.5 sw(0.01) + 2 * 0.01.
  // sgn: sw = 1 -> 1.52; sat over a 0.1 layer: sw = 0.1 -> 1.07; a 0.005 layer is
  // narrower than s1, so sat saturates at 1 -> 1.52 again. Behind (x_e = -0.01) the
  // signs flip: 1 - 0.5 - 0.02 = 0.48.
  ClassicSlidingModeGains gains;
  gains.eps1 = 0.5;
  gains.h1 = 2.0;
  const ReferenceSample ahead = reference_at({0.01, 0.0, 0.0}, 1.0, 0.0);
  const ReferenceSample behind = reference_at({-0.01, 0.0, 0.0}, 1.0, 0.0);
  const Pose2 robot{0.0, 0.0, 0.0};

  gains.boundary_layer = 0.0;
  ClassicSlidingModeController sgn(gains);
  const ControllerOutput out = sgn.update(ahead, robot);
  EXPECT_NEAR(out.s1, 0.01, kTight);
  EXPECT_EQ(out.s2, 0.0);
  EXPECT_EQ(out.command.w, 0.0);
  EXPECT_NEAR(out.command.v, 1.52, kTight);
  EXPECT_NEAR(sgn.update(behind, robot).command.v, 0.48, kTight);

  gains.boundary_layer = 0.1;
  ClassicSlidingModeController wide(gains);
  EXPECT_NEAR(wide.update(ahead, robot).command.v, 1.07, kTight);
  EXPECT_NEAR(wide.update(behind, robot).command.v, 0.93, kTight);

  gains.boundary_layer = 0.005;
  ClassicSlidingModeController narrow(gains);
  EXPECT_NEAR(narrow.update(ahead, robot).command.v, 1.52, kTight);
}

TEST(ClassicSlidingModeController, HeadingErrorUsesSgnOrSat) {
  // Robot at the reference's position heading -0.02 (reference heading 0, u_r = 1,
  // w_r = 0): x_e = y_e = 0, phi_e = 0.02, so s1 = 0, s2 = 0.02 + atan(0) = 0.02,
  // alpha_y = 1 and the denominator is 1:
  //   w = sin(0.02) + eps2 sw(0.02) + h2 0.02,   u = cos(0.02).
  // With eps2 = 0.5, h2 = 2: sgn gives sin(0.02) + 0.54, a 0.1 layer sin(0.02) + 0.14.
  ClassicSlidingModeGains gains;
  gains.eps2 = 0.5;
  gains.h2 = 2.0;
  const ReferenceSample ref = reference_at({0.0, 0.0, 0.0}, 1.0, 0.0);
  const Pose2 robot{0.0, 0.0, -0.02};

  ClassicSlidingModeController sgn(gains);
  const ControllerOutput out = sgn.update(ref, robot);
  EXPECT_EQ(out.s1, 0.0);
  EXPECT_NEAR(out.s2, 0.02, kTight);
  EXPECT_NEAR(out.command.w, std::sin(0.02) + 0.54, kTight);
  EXPECT_NEAR(out.command.v, std::cos(0.02), kTight);

  gains.boundary_layer = 0.1;
  ClassicSlidingModeController sat(gains);
  EXPECT_NEAR(sat.update(ref, robot).command.w, std::sin(0.02) + 0.14, kTight);
}

TEST(ClassicSlidingModeController, MatchesTheHeaderFormulaWithLookahead) {
  // A general point, a = 0.25, sat layer 0.5 (|s| inside and outside it), every term
  // non-zero. The expected values are the header's formula written out term by term;
  // e comes from tracking_error (tested on its own).
  const ReferenceSample ref = reference_at({0.3, 0.1, 0.4}, 0.9, 0.6, 0.3);
  const Pose2 robot{-0.1, -0.2, 0.1};
  const ClassicSlidingModeGains g{0.7, 1.1, 1.3, 0.9, 0.5, 0.25, 1e-3};
  ClassicSlidingModeController controller(g);
  const ControllerOutput out = controller.update(ref, robot);

  const double a = g.lookahead;
  const TrackingError e = tracking_error(ref.pose, robot, a);
  const double u_r = ref.u_r;
  const double w_r = ref.w_r;
  const double q = 1.0 + (u_r * e.y_e) * (u_r * e.y_e);
  const double alpha_u = e.y_e / q;
  const double alpha_y = u_r / q;
  const double s1 = e.x_e;
  const double s2 = e.phi_e + std::atan(u_r * e.y_e);
  const auto sat = [&](double s) { return std::clamp(s / g.boundary_layer, -1.0, 1.0); };
  const double w = (w_r + alpha_u * ref.u_r_dot +
                    alpha_y * (u_r * std::sin(e.phi_e) + a * w_r * std::cos(e.phi_e)) +
                    g.eps2 * sat(s2) + g.h2 * s2) /
                   (1.0 + alpha_y * (e.x_e + a));
  const double u = e.y_e * w + u_r * std::cos(e.phi_e) - a * w_r * std::sin(e.phi_e) +
                   g.eps1 * sat(s1) + g.h1 * s1;
  EXPECT_NEAR(out.s1, s1, kTight);
  EXPECT_NEAR(out.s2, s2, kTight);
  EXPECT_NEAR(out.command.w, w, 1e-13);
  EXPECT_NEAR(out.command.v, u, 1e-13);
  EXPECT_FALSE(out.denominator_guarded);
  // The law keeps no state: a second call gives the same output.
  EXPECT_EQ(controller.update(ref, robot).command.v, out.command.v);
}

TEST(ClassicSlidingModeController, GuardsAVanishingDenominator) {
  // 1 + alpha_y (x_e + a) = 0 at y_e = 0, u_r = 1, a = 0, x_e = -1 (the reference 1 m
  // behind the robot). s2 = 0 so the numerator is w_r = 0.5 and the guarded
  // w = 0.5 / denominator_min = 500; u = u_r + eps1 sgn(-1) + h1 (-1) = 1 - 1 - 1 = -1.
  const ReferenceSample ref = reference_at({0.0, 0.0, 0.0}, 1.0, 0.5);
  ClassicSlidingModeController controller({});
  const ControllerOutput out = controller.update(ref, {1.0, 0.0, 0.0});
  EXPECT_TRUE(out.denominator_guarded);
  EXPECT_NEAR(out.command.w, 500.0, 1e-9);
  EXPECT_NEAR(out.command.v, -1.0, kTight);
}

using closed_loop_test::SurfaceTrace;

SurfaceTrace run_closed_loop(const ClassicSlidingModeGains& gains, double h, double duration) {
  ClassicSlidingModeController controller(gains);
  return closed_loop_test::run_on_unit_circle(controller, h, duration);
}

// max over k of |(s[k+1] - s[k]) / h - (-eps sat(s[k] / width) - gain s[k])|.
double reaching_law_residual(const std::vector<double>& s, double eps, double gain, double width,
                             double h) {
  double worst = 0.0;
  for (std::size_t k = 0; k + 1 < s.size(); ++k) {
    const double rate = (s[k + 1] - s[k]) / h;
    const double law = -eps * switching(s[k], width) - gain * s[k];
    worst = std::max(worst, std::abs(rate - law));
  }
  return worst;
}

TEST(ClassicSlidingModeController, SurfacesFollowTheReachingLaw) {
  // The law makes s' = -eps sat(s / width) - h s hold exactly in continuous time (it
  // uses the exact error dynamics, no differences). Sampled at step h with Euler
  // integration, the one-step rate differs from it by the Euler remainder (h/2) s'',
  // so the residual must be small and shrink about tenfold with h. Measured with
  // a = 0.2: 9.0e-5 (s1) and 7.8e-4 (s2) at h = 1e-3, ten times less at h = 1e-4;
  // bounds set ~10x above.
  ClassicSlidingModeGains gains;
  gains.boundary_layer = 0.1;
  gains.lookahead = 0.2;
  const SurfaceTrace coarse = run_closed_loop(gains, 1e-3, 8.0);
  const SurfaceTrace fine = run_closed_loop(gains, 1e-4, 8.0);
  const double coarse1 = reaching_law_residual(coarse.s1, 1.0, 1.0, 0.1, 1e-3);
  const double coarse2 = reaching_law_residual(coarse.s2, 1.0, 1.0, 0.1, 1e-3);
  const double fine1 = reaching_law_residual(fine.s1, 1.0, 1.0, 0.1, 1e-4);
  const double fine2 = reaching_law_residual(fine.s2, 1.0, 1.0, 0.1, 1e-4);
  EXPECT_LT(coarse1, 1e-3);
  EXPECT_LT(coarse2, 8e-3);
  EXPECT_LT(fine1, coarse1 / 5.0);  // first order in h
  EXPECT_LT(fine2, coarse2 / 5.0);
  // And the surfaces decay, at rate >= h_i = 1 inside the layer, to the O(h) offset
  // that sampling leaves on a moving reference (measured 5e-6 at h = 1e-4).
  EXPECT_LT(std::abs(fine.s1.back()), 1e-4);
  EXPECT_LT(std::abs(fine.s2.back()), 1e-4);
}

TEST(ClassicSlidingModeController, SgnReachesTheSurfaceAndChattersOnIt) {
  // With pure sgn, s' = -eps sgn(s) - h s reaches s = 0 in finite time
  // t = ln(1 + h |s0| / eps) / h (0.1 s here: |s0| = 0.08 and 0.106), then the
  // sampled law overshoots by one step's worth each way: every step |s| <= eps h_step
  // + O(h_step^2) = 1e-3 and the sign flips. Measured over the last second: |s| up to
  // 5.1e-4 (s1) and 9.7e-4 (s2), 999 flips in 999 steps. A boundary layer of 0.1
  // removes the flipping (0 flips measured).
  const double h = 1e-3;
  const SurfaceTrace sgn = run_closed_loop({}, h, 4.0);
  ClassicSlidingModeGains layered;
  layered.boundary_layer = 0.1;
  const SurfaceTrace sat = run_closed_loop(layered, h, 4.0);

  const auto last_second = [&](const std::vector<double>& s) {
    return std::vector<double>(s.end() - static_cast<long>(std::lround(1.0 / h)), s.end());
  };
  const auto max_abs = [](const std::vector<double>& s) {
    double worst = 0.0;
    for (const double v : s) worst = std::max(worst, std::abs(v));
    return worst;
  };
  const auto sign_flips = [](const std::vector<double>& s) {
    int flips = 0;
    for (std::size_t k = 1; k < s.size(); ++k) flips += (s[k] > 0.0) != (s[k - 1] > 0.0);
    return flips;
  };
  for (const auto* s : {&sgn.s1, &sgn.s2}) {
    const std::vector<double> tail = last_second(*s);
    EXPECT_LT(max_abs(tail), 1.1e-3);  // eps h = 1e-3, plus the O(h^2) of a step
    EXPECT_GT(sign_flips(tail), 900);  // of 999 step pairs: it chatters
  }
  for (const auto* s : {&sat.s1, &sat.s2}) EXPECT_LT(sign_flips(last_second(*s)), 3);
}

}  // namespace
}  // namespace wmr
