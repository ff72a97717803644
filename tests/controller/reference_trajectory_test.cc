// Tests the reference trajectories: analytic derivatives against finite differences,
// the eq. 8-10 mapping on closed-form cases, and the command-limit check.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "controller/angle.h"
#include "controller/circle_trajectory.h"
#include "controller/lemniscate_trajectory.h"
#include "controller/line_trajectory.h"
#include "controller/reference_limits_check.h"

namespace wmr {
namespace {

// Central differences of step h have truncation error h^2/6 |f'''|; for these paths
// |f'''| <= A w^3 ~ 10, so with h = 1e-4 the error is ~2e-8 and rounding adds about
// eps |f| / h ~ 1e-11. A tolerance of 1e-6 sits well above both.
constexpr double kStep = 1e-4;
constexpr double kTolerance = 1e-6;

void expect_derivatives_match(const ReferenceTrajectory& path, double t) {
  const PathDerivatives now = path.path_at(t);
  const PathDerivatives ahead = path.path_at(t + kStep);
  const PathDerivatives behind = path.path_at(t - kStep);
  const Eigen::Vector2d velocity = (ahead.position - behind.position) / (2 * kStep);
  const Eigen::Vector2d acceleration = (ahead.velocity - behind.velocity) / (2 * kStep);
  EXPECT_NEAR((velocity - now.velocity).norm(), 0.0, kTolerance) << "t = " << t;
  EXPECT_NEAR((acceleration - now.acceleration).norm(), 0.0, kTolerance) << "t = " << t;

  // theta_r, u_r and their rates against differences of the sampled reference.
  const ReferenceSample s = path.sample(t);
  const ReferenceSample s_ahead = path.sample(t + kStep);
  const ReferenceSample s_behind = path.sample(t - kStep);
  EXPECT_NEAR(wrap_angle(s_ahead.pose.theta - s_behind.pose.theta) / (2 * kStep), s.w_r, kTolerance)
      << "t = " << t;
  EXPECT_NEAR((s_ahead.u_r - s_behind.u_r) / (2 * kStep), s.u_r_dot, kTolerance) << "t = " << t;
  EXPECT_NEAR(s.u_r, now.velocity.norm(), 1e-12);
}

TEST(ReferenceTrajectory, DerivativesMatchFiniteDifferences) {
  const LineTrajectory line({1.0, -2.0, 0.7}, 0.4);
  const CircleTrajectory circle({0.5, 0.2, -0.3}, 1.2, -0.8);
  const LemniscateTrajectory eight({1.0, 1.0, 0.4}, 2.0, 20.0);
  for (double t : {0.0, 0.37, 1.9, 4.2, 7.77, 13.1}) {
    expect_derivatives_match(line, t);
    expect_derivatives_match(circle, t);
    expect_derivatives_match(eight, t);
  }
}

TEST(ReferenceTrajectory, CircleHasClosedFormSpeedsAndRadius) {
  // u = 1 m/s, w = 1 rad/s: radius u / w = 1 m, centred one radius left of the start.
  const CircleTrajectory circle({0.0, 0.0, 0.0}, 1.0, 1.0);
  for (double t : {0.0, 1.0, 2.5, 6.0}) {
    const ReferenceSample s = circle.sample(t);
    EXPECT_NEAR(s.u_r, 1.0, 1e-12);
    EXPECT_NEAR(s.w_r, 1.0, 1e-12);
    EXPECT_NEAR(s.u_r_dot, 0.0, 1e-12);
    EXPECT_NEAR(std::hypot(s.pose.x - 0.0, s.pose.y - 1.0), 1.0, 1e-12);
    EXPECT_NEAR(wrap_angle(s.pose.theta - t), 0.0, 1e-12);
  }
}

TEST(ReferenceTrajectory, LemniscateStartsThroughItsCrossingAtFortyFiveDegrees) {
  // q'(0) = A Omega (1, 1): heading theta0 + pi/4, speed sqrt(2) A Omega, and the
  // crossing point is curvature-free there (q''(0) = 0), so w_r(0) = 0.
  const double a = 2.0;
  const double period = 20.0;
  const LemniscateTrajectory eight({1.0, -1.0, 0.3}, a, period);
  const ReferenceSample s = eight.sample(0.0);
  const double omega = 2 * std::numbers::pi / period;
  EXPECT_NEAR(s.pose.x, 1.0, 1e-12);
  EXPECT_NEAR(s.pose.y, -1.0, 1e-12);
  EXPECT_NEAR(s.pose.theta, 0.3 + std::numbers::pi / 4, 1e-12);
  EXPECT_NEAR(s.u_r, std::sqrt(2.0) * a * omega, 1e-12);
  EXPECT_NEAR(s.w_r, 0.0, 1e-12);
  // Half a period later it is back at the crossing, traversing the other lobe.
  const ReferenceSample half = eight.sample(period / 2);
  EXPECT_NEAR(half.pose.x, 1.0, 1e-9);
  EXPECT_NEAR(half.pose.y, -1.0, 1e-9);
}

TEST(ReferenceLimitsCheck, FindsThePeaksOfTheFigureEight) {
  // At phase 0 the speed is A Omega sqrt(cos^2 + cos^2 2phi) = sqrt(2) A Omega, its max.
  const double a = 2.0;
  const double period = 20.0;
  const LemniscateTrajectory eight({0.0, 0.0, 0.0}, a, period);
  const ReferencePeaks peaks = reference_peaks(eight, period, 0.01);
  const double omega = 2 * std::numbers::pi / period;
  EXPECT_NEAR(peaks.u_r_max, std::sqrt(2.0) * a * omega, 1e-9);
  EXPECT_TRUE(reference_within_limits(peaks, {1.5, 1.5}));
  EXPECT_FALSE(reference_within_limits(peaks, {0.8, 1.5}));  // 0.889 m/s > 0.8
}

TEST(ReferenceLimitsCheck, RejectsACircleTooFastToTurn) {
  const CircleTrajectory circle({0.0, 0.0, 0.0}, 1.0, 2.0);  // 2 rad/s > 1.5
  const ReferencePeaks peaks = reference_peaks(circle, 10.0, 0.1);
  EXPECT_NEAR(peaks.w_r_max, 2.0, 1e-12);
  EXPECT_FALSE(reference_within_limits(peaks, {1.5, 1.5}));
  EXPECT_TRUE(reference_within_limits(peaks, {1.5, 2.0}));  // a limit met exactly passes
}

}  // namespace
}  // namespace wmr
