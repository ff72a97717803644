#pragma once

#include <LinearMath/btMatrix3x3.h>
#include <LinearMath/btVector3.h>

#include <vector>

class btMultiBody;

namespace wmr {

/// The joint-space mass matrix M of a floating-base btMultiBody, factorised once a step,
/// so that the velocity change of a unit impulse along a contact row, M^-1 J^T, is two
/// triangular solves instead of an articulated-body pass
/// (btMultiBody::calcAccelerationDeltasMultiDof, which Bullet's contact setup calls once
/// a row, three times a contact point).
///
/// Coordinates are Bullet's generalised velocities: the base's angular velocity and the
/// velocity of its centre of mass, both in the world [rad/s, m/s], then the joints' rates.
/// With each body's angular velocity w_b = Jw_b qdot and centre-of-mass velocity
/// v_b = Jv_b qdot in the configuration Bullet cached for its last forward dynamics (the
/// links' rotations from their parents and the offsets of their centres of mass),
///   M = sum_b Jw_b^T R_b I_b R_b^T Jw_b + m_b Jv_b^T Jv_b,
/// m_b, I_b the body's mass and principal inertia, R_b its rotation into the world. A
/// degree of freedom of link j moves each body b at or below j by
///   w_b += R_j s_top,  v_b += R_j s_bottom + (R_j s_top) x (c_b - c_j),
/// (s_top, s_bottom) Bullet's motion axis in link j's frame at its centre of mass c_j; the
/// base's angular velocity moves b's centre by w x (c_b - c_base). M is factorised by
/// Cholesky's method and inverted once, so that each row's M^-1 J^T is one product (a
/// row's two triangular solves were a chain of dependent steps that cost more time than
/// their arithmetic). Reuses its buffers from step to step.
class MultibodyMassMatrix {
 public:
  /// Whether `body` is one this covers: a moving base and no kinematic links (Bullet's
  /// articulated-body pass treats those as fixed).
  static bool covers(const btMultiBody& body);

  /// M of `body` in its cached configuration, factorised; false when M is not positive
  /// definite (a massless body). REQUIRES covers(body) and Bullet's forward dynamics run
  /// for this configuration.
  bool update(const btMultiBody& body);

  /// out = M^-1 force, both of length size(). REQUIRES a successful update().
  void solve(const double* force, double* out) const;

  /// getNumDofs() + 6 of the body last updated.
  int size() const { return size_; }
  /// M(row, column) [kg, kg m or kg m^2].
  double entry(int row, int column) const { return mass_[index(row, column)]; }

 private:
  std::size_t index(int row, int column) const {
    return static_cast<std::size_t>(row * size_ + column);
  }

  int size_{0};
  std::vector<double> mass_;    // M, row-major
  std::vector<double> factor_;  // L with M = L L^T, lower, row-major; 1 / L_jj on its diagonal
  std::vector<double> lower_inverse_;  // L^-1, row-major
  std::vector<double> inverse_;        // M^-1 = L^-T L^-1, row-major
  // Per body (0 the base, link i at i + 1): rotation into the world, centre of mass.
  std::vector<btMatrix3x3> rotation_;
  std::vector<btVector3> centre_;
  // The columns of one body's Jacobian that are not zero: index, Jw, Jv, and I Jw.
  std::vector<int> columns_;
  std::vector<btVector3> angular_, linear_, inertia_angular_;
};

}  // namespace wmr
