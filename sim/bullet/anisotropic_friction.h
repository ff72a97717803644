#pragma once

#include <LinearMath/btVector3.h>

namespace wmr {

/// Gazebo's friction of a collider turned by an axle: mu1 along the wheel's rolling
/// direction (perpendicular to the axle in the contact plane), mu2 across it, along the
/// axle. A collider carries one as its user pointer (btCollisionObject::setUserPointer;
/// nothing else here sets one), with its friction set to max(mu1, mu2);
/// CoulombFrictionSolver then bounds that contact's friction by the ellipse
/// |(lambda_1 / mu1, lambda_2 / mu2)| <= N. A collider without one is isotropic.
struct AnisotropicFriction {
  btVector3 axle{0, 1, 0};   // unit, in the collider's frame
  double first_scale{1.0};   // mu1 / max(mu1, mu2) [-], in [0, 1]
  double second_scale{1.0};  // mu2 / max(mu1, mu2) [-], in [0, 1]
};

}  // namespace wmr
