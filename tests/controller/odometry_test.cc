// Tests wheel odometry: exact arcs are integrated exactly; Euler (paper eq. 7) is not.
#include "controller/odometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace wmr {
namespace {

TEST(WheelOdometry, ExactArcClosesACircle) {
  // Wheel increments of a 1 m radius circle at 1 rad per update stay on the circle
  // exactly: after 2 pi of heading the pose returns to its start.
  const DifferentialDrive drive(0.085, 0.504);
  const int updates = 100;
  const double dtheta = 2 * std::numbers::pi / updates;
  const WheelSpeeds per_update = drive.wheel_speeds({1.0 * dtheta, dtheta});  // radius 1 m
  WheelOdometry exact(drive, {0, 0, 0}, OdometryIntegration::kExactArc);
  WheelOdometry euler(drive, {0, 0, 0}, OdometryIntegration::kEuler);
  double euler_off_circle = 0.0;
  for (int i = 0; i < updates; ++i) {
    exact.update(per_update.left, per_update.right);
    euler.update(per_update.left, per_update.right);
    euler_off_circle = std::max(euler_off_circle,
                                std::abs(std::hypot(euler.pose().x, euler.pose().y - 1.0) - 1.0));
    // Every exact pose lies on the circle centred at (0, 1).
    EXPECT_NEAR(std::hypot(exact.pose().x, exact.pose().y - 1.0), 1.0, 1e-12);
  }
  EXPECT_NEAR(exact.pose().x, 0.0, 1e-12);
  EXPECT_NEAR(exact.pose().y, 0.0, 1e-12);
  EXPECT_NEAR(exact.pose().theta, 2 * std::numbers::pi, 1e-12);
  // Euler lays each chord along the old heading: a regular polygon whose centre is
  // shifted ds/2 = pi/100 = 0.031 m along the start heading, so it leaves the true
  // circle by up to about that much.
  EXPECT_GT(euler_off_circle, 0.02);
  EXPECT_LT(euler_off_circle, 0.07);
}

TEST(WheelOdometry, StraightIncrementsAddUp) {
  const DifferentialDrive drive(0.1, 0.5);
  WheelOdometry odometry(drive, {1.0, 2.0, std::numbers::pi / 2}, OdometryIntegration::kExactArc);
  odometry.update(3.0, 3.0);  // 0.3 m straight ahead, heading +y
  EXPECT_NEAR(odometry.pose().x, 1.0, 1e-12);
  EXPECT_NEAR(odometry.pose().y, 2.3, 1e-12);
}

}  // namespace
}  // namespace wmr
