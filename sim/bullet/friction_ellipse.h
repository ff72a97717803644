#pragma once

#include "sim/bullet/friction_disk.h"

namespace wmr {

/// A contact's friction ellipse (Gazebo's mu along the first friction direction, mu2
/// across it) in the basis of its two friction rows.
struct FrictionEllipse {
  Tangent first_axis{1.0, 0.0};  // unit: the direction of mu1 (a wheel's rolling direction)
  double first_scale{1.0};       // mu1 / mu [-], >= 0 (mu: the coefficient of `radius` below)
  double second_scale{1.0};      // mu2 / mu [-], >= 0, across first_axis
};

/// The impulse of anisotropic Coulomb friction at one contact (maximum dissipation): with
/// lambda_a, lambda_b its components along the ellipse's axes,
///   lambda = argmin 1/2 lambda^T K lambda + g^T lambda  s.t.  |(lambda_a / s1, lambda_b / s2)|
///   <= radius,
/// radius = mu N [N s] >= 0, s1, s2 the ellipse's scales. Solved exactly by the change of
/// variables lambda = T m, T = R diag(s1, s2) (R: the axes' rotation into the rows' basis),
/// which maps the ellipse onto the disk |m| <= radius: m minimises
/// 1/2 m^T (T^T K T) m + (T^T g)^T m on the disk (minimise_on_friction_disk). Sliding, the
/// friction is where the ellipse's normal is the end-of-step slip u = K lambda + g:
/// lambda_a = -radius s1^2 u_a / |(s1 u_a, s2 u_b)|, and likewise b. A zero scale leaves a
/// segment, solved in closed form. Equal scales of 1 are the disk problem to the bit only
/// when the caller skips this (as CoulombFrictionSolver does). Pure and deterministic.
Tangent minimise_on_friction_ellipse(const FrictionBlock& block, const Tangent& free_velocity,
                                     double radius, const FrictionEllipse& ellipse);

}  // namespace wmr
