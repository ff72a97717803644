// Tests the path through waypoints: it passes through every point, its speed is the
// given one exactly, its derivatives are those of its positions, and it continues
// straight past its ends.
#include "controller/waypoint_trajectory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace wmr {
namespace {

const std::vector<Eigen::Vector2d> kSquare{{1.0, 0.0}, {1.5, 0.0}, {2.0, 0.5}, {2.0, 1.5},
                                           {1.5, 2.0}, {0.5, 2.0}, {0.0, 1.5}, {0.0, 0.5},
                                           {0.5, 0.0}, {1.0, 0.0}};

TEST(WaypointTrajectory, PassesThroughEveryPointAtItsArcLength) {
  // Point i is reached when the arc length V t reaches arc_lengths()[i]; the Newton
  // solve for the spline parameter stops within 1e-12 m of arc length, which moves
  // the position by at most that much (|P'| is about 1).
  const WaypointTrajectory path(kSquare, 0.5);
  ASSERT_EQ(path.arc_lengths().size(), kSquare.size());
  for (std::size_t i = 0; i < kSquare.size(); ++i) {
    const PathDerivatives d = path.path_at(path.arc_lengths()[i] / 0.5);
    EXPECT_NEAR((d.position - kSquare[i]).norm(), 0.0, 1e-9) << "point " << i;
  }
  EXPECT_NEAR(path.end_time(), path.length() / 0.5, 1e-12);
  // The curve is longer than the polygon through the points, which is 4 + 2 sqrt(2).
  EXPECT_GT(path.length(), 4.0 + 2.0 * std::numbers::sqrt2);
}

TEST(WaypointTrajectory, MovesAtExactlyTheGivenSpeed) {
  // |p'| = |P'| V / |P'| = V wherever it is evaluated, so u_r = V and u_r' = 0 to
  // rounding; the turn rate stays bounded on this gentle loop.
  const WaypointTrajectory path(kSquare, 0.5);
  for (double t = -1.0; t <= path.end_time() + 1.0; t += 0.0731) {
    const ReferenceSample r = path.sample(t);
    EXPECT_NEAR(r.u_r, 0.5, 1e-12) << t;
    EXPECT_NEAR(r.u_r_dot, 0.0, 1e-9) << t;
    EXPECT_LT(std::abs(r.w_r), 1.0) << t;
  }
}

TEST(WaypointTrajectory, DerivativesAreThoseOfItsPositions) {
  // Central differences of step d = 1e-4 s carry truncation d^2/6 |p'''| (|p'''| <=
  // V^3 max|kappa'| ~ 1) and rounding eps |p| / d ~ 1e-11; what the arc-length
  // inversion could add is 1e-12 m / d = 1e-8. 1e-6 stands well above all three.
  const WaypointTrajectory path(kSquare, 0.5);
  constexpr double d = 1e-4;
  for (double t = 0.3; t < path.end_time() - 0.3; t += 0.41) {
    const PathDerivatives now = path.path_at(t);
    const PathDerivatives ahead = path.path_at(t + d);
    const PathDerivatives behind = path.path_at(t - d);
    EXPECT_NEAR(((ahead.position - behind.position) / (2 * d) - now.velocity).norm(), 0.0, 1e-6)
        << t;
    EXPECT_NEAR(((ahead.velocity - behind.velocity) / (2 * d) - now.acceleration).norm(), 0.0, 1e-6)
        << t;
  }
}

TEST(WaypointTrajectory, TwoPointsGiveTheLineAndTheEndsContinueStraight) {
  const WaypointTrajectory line({{1.0, 1.0}, {4.0, 5.0}}, 2.0);
  EXPECT_NEAR(line.length(), 5.0, 1e-12);
  EXPECT_NEAR(line.end_time(), 2.5, 1e-12);
  for (double t : {-1.0, 0.0, 0.7, 2.5, 3.2}) {
    const PathDerivatives d = line.path_at(t);
    EXPECT_NEAR((d.position - Eigen::Vector2d(1.0 + 1.2 * t, 1.0 + 1.6 * t)).norm(), 0.0, 1e-9)
        << t;
    EXPECT_NEAR((d.velocity - Eigen::Vector2d(1.2, 1.6)).norm(), 0.0, 1e-12) << t;
    EXPECT_NEAR(d.acceleration.norm(), 0.0, 1e-12) << t;
  }
  // Natural ends have no curvature, so the straight continuation meets the curve with
  // the same position, velocity and (zero) acceleration.
  const WaypointTrajectory loop(kSquare, 0.5);
  const PathDerivatives inside = loop.path_at(loop.end_time() - 1e-9);
  const PathDerivatives beyond = loop.path_at(loop.end_time() + 1e-9);
  EXPECT_NEAR((inside.position - beyond.position).norm(), 0.0, 1e-8);
  EXPECT_NEAR((inside.velocity - beyond.velocity).norm(), 0.0, 1e-8);
  EXPECT_NEAR(inside.acceleration.norm(), 0.0, 1e-8);
}

TEST(WaypointTrajectory, RefusesTooFewRepeatedOrNonFinitePoints) {
  EXPECT_THROW(WaypointTrajectory({{0.0, 0.0}}, 1.0), std::invalid_argument);
  EXPECT_THROW(WaypointTrajectory({{0.0, 0.0}, {1.0, 0.0}, {1.0, 0.0}}, 1.0),
               std::invalid_argument);
  EXPECT_THROW(WaypointTrajectory({{0.0, 0.0}, {1.0, std::nan("")}}, 1.0), std::invalid_argument);
  EXPECT_THROW(WaypointTrajectory({{0.0, 0.0}, {1.0, 0.0}}, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace wmr
