// Tests minimise_on_friction_ellipse, anisotropic Coulomb friction at one contact, against
// closed forms, its optimality conditions and a brute-force search over the ellipse.

#include "sim/bullet/friction_ellipse.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/support/friction_block_math.h"

namespace wmr {
namespace {

constexpr double kPi = 3.14159265358979323846;

using wmr::testing::end_velocity;
using wmr::testing::objective;

/// A vector's components along the ellipse's first axis and the axis 90 deg from it.
Tangent in_axes(const FrictionEllipse& e, const Tangent& v) {
  const double c = e.first_axis.first, s = e.first_axis.second;
  return {c * v.first + s * v.second, -s * v.first + c * v.second};
}

// Axes turned 30 deg from the rows; mu1 / mu = 1, mu2 / mu = 0.4; N mu = radius 2 N s.
const FrictionEllipse kWheel{{std::cos(kPi / 6), std::sin(kPi / 6)}, 1.0, 0.4};

// Sliding along an axis under an isotropic block: the slip keeps its direction, so the
// impulse is -mu1 N along the rolling direction, -mu2 N along the axle.
TEST(FrictionEllipseTest, SlidingAlongEachAxisGivesItsCoefficient) {
  const FrictionBlock k{0.1, 0.0, 0.1};
  const double radius = 2.0, c = kWheel.first_axis.first, s = kWheel.first_axis.second;
  // |g| = 50 m/s: far beyond sticking (|g| / k = 500 N s).
  const Tangent along =
      in_axes(kWheel, minimise_on_friction_ellipse(k, {50 * c, 50 * s}, radius, kWheel));
  EXPECT_NEAR(along.first, -radius * 1.0, 1e-12);
  EXPECT_NEAR(along.second, 0.0, 1e-12);
  const Tangent across =
      in_axes(kWheel, minimise_on_friction_ellipse(k, {-50 * s, 50 * c}, radius, kWheel));
  EXPECT_NEAR(across.first, 0.0, 1e-12);
  EXPECT_NEAR(across.second, -radius * 0.4, 1e-12);
}

// Oblique slip with no coupling (K -> 0, the slip is g): maximum dissipation picks the
// point of the ellipse farthest along -g, lambda_i = -N mu_i^2 g_i / |(mu_1 g_1, mu_2 g_2)|
// in the axes (Lagrange: -g = nu D^-2 lambda on |D^-1 lambda| = N).
TEST(FrictionEllipseTest, ObliqueSlidingLiesWhereMaximumDissipationPutsIt) {
  const double radius = 2.0;
  for (const double angle : {20.0, 45.0, 70.0, 135.0}) {
    SCOPED_TRACE(angle);
    const double a = angle * kPi / 180.0;
    const Tangent slip_in_axes{std::cos(a), std::sin(a)};
    const double c = kWheel.first_axis.first, s = kWheel.first_axis.second;
    const Tangent g{c * slip_in_axes.first - s * slip_in_axes.second,
                    s * slip_in_axes.first + c * slip_in_axes.second};
    const Tangent l =
        in_axes(kWheel, minimise_on_friction_ellipse({0.0, 0.0, 0.0}, g, radius, kWheel));
    const double m1 = kWheel.first_scale, m2 = kWheel.second_scale;
    const double norm = std::hypot(m1 * slip_in_axes.first, m2 * slip_in_axes.second);
    EXPECT_NEAR(l.first, -radius * m1 * m1 * slip_in_axes.first / norm, 1e-12);
    EXPECT_NEAR(l.second, -radius * m2 * m2 * slip_in_axes.second / norm, 1e-12);
  }
}

// A wheel's block (mobile along its spin, stiff across, turned 30 deg like the ellipse):
// sliding, the impulse is on the ellipse and the end-of-step slip u = K lambda + g is along
// the ellipse's inward normal there, -D^-2 lambda (in the axes): the KKT conditions.
TEST(FrictionEllipseTest, SlidingUnderCouplingMeetsTheOptimalityConditions) {
  const double c = std::cos(kPi / 6), s = std::sin(kPi / 6), along = 0.149, across = 0.062;
  const FrictionBlock k{along * c * c + across * s * s, (along - across) * c * s,
                        along * s * s + across * c * c};
  const double radius = 0.9;
  for (const Tangent& g : {Tangent{0.5, 0.5}, Tangent{-0.3, 0.8}, Tangent{0.9, -0.1}}) {
    const Tangent l = minimise_on_friction_ellipse(k, g, radius, kWheel);
    const Tangent la = in_axes(kWheel, l), ua = in_axes(kWheel, end_velocity(k, g, l));
    EXPECT_NEAR(std::hypot(la.first / kWheel.first_scale, la.second / kWheel.second_scale), radius,
                1e-12);
    const Tangent normal{la.first / (kWheel.first_scale * kWheel.first_scale),
                         la.second / (kWheel.second_scale * kWheel.second_scale)};
    const double cross = normal.first * ua.second - normal.second * ua.first;
    EXPECT_NEAR(cross / (std::hypot(normal.first, normal.second) * std::hypot(ua.first, ua.second)),
                0.0, 1e-10);
    EXPECT_LT(normal.first * ua.first + normal.second * ua.second, 0.0);
  }
}

// Inside the ellipse the contact sticks: lambda = -K^-1 g, u = 0.
TEST(FrictionEllipseTest, StickingInsideTheEllipseStopsTheSlip) {
  const FrictionBlock k{2.0, 0.3, 1.0};
  const Tangent g{0.1, 0.05};
  const Tangent l = minimise_on_friction_ellipse(k, g, 1.0, kWheel);
  const Tangent u = end_velocity(k, g, l);
  EXPECT_NEAR(u.first, 0.0, 1e-14);
  EXPECT_NEAR(u.second, 0.0, 1e-14);
}

// mu2 = 0: a segment along the rolling direction: there the 1-D Coulomb law, clamp(-g/k).
TEST(FrictionEllipseTest, AZeroCoefficientLeavesTheSegmentOfTheOther) {
  const FrictionEllipse rolling_only{{1.0, 0.0}, 1.0, 0.0};
  const FrictionBlock k{0.5, 0.1, 0.4};
  const Tangent stick = minimise_on_friction_ellipse(k, {0.2, 3.0}, 1.0, rolling_only);
  EXPECT_NEAR(stick.first, -0.4, 1e-15);  // -g_1 / k_11, within 1
  EXPECT_EQ(stick.second, 0.0);
  const Tangent slide = minimise_on_friction_ellipse(k, {2.0, 3.0}, 1.0, rolling_only);
  EXPECT_EQ(slide.first, -1.0);
  EXPECT_EQ(slide.second, 0.0);
  const Tangent none = minimise_on_friction_ellipse(k, {2.0, 3.0}, 1.0, {{1.0, 0.0}, 0.0, 0.0});
  EXPECT_EQ(none.first, 0.0);
  EXPECT_EQ(none.second, 0.0);
}

// Equal scales are the disk.
TEST(FrictionEllipseTest, EqualCoefficientsAreTheDisk) {
  const FrictionBlock k{0.149, 0.03, 0.062};
  const Tangent g{0.5, -0.7};
  const Tangent disk = minimise_on_friction_disk(k, g, 0.9);
  const Tangent ellipse = minimise_on_friction_ellipse(k, g, 0.9, {{0.6, 0.8}, 1.0, 1.0});
  EXPECT_NEAR(ellipse.first, disk.first, 1e-13);
  EXPECT_NEAR(ellipse.second, disk.second, 1e-13);
}

// Random blocks, slips and ellipses (seeded): no point of a fine polar grid over the
// ellipse does better than the solution.
TEST(FrictionEllipseTest, NoPointOfTheEllipseDoesBetter) {
  std::mt19937 random(20240611);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), positive(0.05, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double a = positive(random), b = positive(random), off = unit(random);
    const FrictionBlock k{a * a + 0.2 * off * off, 0.2 * a * off, b * b + 0.01};
    const Tangent g{2 * unit(random), 2 * unit(random)};
    const double angle = kPi * unit(random);
    const FrictionEllipse e{{std::cos(angle), std::sin(angle)}, positive(random), positive(random)};
    const double radius = positive(random);
    const Tangent best = minimise_on_friction_ellipse(k, g, radius, e);
    const double best_value = objective(k, g, best);
    for (int i = 0; i <= 40; ++i) {
      for (int j = 0; j < 90; ++j) {
        const double rho = radius * i / 40.0, phi = 2 * kPi * j / 90.0;
        const double la = e.first_scale * rho * std::cos(phi);
        const double lb = e.second_scale * rho * std::sin(phi);
        const Tangent l{e.first_axis.first * la - e.first_axis.second * lb,
                        e.first_axis.second * la + e.first_axis.first * lb};
        ASSERT_GE(objective(k, g, l), best_value - 1e-12)
            << "trial " << trial << ": K " << k.k11 << " " << k.k12 << " " << k.k22 << ", g "
            << g.first << " " << g.second;
      }
    }
  }
}

}  // namespace
}  // namespace wmr
