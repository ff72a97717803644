#pragma once

#include <cstddef>
#include <vector>

namespace wmr {

/// How a cubic spline ends (the two conditions its knots leave free).
enum class SplineEnds {
  kNatural,   // S''(t_0) = S''(t_n) = 0: least bending energy, straight at both ends
  kNotAKnot,  // S''' continuous at t_1 and t_{n-1}: reproduces any cubic exactly
};

/// The C² cubic spline S through knots (t_i, y_i), i = 0..n, t strictly increasing.
///
/// With h_i = t_{i+1} - t_i, d_i = (y_{i+1} - y_i) / h_i and M_i = S''(t_i), the
/// piece on [t_i, t_{i+1}] is, for tau = t - t_i,
///   S(t)   = y_i + b_i tau + M_i tau^2 / 2 + (M_{i+1} - M_i) tau^3 / (6 h_i),
///   b_i    = d_i - h_i (2 M_i + M_{i+1}) / 6,
/// which passes through both knots of the piece and makes S'' the line from M_i to
/// M_{i+1}: S and S'' are continuous by construction. S' continuous at each interior
/// knot t_i (S'(t_i) from the left, b_{i-1} + (M_{i-1} + 2 M_i) h_{i-1} / 6, equals
/// b_i from the right) is the tridiagonal row, i = 1..n-1,
///   h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (d_i - d_{i-1}),
/// n - 1 equations in n + 1 unknowns; the ends give the last two:
///   natural:     M_0 = M_n = 0;
///   not-a-knot:  S''' equal on both sides of t_1, (M_1 - M_0) / h_0 = (M_2 - M_1) / h_1,
///                so M_0 = ((h_0 + h_1) M_1 - h_0 M_2) / h_1; substituted into row 1
///                it becomes  (h_0 + h_1)(h_0 + 2 h_1) / h_1 M_1 + (h_1^2 - h_0^2) / h_1 M_2
///                = 6 (d_1 - d_0), and likewise at t_{n-1}. Needs n >= 3 (4 knots).
/// Every row is strictly diagonally dominant (|b| > |a| + |c|: 2 (h_{i-1} + h_i) against
/// h_{i-1} + h_i, and (h_0 + h_1)(h_0 + 2 h_1) against |h_1 - h_0| (h_0 + h_1) at the
/// not-a-knot ends), so Thomas' algorithm (Gaussian elimination without pivoting)
/// solves it stably in O(n).
///
/// Accuracy for a smooth f sampled at spacing h (de Boor, "A Practical Guide to
/// Splines", ch. IV-V): not-a-knot gives |S - f| = O(h^4 |f''''|), |S' - f'| = O(h^3),
/// |S'' - f''| = O(h^2) up to the ends, and S = f for any cubic f. Natural ends force
/// S'' = 0 there, so for f'' != 0 at an end the error grows to O(h^2) near it.
///
/// Fewer knots: 2 give the line through them (both ends); 3 with not-a-knot give the
/// parabola through them (one cubic with S''' = 0 on both pieces). Outside [t_0, t_n]
/// S continues as the cubic of its end piece.
class CubicSpline {
 public:
  /// S and its first two derivatives at one instant.
  struct Derivatives {
    double value{0.0};
    double first{0.0};
    double second{0.0};
  };

  /// Throws std::invalid_argument when the sizes differ, there are fewer than 2 knots,
  /// a knot or value is not finite, or the knots do not increase strictly (naming the
  /// index).
  CubicSpline(std::vector<double> knots, std::vector<double> values, SplineEnds ends);

  /// S, S' and S'' at t (any t: outside the knots the end piece continues).
  Derivatives at(double t) const;
  /// The cubic of piece `piece` (0..n-1) at t, also outside it: the one-sided limits at
  /// a knot, for checks of continuity.
  Derivatives on_piece(std::size_t piece, double t) const;
  /// The piece that holds t: i with t_i <= t < t_{i+1}, clamped to 0..n-1.
  std::size_t piece_of(double t) const;

  const std::vector<double>& knots() const { return knots_; }
  const std::vector<double>& values() const { return values_; }
  /// M_i = S''(t_i).
  const std::vector<double>& second_derivatives() const { return second_; }

 private:
  std::vector<double> knots_;
  std::vector<double> values_;
  std::vector<double> second_;
};

/// Solves the tridiagonal system  sub[i] x[i-1] + diagonal[i] x[i] + super[i] x[i+1] = rhs[i]
/// (sub[0] and super[n-1] unused) by Thomas' algorithm. REQUIRES: equal sizes and a
/// strictly diagonally dominant matrix (then no pivot vanishes).
std::vector<double> solve_tridiagonal(const std::vector<double>& sub,
                                      const std::vector<double>& diagonal,
                                      const std::vector<double>& super, std::vector<double> rhs);

}  // namespace wmr
