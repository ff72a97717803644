// Tests the tracking error in the robot frame and its dynamics (eq. 18).
#include "controller/tracking_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "controller/angle.h"

namespace wmr {
namespace {

TEST(TrackingError, ExpressesTheReferenceInTheRobotFrame) {
  // Robot at the origin heading +90 deg; reference 1 m ahead of it (world +y) and 2 m
  // to its right (world +x): x_e = 1, y_e = -2.
  const TrackingError e = tracking_error({2.0, 1.0, 0.0}, {0.0, 0.0, std::numbers::pi / 2});
  EXPECT_NEAR(e.x_e, 1.0, 1e-12);
  EXPECT_NEAR(e.y_e, -2.0, 1e-12);
  EXPECT_NEAR(e.phi_e, -std::numbers::pi / 2, 1e-12);
}

TEST(TrackingError, IsExactlyZeroOnTheReferenceForAnyLookAhead) {
  // The look-ahead points of equal poses coincide, so the error is 0, not a rounding
  // residue that a sgn() law would turn into a full switching step.
  const Pose2 pose{1.0, 2.0, 0.7};
  for (const double a : {0.0, 0.3, -1.7}) {
    const TrackingError e = tracking_error(pose, pose, a);
    EXPECT_EQ(e.x_e, 0.0) << a;
    EXPECT_EQ(e.y_e, 0.0) << a;
    EXPECT_EQ(e.phi_e, 0.0) << a;
  }
}

TEST(TrackingError, WrapsTheHeadingError) {
  // 179 deg minus -179 deg is -2 deg, not 358 deg.
  const double deg = std::numbers::pi / 180;
  const TrackingError e = tracking_error({0, 0, 179 * deg}, {0, 0, -179 * deg});
  EXPECT_NEAR(e.phi_e, -2 * deg, 1e-12);
  EXPECT_NEAR(wrap_angle(-std::numbers::pi), std::numbers::pi, 1e-15);
}

TEST(TrackingError, RateMatchesTheDerivativeAlongExactMotion) {
  // Move robot and reference along exact arcs of constant (u, w) and (u_r, w_r) and
  // compare the central difference of the error with the analytic rate, with and
  // without look-ahead. Arc motion is exact, so only the O(h^2) difference error
  // (~1e-9 for h = 1e-4) remains.
  const auto arc = [](Pose2 p, double u, double w, double t) {
    if (std::abs(w) < 1e-12)
      return Pose2{p.x + u * t * std::cos(p.theta), p.y + u * t * std::sin(p.theta), p.theta};
    return Pose2{p.x + u / w * (std::sin(p.theta + w * t) - std::sin(p.theta)),
                 p.y - u / w * (std::cos(p.theta + w * t) - std::cos(p.theta)), p.theta + w * t};
  };
  const Pose2 robot{0.3, -0.4, 0.5};
  const Pose2 reference{1.0, 0.2, -0.2};
  const double u = 0.7, w = -0.4, u_r = 1.1, w_r = 0.6;
  const double h = 1e-4;
  for (double a : {0.0, 0.25}) {
    const TrackingError e = tracking_error(reference, robot, a);
    const TrackingError ahead = tracking_error(arc(reference, u_r, w_r, h), arc(robot, u, w, h), a);
    const TrackingError behind =
        tracking_error(arc(reference, u_r, w_r, -h), arc(robot, u, w, -h), a);
    const TrackingError rate = tracking_error_rate(e, u, w, u_r, w_r, a);
    EXPECT_NEAR((ahead.x_e - behind.x_e) / (2 * h), rate.x_e, 1e-7) << "a = " << a;
    EXPECT_NEAR((ahead.y_e - behind.y_e) / (2 * h), rate.y_e, 1e-7) << "a = " << a;
    EXPECT_NEAR((ahead.phi_e - behind.phi_e) / (2 * h), rate.phi_e, 1e-7) << "a = " << a;
  }
}

}  // namespace
}  // namespace wmr
