#include "sim/bullet/friction_disk.h"

#include <algorithm>
#include <cmath>

namespace wmr {
namespace {

constexpr int kMaxIterations = 100;
constexpr double kRimTolerance = 1e-14;  // relative, on |lambda| - radius

/// |(x, y)|. Not std::hypot: its guard against overflow costs more than the rest of a
/// Newton step in glibc, and impulses [N s] and velocities [m/s] are far from 1e150.
double length(double x, double y) { return std::sqrt(x * x + y * y); }

/// (K + rho I)^-1, symmetric; `ok` false when the matrix is singular.
FrictionBlock shifted_inverse(const FrictionBlock& k, double rho, bool* ok) {
  const double a = k.k11 + rho, d = k.k22 + rho;
  const double det = a * d - k.k12 * k.k12;
  *ok = det > 1e-300;
  if (!*ok) return {};
  return {d / det, -k.k12 / det, a / det};
}

/// -A v of a symmetric A.
Tangent negated_product(const FrictionBlock& a, const Tangent& v) {
  return {-(a.k11 * v.first + a.k12 * v.second), -(a.k12 * v.first + a.k22 * v.second)};
}

}  // namespace

Tangent minimise_on_friction_disk(const FrictionBlock& k, const Tangent& g, double radius,
                                  int* rim_steps) {
  if (rim_steps) *rim_steps = 0;
  const double g_norm = length(g.first, g.second);
  if (!(radius > 0.0) || g_norm == 0.0) return {};
  const double trace = k.k11 + k.k22;
  const double det = k.k11 * k.k22 - k.k12 * k.k12;
  bool ok = false;
  if (det > 1e-12 * trace * trace) {
    const FrictionBlock inverse = shifted_inverse(k, 0.0, &ok);
    const Tangent sticking = negated_product(inverse, g);
    if (ok &&
        sticking.first * sticking.first + sticking.second * sticking.second <= radius * radius) {
      return sticking;
    }
  }
  // Sliding: the bracket from K's eigenvalues k_min <= k_max.
  const double half_gap = length(0.5 * (k.k11 - k.k22), k.k12);
  const double k_min = std::max(0.0, 0.5 * trace - half_gap);
  const double k_max = 0.5 * trace + half_gap;
  double low = std::max(0.0, g_norm / radius - k_max);
  double high = std::max(low, g_norm / radius - k_min);
  double rho = low > 0.0 || det > 1e-12 * trace * trace ? low : high;
  Tangent lambda;
  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    if (rim_steps) *rim_steps = iteration + 1;
    // One inverse serves lambda and its slope d lambda / d rho = -(K + rho I)^-1 lambda.
    const FrictionBlock inverse = shifted_inverse(k, rho, &ok);
    if (!ok) {  // only at rho = 0 with K singular: start from the bracket's top
      rho = high;
      continue;
    }
    lambda = negated_product(inverse, g);
    const double norm = length(lambda.first, lambda.second);
    if (std::abs(norm - radius) <= kRimTolerance * radius) break;
    (norm > radius ? low : high) = rho;
    // d psi / d rho = (lambda . d lambda / d rho) / |lambda|^3.
    const Tangent slope = negated_product(inverse, lambda);
    const double dpsi =
        (lambda.first * slope.first + lambda.second * slope.second) / (norm * norm * norm);
    const double psi = 1.0 / radius - 1.0 / norm;
    double next = dpsi < 0.0 ? rho - psi / dpsi : 0.5 * (low + high);
    if (!(next >= low && next <= high)) next = 0.5 * (low + high);
    if (next == rho) break;
    rho = next;
  }
  const double norm = length(lambda.first, lambda.second);
  if (!(norm > 0.0)) return {};
  return {lambda.first * radius / norm, lambda.second * radius / norm};
}

}  // namespace wmr
