#include "controller/cubic_spline.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace wmr {
namespace {

/// M_i = S''(t_i) for the knots and end conditions (see the header for the rows).
std::vector<double> solve_second_derivatives(const std::vector<double>& t,
                                             const std::vector<double>& y, SplineEnds ends) {
  const std::size_t n = t.size() - 1;  // pieces
  std::vector<double> m(n + 1, 0.0);
  if (n == 1) return m;  // the line through two knots
  std::vector<double> h(n), d(n);
  for (std::size_t i = 0; i < n; ++i) {
    h[i] = t[i + 1] - t[i];
    d[i] = (y[i + 1] - y[i]) / h[i];
  }
  if (ends == SplineEnds::kNotAKnot && n == 2) {
    // One parabola through the three knots: S'' = 2 y[t_0, t_1, t_2] everywhere.
    const double curvature = 2.0 * (d[1] - d[0]) / (t[2] - t[0]);
    return std::vector<double>(3, curvature);
  }
  // Rows i = 1..n-1 for the unknowns M_1..M_{n-1}, stored at r = i - 1.
  const std::size_t rows = n - 1;
  std::vector<double> sub(rows, 0.0), diagonal(rows, 0.0), super(rows, 0.0), rhs(rows, 0.0);
  for (std::size_t r = 0; r < rows; ++r) {
    const std::size_t i = r + 1;
    sub[r] = h[i - 1];
    diagonal[r] = 2.0 * (h[i - 1] + h[i]);
    super[r] = h[i];
    rhs[r] = 6.0 * (d[i] - d[i - 1]);
  }
  if (ends == SplineEnds::kNotAKnot) {
    // M_0 = ((h_0 + h_1) M_1 - h_0 M_2) / h_1 folded into row 1, and
    // M_n = ((h_{n-2} + h_{n-1}) M_{n-1} - h_{n-1} M_{n-2}) / h_{n-2} into row n-1.
    diagonal[0] = (h[0] + h[1]) * (h[0] + 2.0 * h[1]) / h[1];
    super[0] = (h[1] * h[1] - h[0] * h[0]) / h[1];
    const double a = h[n - 2];
    const double b = h[n - 1];
    sub[rows - 1] = (a * a - b * b) / a;
    diagonal[rows - 1] = (a + b) * (2.0 * a + b) / a;
  }
  const std::vector<double> interior = solve_tridiagonal(sub, diagonal, super, rhs);
  std::copy(interior.begin(), interior.end(), m.begin() + 1);
  if (ends == SplineEnds::kNotAKnot) {
    m[0] = ((h[0] + h[1]) * m[1] - h[0] * m[2]) / h[1];
    m[n] = ((h[n - 2] + h[n - 1]) * m[n - 1] - h[n - 1] * m[n - 2]) / h[n - 2];
  }
  return m;
}

}  // namespace

std::vector<double> solve_tridiagonal(const std::vector<double>& sub,
                                      const std::vector<double>& diagonal,
                                      const std::vector<double>& super, std::vector<double> rhs) {
  const std::size_t n = diagonal.size();
  if (n == 0) return rhs;
  // Forward sweep: eliminate the sub-diagonal, keeping the modified super-diagonal.
  std::vector<double> c(n, 0.0);
  double pivot = diagonal[0];
  c[0] = n > 1 ? super[0] / pivot : 0.0;
  rhs[0] /= pivot;
  for (std::size_t i = 1; i < n; ++i) {
    pivot = diagonal[i] - sub[i] * c[i - 1];
    c[i] = i + 1 < n ? super[i] / pivot : 0.0;
    rhs[i] = (rhs[i] - sub[i] * rhs[i - 1]) / pivot;
  }
  // Back substitution.
  for (std::size_t i = n - 1; i-- > 0;) rhs[i] -= c[i] * rhs[i + 1];
  return rhs;
}

CubicSpline::CubicSpline(std::vector<double> knots, std::vector<double> values, SplineEnds ends)
    : knots_(std::move(knots)), values_(std::move(values)) {
  if (knots_.size() != values_.size()) {
    throw std::invalid_argument("cubic spline: " + std::to_string(knots_.size()) + " knots but " +
                                std::to_string(values_.size()) + " values");
  }
  if (knots_.size() < 2) {
    throw std::invalid_argument("cubic spline: needs at least 2 knots, got " +
                                std::to_string(knots_.size()));
  }
  for (std::size_t i = 0; i < knots_.size(); ++i) {
    if (!std::isfinite(knots_[i]) || !std::isfinite(values_[i])) {
      throw std::invalid_argument("cubic spline: knot " + std::to_string(i) + " is not finite");
    }
    if (i > 0 && !(knots_[i] > knots_[i - 1])) {
      throw std::invalid_argument("cubic spline: knot " + std::to_string(i) +
                                  " does not follow knot " + std::to_string(i - 1));
    }
  }
  second_ = solve_second_derivatives(knots_, values_, ends);
}

std::size_t CubicSpline::piece_of(double t) const {
  const auto after = std::upper_bound(knots_.begin(), knots_.end(), t);
  const auto index = static_cast<std::size_t>(
      std::max<std::ptrdiff_t>(0, std::distance(knots_.begin(), after) - 1));
  return std::min(index, knots_.size() - 2);
}

CubicSpline::Derivatives CubicSpline::on_piece(std::size_t i, double t) const {
  const double h = knots_[i + 1] - knots_[i];
  const double m0 = second_[i];
  const double m1 = second_[i + 1];
  const double slope = (values_[i + 1] - values_[i]) / h - h * (2.0 * m0 + m1) / 6.0;
  const double jerk = (m1 - m0) / h;  // S''' on this piece
  const double tau = t - knots_[i];
  return {values_[i] + tau * (slope + tau * (m0 / 2.0 + tau * jerk / 6.0)),
          slope + tau * (m0 + tau * jerk / 2.0), m0 + tau * jerk};
}

CubicSpline::Derivatives CubicSpline::at(double t) const { return on_piece(piece_of(t), t); }

}  // namespace wmr
