#pragma once

// The quadratic a contact's friction impulse minimises, written out for the friction
// solvers' tests (the disk and the ellipse): 0.5 l^T K l + g^T l, and its gradient, the
// end-of-step slip velocity K l + g.
#include "sim/bullet/friction_disk.h"

namespace wmr::testing {

inline double objective(const FrictionBlock& k, const Tangent& g, const Tangent& l) {
  return 0.5 * (k.k11 * l.first * l.first + 2.0 * k.k12 * l.first * l.second +
                k.k22 * l.second * l.second) +
         g.first * l.first + g.second * l.second;
}

inline Tangent end_velocity(const FrictionBlock& k, const Tangent& g, const Tangent& l) {
  return {k.k11 * l.first + k.k12 * l.second + g.first,
          k.k12 * l.first + k.k22 * l.second + g.second};
}

}  // namespace wmr::testing
