// Tests the differential-drive mapping, the curvature-keeping wheel limit and the
// command limits.
#include "controller/differential_drive.h"

#include <gtest/gtest.h>

#include "controller/command_limits.h"

namespace wmr {
namespace {

// The paper's robot: r = 0.085 m, b = 0.504 m.
const DifferentialDrive kDrive(0.085, 0.504);

TEST(DifferentialDrive, MapsBodyVelocityToWheelsAndBack) {
  // v = 1, w = 1: rims at v -+ w b/2 = 0.748 and 1.252 m/s.
  const WheelSpeeds wheels = kDrive.wheel_speeds({1.0, 1.0});
  EXPECT_NEAR(wheels.left, 0.748 / 0.085, 1e-12);
  EXPECT_NEAR(wheels.right, 1.252 / 0.085, 1e-12);
  const BodyVelocity body = kDrive.body_velocity(wheels);
  EXPECT_NEAR(body.v, 1.0, 1e-12);
  EXPECT_NEAR(body.w, 1.0, 1e-12);
}

TEST(DifferentialDrive, WheelLimitKeepsTheCurvature) {
  // v = 1.5, w = 1.0 asks 1.752 m/s of the right rim; with a 1.5 m/s rim limit both
  // wheels scale by 1.5 / 1.752, and w / v stays 2/3.
  const double limit = 1.5 / 0.085;
  const WheelSpeeds wheels = kDrive.limited_wheel_speeds({1.5, 1.0}, limit);
  EXPECT_NEAR(wheels.right, limit, 1e-12);
  const BodyVelocity body = kDrive.body_velocity(wheels);
  EXPECT_NEAR(body.w / body.v, 1.0 / 1.5, 1e-12);
  EXPECT_NEAR(body.v, 1.5 * 1.5 / 1.752, 1e-12);
  // Below the limit nothing changes.
  const WheelSpeeds free = kDrive.limited_wheel_speeds({0.5, 0.2}, limit);
  const WheelSpeeds plain = kDrive.wheel_speeds({0.5, 0.2});
  EXPECT_EQ(free.left, plain.left);
  EXPECT_EQ(free.right, plain.right);
}

TEST(CommandLimits, ClampsEachComponent) {
  const CommandLimits limits{1.5, 1.5};
  const BodyVelocity clipped = saturate({2.0, -3.0}, limits);
  EXPECT_EQ(clipped.v, 1.5);
  EXPECT_EQ(clipped.w, -1.5);
  EXPECT_TRUE(within_limits(clipped, limits));
  EXPECT_FALSE(within_limits({1.6, 0.0}, limits));
}

}  // namespace
}  // namespace wmr
