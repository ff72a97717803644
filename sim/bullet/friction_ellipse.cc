#include "sim/bullet/friction_ellipse.h"

#include <algorithm>
#include <cmath>

namespace wmr {
namespace {

/// u^T K v of two tangent vectors.
double form(const FrictionBlock& k, const Tangent& u, const Tangent& v) {
  return u.first * (k.k11 * v.first + k.k12 * v.second) +
         u.second * (k.k12 * v.first + k.k22 * v.second);
}

double dot(const Tangent& u, const Tangent& v) { return u.first * v.first + u.second * v.second; }

}  // namespace

Tangent minimise_on_friction_ellipse(const FrictionBlock& k, const Tangent& g, double radius,
                                     const FrictionEllipse& ellipse) {
  if (!(radius > 0.0)) return {};
  const double norm = std::hypot(ellipse.first_axis.first, ellipse.first_axis.second);
  const double c = ellipse.first_axis.first / norm, s = ellipse.first_axis.second / norm;
  // T's columns: each axis, scaled (the second axis is the first turned by +90 deg).
  const Tangent column_a{c * ellipse.first_scale, s * ellipse.first_scale};
  const Tangent column_b{-s * ellipse.second_scale, c * ellipse.second_scale};
  const bool has_a = ellipse.first_scale > 0.0, has_b = ellipse.second_scale > 0.0;
  if (!has_a && !has_b) return {};
  if (!has_a || !has_b) {
    // A segment lambda = t m, |m| <= radius: minimise 1/2 (t^T K t) m^2 + (t^T g) m.
    const Tangent& t = has_a ? column_a : column_b;
    const double curvature = form(k, t, t), slope = dot(t, g);
    double m = 0.0;
    if (curvature > 0.0) {
      m = std::clamp(-slope / curvature, -radius, radius);
    } else if (slope != 0.0) {
      m = slope > 0.0 ? -radius : radius;
    }
    return {t.first * m, t.second * m};
  }
  const FrictionBlock scaled{form(k, column_a, column_a), form(k, column_a, column_b),
                             form(k, column_b, column_b)};
  const Tangent m = minimise_on_friction_disk(scaled, {dot(column_a, g), dot(column_b, g)}, radius);
  return {column_a.first * m.first + column_b.first * m.second,
          column_a.second * m.first + column_b.second * m.second};
}

}  // namespace wmr
