// Tests encoder odometry (OdometryEstimator with EncoderModel): a straight drive
// advances by r times the angle quantised to whole counts, a pure spin turns in
// place, and the pose error stays within one count however the motion is sliced.
#include "sim/run/odometry_estimator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "sim/plant/plant.h"

namespace wmr {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr int kCounts = 2000;                // 500 ppr, x4 decoding
constexpr double kCount = kTwoPi / kCounts;  // one count of wheel angle [rad]
constexpr double kRadius = 0.05;             // [m]
constexpr double kTrack = 0.3;               // [m]
const DifferentialDrive kDrive(kRadius, kTrack);

// Ideal encoders (no noise, no missed counts) starting at the state's wheel angles.
OdometryEstimator ideal_estimator(const Pose2& start, const PlantState& initial) {
  return OdometryEstimator(EncoderModel(kCounts, 0.0, 0.0, 1, initial.wheel_angle_l),
                           EncoderModel(kCounts, 0.0, 0.0, 2, initial.wheel_angle_r), kDrive, start,
                           initial);
}

PlantState wheels_at(double left, double right) {
  PlantState s;
  s.wheel_angle_l = left;
  s.wheel_angle_r = right;
  return s;
}

TEST(OdometryEstimator, NoRotationKeepsTheInitialPose) {
  // Wheels resting at 0.3 rad: the first read is the reference, so nothing moves.
  const Pose2 start{1.0, -2.0, 0.5};
  OdometryEstimator odometry = ideal_estimator(start, wheels_at(0.3, 0.3));
  const Pose2& pose = odometry.update(wheels_at(0.3, 0.3));
  EXPECT_EQ(pose.x, 1.0);
  EXPECT_EQ(pose.y, -2.0);
  EXPECT_EQ(pose.theta, 0.5);
}

TEST(OdometryEstimator, StraightDriveAdvancesByWholeCounts) {
  // Both wheels turn 10.5 counts' worth: floor gives 10 counts, so the robot advances
  // r * 10 * 2 pi / 2000 = 0.05 * pi / 100 = 1.5708e-3 m along its heading pi/4.
  // A further turn to 25.5 counts in all adds 15 counts: 25 counts in total.
  const Pose2 start{1.0, 2.0, std::numbers::pi / 4};
  OdometryEstimator odometry = ideal_estimator(start, wheels_at(0.0, 0.0));
  const double c = std::cos(std::numbers::pi / 4);

  const Pose2 first = odometry.update(wheels_at(10.5 * kCount, 10.5 * kCount));
  const double d10 = kRadius * 10 * kCount;
  EXPECT_NEAR(d10, 0.05 * std::numbers::pi / 100, 1e-17);
  EXPECT_NEAR(first.x, 1.0 + d10 * c, 1e-15);
  EXPECT_NEAR(first.y, 2.0 + d10 * c, 1e-15);
  EXPECT_EQ(first.theta, std::numbers::pi / 4);

  const Pose2 second = odometry.update(wheels_at(25.5 * kCount, 25.5 * kCount));
  const double d25 = kRadius * 25 * kCount;
  EXPECT_NEAR(second.x, 1.0 + d25 * c, 1e-15);
  EXPECT_NEAR(second.y, 2.0 + d25 * c, 1e-15);
  EXPECT_EQ(odometry.pose().x, second.x);  // pose() is the latest update
}

TEST(OdometryEstimator, OppositeWheelsSpinInPlace) {
  // Right +10.5 counts -> 10, left -9.5 counts -> floor(-9.5) = -10: dR = -dL = 10
  // counts, so ds = 0 and dtheta = r (dR - dL) / b = 0.05 * 20 * 2 pi / 2000 / 0.3
  // = pi / 300. The position does not move at all.
  const Pose2 start{0.5, 0.25, 0.1};
  OdometryEstimator odometry = ideal_estimator(start, wheels_at(0.0, 0.0));
  const Pose2& pose = odometry.update(wheels_at(-9.5 * kCount, 10.5 * kCount));
  EXPECT_EQ(pose.x, 0.5);
  EXPECT_EQ(pose.y, 0.25);
  EXPECT_NEAR(pose.theta, 0.1 + std::numbers::pi / 300, 1e-15);
}

TEST(OdometryEstimator, QuantisationErrorStaysWithinOneCount) {
  // floor(a / q) q lies in (a - q, a], so a count difference lies within one count q of
  // the true angle difference: a straight drive's distance is within r q = 1.57e-4 m
  // of r * angle, whatever the start angle. Seeded random angles, each checked fresh.
  std::mt19937_64 random(20240601);
  std::uniform_real_distribution<double> angle(-20.0, 20.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double start = angle(random);
    const double turn = angle(random);
    OdometryEstimator odometry = ideal_estimator({0, 0, 0}, wheels_at(start, start));
    const Pose2& pose = odometry.update(wheels_at(start + turn, start + turn));
    ASSERT_LT(std::abs(pose.x - kRadius * turn), kRadius * kCount)
        << "start " << start << " turn " << turn;
    ASSERT_EQ(pose.y, 0.0);
  }
}

TEST(OdometryEstimator, SubCountStepsLoseNothing) {
  // Reading every 0.3 count for 10000 reads: most reads see no new count, but the
  // counter is absolute, so the total after 3000 counts of turn is still exact:
  // floor(3000 + 0.5) = 3000 counts (the start is half a count in to stay off an edge).
  OdometryEstimator odometry = ideal_estimator({0, 0, 0}, wheels_at(0.5 * kCount, 0.5 * kCount));
  for (int k = 1; k <= 10000; ++k) {
    const double a = (0.5 + 0.3 * k) * kCount;
    odometry.update(wheels_at(a, a));
  }
  // The sum of 3000 one-count arcs: rounding of ~3000 additions of 1.6e-4 m.
  EXPECT_NEAR(odometry.pose().x, kRadius * 3000 * kCount, 1e-12);
  EXPECT_EQ(odometry.pose().y, 0.0);
}

}  // namespace
}  // namespace wmr
