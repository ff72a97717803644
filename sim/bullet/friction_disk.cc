#include "sim/bullet/friction_disk.h"

#include <algorithm>
#include <cmath>

namespace wmr {
namespace {

constexpr int kMaxIterations = 100;
constexpr double kRimTolerance = 1e-14;  // relative, on |lambda| - radius

/// -(K + rho I)^-1 g; `ok` false when the matrix is singular.
Tangent shifted_solve(const FrictionBlock& k, const Tangent& g, double rho, bool* ok) {
  const double a = k.k11 + rho, d = k.k22 + rho;
  const double det = a * d - k.k12 * k.k12;
  *ok = det > 1e-300;
  if (!*ok) return {};
  return {-(d * g.first - k.k12 * g.second) / det, -(a * g.second - k.k12 * g.first) / det};
}

}  // namespace

Tangent minimise_on_friction_disk(const FrictionBlock& k, const Tangent& g, double radius) {
  const double g_norm = std::hypot(g.first, g.second);
  if (!(radius > 0.0) || g_norm == 0.0) return {};
  const double trace = k.k11 + k.k22;
  const double det = k.k11 * k.k22 - k.k12 * k.k12;
  bool ok = false;
  if (det > 1e-12 * trace * trace) {
    const Tangent sticking = shifted_solve(k, g, 0.0, &ok);
    if (ok && std::hypot(sticking.first, sticking.second) <= radius) return sticking;
  }
  // Sliding: the bracket from K's eigenvalues k_min <= k_max.
  const double half_gap = std::hypot(0.5 * (k.k11 - k.k22), k.k12);
  const double k_min = std::max(0.0, 0.5 * trace - half_gap);
  const double k_max = 0.5 * trace + half_gap;
  double low = std::max(0.0, g_norm / radius - k_max);
  double high = std::max(low, g_norm / radius - k_min);
  double rho = low > 0.0 || det > 1e-12 * trace * trace ? low : high;
  Tangent lambda;
  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    lambda = shifted_solve(k, g, rho, &ok);
    if (!ok) {  // only at rho = 0 with K singular: start from the bracket's top
      rho = high;
      continue;
    }
    const double norm = std::hypot(lambda.first, lambda.second);
    if (std::abs(norm - radius) <= kRimTolerance * radius) break;
    (norm > radius ? low : high) = rho;
    // d lambda / d rho = -(K + rho I)^-1 lambda; d psi / d rho = (lambda . dlambda) / |lambda|^3.
    const Tangent slope = shifted_solve(k, {-lambda.first, -lambda.second}, rho, &ok);
    const double dpsi =
        -(lambda.first * slope.first + lambda.second * slope.second) / (norm * norm * norm);
    const double psi = 1.0 / radius - 1.0 / norm;
    double next = dpsi > 0.0 ? rho - psi / dpsi : 0.5 * (low + high);
    if (!(next >= low && next <= high)) next = 0.5 * (low + high);
    if (next == rho) break;
    rho = next;
  }
  const double norm = std::hypot(lambda.first, lambda.second);
  if (!(norm > 0.0)) return {};
  return {lambda.first * radius / norm, lambda.second * radius / norm};
}

}  // namespace wmr
