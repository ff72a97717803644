#pragma once

namespace wmr {

/// A contact's tangential Delassus block K = J M^-1 J^T (+ mixing), symmetric positive
/// semi-definite [1/kg]: the tangential velocity change per unit tangential impulse.
struct FrictionBlock {
  double k11{0.0};
  double k12{0.0};
  double k22{0.0};
};

/// A vector in a contact's tangent plane, in its two friction directions.
struct Tangent {
  double first{0.0};
  double second{0.0};
};

/// The impulse of isotropic Coulomb friction at one contact (maximum dissipation):
///   lambda = argmin_{|lambda| <= radius} 1/2 lambda^T K lambda + g^T lambda,
/// g [m/s] the contact's tangential velocity without its friction, radius = mu N
/// [N s] >= 0. Inside the disk the contact sticks (K lambda + g = 0); on its rim it
/// slides, and lambda = -radius u / |u| with u = K lambda + g the end-of-step slip.
/// The rim's lambda = -(K + rho I)^-1 g for the rho > 0 with |lambda| = radius: rho is
/// bracketed by K's eigenvalues, |g| / radius - k_max <= rho <= |g| / radius - k_min,
/// and found by Newton's method on psi(rho) = 1 / radius - 1 / |lambda(rho)| (convex,
/// decreasing: from below Newton's steps stay below the root), kept inside the bracket;
/// the result is scaled onto the rim exactly.
/// `rim_steps`, when given, receives the number of steps the rim's rho took (0 when the
/// contact sticks or has no friction; at most 100). Pure and deterministic.
Tangent minimise_on_friction_disk(const FrictionBlock& block, const Tangent& free_velocity,
                                  double radius, int* rim_steps = nullptr);

}  // namespace wmr
