// Tests the cubic spline: it interpolates its knots, is C² at them, reproduces what
// its end conditions promise exactly, and converges at the orders of de Boor's bounds.
#include "controller/cubic_spline.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

namespace wmr {
namespace {

// Values here are O(1) and pieces O(0.1..1) long: evaluating a piece's cubic costs a
// few ulps of its largest term, about 1e-15. 1e-12 leaves three orders for the
// solve's rounding (the system is diagonally dominant, so well conditioned).
constexpr double kRounding = 1e-12;

/// Uneven knots on [0, ~n]: spacings drawn from [0.3, 1.2] with a fixed seed.
std::vector<double> uneven_knots(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> spacing(0.3, 1.2);
  std::vector<double> t{0.0};
  while (t.size() < n) t.push_back(t.back() + spacing(rng));
  return t;
}

std::vector<double> random_values(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::vector<double> y;
  while (y.size() < n) y.push_back(value(rng));
  return y;
}

TEST(CubicSpline, InterpolatesTheKnotsExactly) {
  for (const SplineEnds ends : {SplineEnds::kNatural, SplineEnds::kNotAKnot}) {
    for (const std::size_t n : {2u, 3u, 4u, 5u, 17u}) {
      const std::vector<double> t = uneven_knots(n, 7);
      const std::vector<double> y = random_values(n, 11);
      const CubicSpline spline(t, y, ends);
      for (std::size_t i = 0; i < n; ++i) {
        EXPECT_NEAR(spline.at(t[i]).value, y[i], kRounding) << "knot " << i << " of " << n;
      }
    }
  }
}

TEST(CubicSpline, IsTwiceContinuouslyDifferentiableAtTheKnots) {
  // The one-sided limits at an interior knot: the left piece's cubic at its right end
  // against the right piece's at its left end. They agree to rounding (by
  // construction for S and S'', by the solved rows for S').
  for (const SplineEnds ends : {SplineEnds::kNatural, SplineEnds::kNotAKnot}) {
    const std::vector<double> t = uneven_knots(12, 3);
    const CubicSpline spline(t, random_values(12, 5), ends);
    for (std::size_t i = 1; i + 1 < t.size(); ++i) {
      const CubicSpline::Derivatives left = spline.on_piece(i - 1, t[i]);
      const CubicSpline::Derivatives right = spline.on_piece(i, t[i]);
      EXPECT_NEAR(left.value, right.value, kRounding) << "knot " << i;
      EXPECT_NEAR(left.first, right.first, kRounding) << "knot " << i;
      EXPECT_NEAR(left.second, right.second, kRounding) << "knot " << i;
    }
  }
}

TEST(CubicSpline, NotAKnotEndsReproduceACubicExactly) {
  // f = 1 - 2 t + 0.5 t^2 + 0.3 t^3 satisfies every row of the not-a-knot system (its
  // S''' is one constant), so the unique solution is f itself: value and derivatives
  // match everywhere, past the ends too, to rounding (values reach ~300 at t = 10).
  const auto f = [](double t) { return 1.0 - 2.0 * t + 0.5 * t * t + 0.3 * t * t * t; };
  const auto df = [](double t) { return -2.0 + t + 0.9 * t * t; };
  const auto d2f = [](double t) { return 1.0 + 1.8 * t; };
  for (const std::size_t n : {4u, 5u, 9u}) {
    const std::vector<double> t = uneven_knots(n, 17);
    std::vector<double> y;
    for (double ti : t) y.push_back(f(ti));
    const CubicSpline spline(t, y, SplineEnds::kNotAKnot);
    for (double s = t.front() - 1.0; s <= t.back() + 1.0; s += 0.037) {
      const CubicSpline::Derivatives d = spline.at(s);
      const double scale = 1.0 + std::abs(f(s));
      EXPECT_NEAR(d.value, f(s), 1e-12 * scale * 10) << "t = " << s;
      EXPECT_NEAR(d.first, df(s), 1e-12 * scale * 10) << "t = " << s;
      EXPECT_NEAR(d.second, d2f(s), 1e-12 * scale * 10) << "t = " << s;
    }
  }
}

TEST(CubicSpline, ThreeKnotsNotAKnotIsTheirParabola) {
  const auto f = [](double t) { return 2.0 - t + 0.75 * t * t; };
  const std::vector<double> t{-1.0, 0.4, 2.0};
  const CubicSpline spline(t, {f(t[0]), f(t[1]), f(t[2])}, SplineEnds::kNotAKnot);
  for (double s = -2.0; s <= 3.0; s += 0.1) {
    EXPECT_NEAR(spline.at(s).value, f(s), kRounding) << "t = " << s;
    EXPECT_NEAR(spline.at(s).second, 1.5, kRounding) << "t = " << s;
  }
}

TEST(CubicSpline, NaturalEndsHaveNoCurvatureAndTwoKnotsGiveTheLine) {
  const std::vector<double> t = uneven_knots(9, 23);
  const CubicSpline spline(t, random_values(9, 29), SplineEnds::kNatural);
  EXPECT_EQ(spline.second_derivatives().front(), 0.0);
  EXPECT_EQ(spline.second_derivatives().back(), 0.0);

  const CubicSpline line({1.0, 3.0}, {2.0, -2.0}, SplineEnds::kNatural);
  for (double s : {0.0, 1.0, 2.2, 3.0, 5.0}) {
    EXPECT_NEAR(line.at(s).value, 2.0 - 2.0 * (s - 1.0), kRounding);
    EXPECT_NEAR(line.at(s).first, -2.0, kRounding);
    EXPECT_EQ(line.at(s).second, 0.0);
  }
}

/// The largest errors of value, first and second derivative of the spline through
/// f = exp(t) sin(3 t) on [0, 2] at n + 1 even knots, over a grid 20 times finer.
struct Errors {
  double value, first, second;
};
Errors errors_on_smooth_function(std::size_t n, SplineEnds ends) {
  const auto f = [](double t) { return std::exp(t) * std::sin(3.0 * t); };
  const auto df = [](double t) {
    return std::exp(t) * (std::sin(3.0 * t) + 3.0 * std::cos(3.0 * t));
  };
  const auto d2f = [](double t) {
    return std::exp(t) * (-8.0 * std::sin(3.0 * t) + 6.0 * std::cos(3.0 * t));
  };
  std::vector<double> t, y;
  for (std::size_t i = 0; i <= n; ++i) {
    t.push_back(2.0 * static_cast<double>(i) / static_cast<double>(n));
    y.push_back(f(t.back()));
  }
  const CubicSpline spline(t, y, ends);
  Errors e{0.0, 0.0, 0.0};
  for (std::size_t k = 0; k <= 20 * n; ++k) {
    const double s = 2.0 * static_cast<double>(k) / static_cast<double>(20 * n);
    const CubicSpline::Derivatives d = spline.at(s);
    e.value = std::max(e.value, std::abs(d.value - f(s)));
    e.first = std::max(e.first, std::abs(d.first - df(s)));
    e.second = std::max(e.second, std::abs(d.second - d2f(s)));
  }
  return e;
}

TEST(CubicSpline, NotAKnotErrorShrinksAsTheFourthPowerOfTheSpacing) {
  // de Boor: |S - f| = O(h^4), |S' - f'| = O(h^3), |S'' - f''| = O(h^2). Halving h
  // from 2/16 to 2/128 must cut each error by at least 2^(order - 0.3): the 0.3 allows
  // for the pre-asymptotic spread of the observed order (measured 3.82-3.97,
  // 2.84-2.97 and 1.86-1.98 on this f, nearing 4, 3 and 2).
  Errors previous = errors_on_smooth_function(16, SplineEnds::kNotAKnot);
  for (const std::size_t n : {32u, 64u, 128u}) {
    const Errors e = errors_on_smooth_function(n, SplineEnds::kNotAKnot);
    EXPECT_GT(std::log2(previous.value / e.value), 3.7) << "n = " << n;
    EXPECT_GT(std::log2(previous.first / e.first), 2.7) << "n = " << n;
    EXPECT_GT(std::log2(previous.second / e.second), 1.7) << "n = " << n;
    previous = e;
  }
  // And the constant: f'''' = Im((1 + 3i)^4 e^((1 + 3i) t)), so |f''''| <= 100 e^2 = 739
  // on [0, 2]; with h = 1/64 the clamped-end bound 5/384 h^4 max|f''''| is 5.7e-7.
  // Not-a-knot ends stay within a small multiple of it (measured 1.22e-6, 2.1 times).
  EXPECT_LT(errors_on_smooth_function(128, SplineEnds::kNotAKnot).value, 3.0 * 5.7e-7);
}

TEST(CubicSpline, NaturalEndsCostAnOrderWhereTheCurvatureIsNotZero) {
  // f'' = 6 at t = 0 and 59 at t = 2, but the natural spline has S'' = 0 there:
  // near the ends the value error is only O(h^2). Halving h cuts it by about 4 (measured
  // order 2.00), not 16.
  const Errors coarse = errors_on_smooth_function(64, SplineEnds::kNatural);
  const Errors fine = errors_on_smooth_function(128, SplineEnds::kNatural);
  const double order = std::log2(coarse.value / fine.value);
  EXPECT_GT(order, 1.7);
  EXPECT_LT(order, 2.5);
  EXPECT_GT(fine.value, 10.0 * errors_on_smooth_function(128, SplineEnds::kNotAKnot).value);
}

TEST(SolveTridiagonal, MatchesADenseSolve) {
  // A seeded diagonally dominant system against Eigen's LU of the dense matrix; both
  // are backward stable on a matrix of condition number ~3, so they agree to ~1e-15.
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> off(-1.0, 1.0);
  const std::size_t n = 50;
  std::vector<double> sub(n), diagonal(n), super(n), rhs(n);
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(50, 50);
  Eigen::VectorXd b(50);
  for (std::size_t i = 0; i < n; ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    sub[i] = i > 0 ? off(rng) : 0.0;
    super[i] = i + 1 < n ? off(rng) : 0.0;
    diagonal[i] = 2.5 + off(rng);  // > |sub| + |super|
    rhs[i] = off(rng);
    dense(r, r) = diagonal[i];
    if (i > 0) dense(r, r - 1) = sub[i];
    if (i + 1 < n) dense(r, r + 1) = super[i];
    b(r) = rhs[i];
  }
  const std::vector<double> x = solve_tridiagonal(sub, diagonal, super, rhs);
  const Eigen::VectorXd expected = dense.partialPivLu().solve(b);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_NEAR(x[i], expected(static_cast<Eigen::Index>(i)), kRounding) << i;
  }
}

TEST(CubicSpline, RefusesKnotsThatDoNotIncrease) {
  EXPECT_THROW(CubicSpline({0.0, 1.0, 1.0, 2.0}, {0.0, 1.0, 2.0, 3.0}, SplineEnds::kNotAKnot),
               std::invalid_argument);
  EXPECT_THROW(CubicSpline({0.0, 1.0}, {0.0}, SplineEnds::kNatural), std::invalid_argument);
  EXPECT_THROW(CubicSpline({0.0}, {0.0}, SplineEnds::kNatural), std::invalid_argument);
  EXPECT_THROW(CubicSpline({0.0, std::nan(""), 2.0}, {0.0, 1.0, 2.0}, SplineEnds::kNatural),
               std::invalid_argument);
  try {
    CubicSpline({0.0, 1.0, 0.5, 2.0}, {0.0, 1.0, 2.0, 3.0}, SplineEnds::kNotAKnot);
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "cubic spline: knot 2 does not follow knot 1");
  }
}

}  // namespace
}  // namespace wmr
