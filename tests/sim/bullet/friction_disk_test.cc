// Tests minimise_on_friction_disk, the per-contact Coulomb friction impulse, against its
// optimality conditions and a brute-force search over the disk.

#include "sim/bullet/friction_disk.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/support/friction_block_math.h"

namespace wmr {
namespace {

constexpr double kPi = 3.14159265358979323846;

using wmr::testing::end_velocity;
using wmr::testing::objective;

// An isotropic block K = k I: the slip keeps its direction, so sliding gives
// lambda = -radius g / |g| exactly, and sticking lambda = -g / k.
TEST(FrictionDiskTest, IsotropicBlockGivesTheClosedForms) {
  const FrictionBlock k{2.0, 0.0, 2.0};
  const Tangent slide = minimise_on_friction_disk(k, {3.0, 4.0}, 0.5);  // |g| / k = 2.5 > 0.5
  EXPECT_NEAR(slide.first, -0.3, 1e-14);
  EXPECT_NEAR(slide.second, -0.4, 1e-14);
  const Tangent stick = minimise_on_friction_disk(k, {0.3, 0.4}, 0.5);  // |g| / k = 0.25
  EXPECT_NEAR(stick.first, -0.15, 1e-15);
  EXPECT_NEAR(stick.second, -0.2, 1e-15);
}

TEST(FrictionDiskTest, NoNormalImpulseMeansNoFriction) {
  const Tangent none = minimise_on_friction_disk({1.0, 0.2, 3.0}, {1.0, -2.0}, 0.0);
  EXPECT_EQ(none.first, 0.0);
  EXPECT_EQ(none.second, 0.0);
}

// A drive wheel's block: 0.149 / kg along its spin (1 / m + r^2 / J_spin with m = 17 kg,
// r = 0.085 m, J_spin = 0.08 kg m^2), 0.062 across, turned 30 deg. Sliding, the impulse
// is anti-parallel to the end-of-step slip (to round-off) and on the rim; the diagonal
// scaling Bullet uses would point it 20-30 deg away.
TEST(FrictionDiskTest, SlidingImpulseOpposesTheEndOfStepSlip) {
  const double c = std::cos(kPi / 6), s = std::sin(kPi / 6), along = 0.149, across = 0.062;
  const FrictionBlock k{along * c * c + across * s * s, (along - across) * c * s,
                        along * s * s + across * c * c};
  const Tangent g{0.5, 0.5};
  const double radius = 0.9;  // [N s]: far below |K^-1 g|, so it slides
  const Tangent l = minimise_on_friction_disk(k, g, radius);
  const Tangent u = end_velocity(k, g, l);
  EXPECT_NEAR(std::hypot(l.first, l.second), radius, 1e-13);
  const double cross = l.first * u.second - l.second * u.first;
  const double dot = l.first * u.first + l.second * u.second;
  EXPECT_LT(dot, 0.0);
  EXPECT_NEAR(std::atan2(cross, -dot), 0.0, 1e-12);  // angle between lambda and -u [rad]
}

// The rim's rho by Newton's method: psi is convex and decreasing, so from the bracket's
// bottom each step stays below the root and converges quadratically (3 steps for this
// wheel to 1e-14 of the radius); halving the bracket to that accuracy would take about
// 40. Over many sliding blocks up to 1000:1 the steps stay few on average.
TEST(FrictionDiskTest, TheRimIsFoundInAFewNewtonSteps) {
  const double c = std::cos(kPi / 6), s = std::sin(kPi / 6), along = 0.149, across = 0.062;
  const FrictionBlock k{along * c * c + across * s * s, (along - across) * c * s,
                        along * s * s + across * c * c};
  int steps = -1;
  const Tangent l = minimise_on_friction_disk(k, {0.5, 0.5}, 0.9, &steps);
  EXPECT_NEAR(std::hypot(l.first, l.second), 0.9, 1e-13);
  EXPECT_GE(steps, 1);
  EXPECT_LE(steps, 5);

  std::mt19937_64 random(20261221);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int sliding = 0, total = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const double angle = 2.0 * kPi * unit(random);
    const double e1 = std::pow(10.0, -3.0 + 4.0 * unit(random));  // 1e-3 .. 10 [1/kg]
    const double e2 = e1 * std::pow(10.0, -3.0 * unit(random));   // up to 1000:1
    const double cs = std::cos(angle), sn = std::sin(angle);
    const FrictionBlock block{e1 * cs * cs + e2 * sn * sn, (e1 - e2) * cs * sn,
                              e1 * sn * sn + e2 * cs * cs};
    const Tangent g{2.0 * unit(random) - 1.0, 2.0 * unit(random) - 1.0};
    minimise_on_friction_disk(block, g, std::pow(10.0, -2.0 + 3.0 * unit(random)), &steps);
    if (steps == 0) continue;  // it sticks
    ++sliding;
    total += steps;
  }
  ASSERT_GT(sliding, 500);
  EXPECT_LT(static_cast<double>(total) / sliding, 6.0);  // measured 3.3 on 100,000 blocks
}

// Randomised against the optimality conditions and against the best of 20,000 points of
// the disk (rim and interior): the objective is never beaten by more than the grid's
// resolution. Seeded; a failure prints its case.
TEST(FrictionDiskTest, RandomBlocksMatchABruteForceSearch) {
  std::mt19937_64 random(20261218);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 300; ++trial) {
    const double angle = 2.0 * kPi * unit(random);
    const double e1 = std::pow(10.0, -3.0 + 4.0 * unit(random));  // 1e-3 .. 10 [1/kg]
    const double e2 = e1 * std::pow(10.0, -3.0 * unit(random));   // up to 1000:1
    const double c = std::cos(angle), s = std::sin(angle);
    const FrictionBlock k{e1 * c * c + e2 * s * s, (e1 - e2) * c * s, e1 * s * s + e2 * c * c};
    const Tangent g{2.0 * unit(random) - 1.0, 2.0 * unit(random) - 1.0};
    const double radius = std::pow(10.0, -2.0 + 3.0 * unit(random));
    SCOPED_TRACE(::testing::Message()
                 << "trial " << trial << ": K = (" << k.k11 << ", " << k.k12 << ", " << k.k22
                 << "), g = (" << g.first << ", " << g.second << "), radius " << radius);
    const Tangent l = minimise_on_friction_disk(k, g, radius);
    const double norm = std::hypot(l.first, l.second);
    ASSERT_LE(norm, radius * (1.0 + 1e-12));
    const Tangent u = end_velocity(k, g, l);
    const double slip = std::hypot(u.first, u.second);
    if (norm < radius * (1.0 - 1e-9)) {
      EXPECT_LT(slip, 1e-9 * std::hypot(g.first, g.second));  // sticking: no slip
    } else {
      const double cross = l.first * u.second - l.second * u.first;
      const double dot = l.first * u.first + l.second * u.second;
      EXPECT_LT(std::abs(std::atan2(cross, -dot)), 1e-8);
    }
    const double best = objective(k, g, l);
    double brute = 0.0;  // lambda = 0
    for (int i = 0; i < 200; ++i) {
      for (int j = 1; j <= 100; ++j) {
        const double a = 2.0 * kPi * i / 200.0, r = radius * j / 100.0;
        brute = std::min(brute, objective(k, g, {r * std::cos(a), r * std::sin(a)}));
      }
    }
    EXPECT_LE(best, brute + 1e-12 * (1.0 + std::abs(brute)));
  }
}

}  // namespace
}  // namespace wmr
