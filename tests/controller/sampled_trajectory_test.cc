// Tests the path through timed samples: the circle it was sampled from to within the
// cubic spline's error bounds, cubics in t exactly, the time shift to the first
// sample, and the slowest point it reports.
#include "controller/sampled_trajectory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "controller/angle.h"
#include "controller/circle_trajectory.h"

namespace wmr {
namespace {

struct Samples {
  std::vector<double> t, x, y;
};

/// The unit circle at 1 m/s from the origin heading +x, sampled every h from t0.
Samples circle_samples(double h, int count, double t0 = 0.0) {
  Samples s;
  for (int i = 0; i < count; ++i) {
    const double phase = i * h;
    s.t.push_back(t0 + phase);
    s.x.push_back(std::sin(phase));
    s.y.push_back(1.0 - std::cos(phase));
  }
  return s;
}

TEST(SampledTrajectory, FollowsTheSampledCircleWithinTheSplineBounds) {
  // x = sin t, y = 1 - cos t: every derivative is at most 1 in size. For a cubic
  // spline at uniform spacing h = 0.1 s away from its ends, the errors at the
  // midpoints of the intervals are h^4/384 |f''''| = 2.6e-7 m in position, and at the
  // knots h^4/180 |f^(5)| = 5.6e-7 m/s in velocity and h^2/12 |f''''| = 8.3e-4 m/s^2 in
  // acceleration (de Boor; the leading terms, measured to 1 %). Checked 5 % above them
  // on [1 s, 19 s], where the not-a-knot ends no longer reach (their effect decays by
  // a factor of about 3.7 per interval).
  const Samples s = circle_samples(0.1, 201);
  const SampledTrajectory path(s.t, s.x, s.y);
  const CircleTrajectory circle({0.0, 0.0, 0.0}, 1.0, 1.0);
  EXPECT_DOUBLE_EQ(path.end_time(), 20.0);
  for (int k = 10; k < 190; ++k) {
    const double knot = k * 0.1;
    const double middle = knot + 0.05;
    EXPECT_LT((path.path_at(middle).position - circle.path_at(middle).position).norm(),
              1.05 * 1e-4 / 384.0)
        << middle;
    EXPECT_LT((path.path_at(knot).velocity - circle.path_at(knot).velocity).norm(),
              1.05 * 1e-4 / 180.0)
        << knot;
    EXPECT_LT((path.path_at(knot).acceleration - circle.path_at(knot).acceleration).norm(),
              1.05 * 1e-2 / 12.0)
        << knot;
  }
  // And the reference robot (eq. 8-10): u_r = 1, w_r = 1 to the same order.
  const ReferenceSample r = path.sample(7.3);
  EXPECT_NEAR(r.u_r, 1.0, 1e-5);
  EXPECT_NEAR(r.w_r, 1.0, 1e-3);
  EXPECT_NEAR(wrap_angle(r.pose.theta - 7.3), 0.0, 1e-5);
}

TEST(SampledTrajectory, ReproducesAPathOfCubicsInTimeAndStartsAtTheFirstSample) {
  // x = 1 + 0.5 s + 0.1 s^3, y = -s + 0.2 s^2 with s = t - 3, sampled unevenly from
  // t = 3: the not-a-knot splines are these cubics, and simulated time 0 is t = 3.
  const std::vector<double> t{3.0, 3.4, 4.1, 4.5, 5.6, 6.0};
  std::vector<double> x, y;
  for (double ti : t) {
    const double s = ti - 3.0;
    x.push_back(1.0 + 0.5 * s + 0.1 * s * s * s);
    y.push_back(-s + 0.2 * s * s);
  }
  const SampledTrajectory path(t, x, y);
  EXPECT_DOUBLE_EQ(path.end_time(), 3.0);
  for (double s = 0.0; s <= 3.0; s += 0.13) {
    const PathDerivatives d = path.path_at(s);
    EXPECT_NEAR(d.position.x(), 1.0 + 0.5 * s + 0.1 * s * s * s, 1e-12) << s;
    EXPECT_NEAR(d.position.y(), -s + 0.2 * s * s, 1e-12) << s;
    EXPECT_NEAR(d.velocity.x(), 0.5 + 0.3 * s * s, 1e-12) << s;
    EXPECT_NEAR(d.velocity.y(), -1.0 + 0.4 * s, 1e-12) << s;
    EXPECT_NEAR(d.acceleration.x(), 0.6 * s, 1e-12) << s;
    EXPECT_NEAR(d.acceleration.y(), 0.4, 1e-12) << s;
  }
}

TEST(SampledTrajectory, FindsWhereThePathSlowsDown) {
  // x = s^2 - 2 s, y = 0.01 s: the speed sqrt((2 s - 2)^2 + 1e-4) is lowest, 0.01 m/s,
  // at s = 1, i.e. in the interval from the third sample (s = 0.8) on.
  std::vector<double> t, x, y;
  for (double s : {0.0, 0.4, 0.8, 1.2, 1.6, 2.0}) {
    t.push_back(s);
    x.push_back(s * s - 2.0 * s);
    y.push_back(0.01 * s);
  }
  const SampledTrajectory path(t, x, y);
  const SampledTrajectory::Slowest slowest = path.slowest(32);
  EXPECT_NEAR(slowest.speed, 0.01, 1e-12);
  EXPECT_NEAR(slowest.time, 1.0, 1e-12);
  EXPECT_EQ(slowest.sample, 2u);

  // On the circle the speed is 1 throughout, to the spline's error.
  const Samples s = circle_samples(0.1, 50);
  EXPECT_NEAR(SampledTrajectory(s.t, s.x, s.y).slowest(32).speed, 1.0, 1e-4);
}

TEST(SampledTrajectory, RefusesTooFewOrMismatchedSamples) {
  EXPECT_THROW(SampledTrajectory({0.0, 1.0, 2.0}, {0.0, 1.0, 2.0}, {0.0, 0.0, 0.0}),
               std::invalid_argument);
  EXPECT_THROW(SampledTrajectory({0.0, 1.0, 2.0, 3.0}, {0.0, 1.0, 2.0}, {0.0, 0.0, 0.0, 0.0}),
               std::invalid_argument);
  EXPECT_THROW(SampledTrajectory({0.0, 1.0, 1.0, 3.0}, {0.0, 1.0, 2.0, 3.0}, {0.0, 0.0, 0.0, 0.0}),
               std::invalid_argument);
}

}  // namespace
}  // namespace wmr
