#pragma once

#include <LinearMath/btMatrix3x3.h>
#include <LinearMath/btVector3.h>

#include <vector>

class btMultiBody;

namespace wmr {

/// The joint-space mass matrix M of a floating-base btMultiBody, factorised once a step,
/// so that the velocity change of a unit impulse along a contact row, M^-1 J^T, is two
/// products instead of an articulated-body pass (btMultiBody::calcAccelerationDeltasMultiDof,
/// which Bullet's contact setup calls once a row, three times a contact point).
///
/// Coordinates are Bullet's generalised velocities: the base's angular velocity and the
/// velocity of its centre of mass, both in the world [rad/s, m/s], then the joints' rates.
/// Every column is a twist in the world, taken at the base's centre of mass c_0 in the
/// configuration Bullet cached for its last forward dynamics (the links' rotations from
/// their parents and the offsets of their centres of mass): the base's angular velocity
/// column k is (e_k, 0), its linear one (0, e_k), and a degree of freedom of link j with
/// Bullet's motion axis (s_top, s_bottom) in j's frame at j's centre of mass c_j is
///   a = R_j s_top,  l = R_j s_bottom + a x (c_0 - c_j),
/// R_j the link's rotation into the world. M comes from the composite-rigid-body algorithm:
/// with each subtree's spatial inertia at c_0 (mass m, first moment h = sum m_b (c_b - c_0),
/// rotational inertia J = sum R_b I_b R_b^T + m_b [c_b - c_0]x^T [c_b - c_0]x, accumulated
/// from the leaves), a column (a, l) of a link meets the momentum
///   (J a + h x l, m l + a x h)
/// of the link's subtree, and M_ik is column i's dot product with it for each column i that
/// moves the link (its ancestors' and the base's). M is factorised as L^T L along the tree
/// (Featherstone's LTL, no fill-in: L_ki is zero unless column i moves column k's link;
/// the base's six columns move every link, so they are one dense 6 x 6 block) and L is
/// inverted once, W = L^-1 with L's pattern, so that M^-1 f = W (W^T f) is two products
/// (a row's two triangular solves were a chain of dependent steps that cost more time than
/// their arithmetic). A contact row's J is non-zero only on the columns that move its link,
/// an ancestor-closed set, and so is W^T J^T: contact_row makes J from the columns' twists
/// and sums only over those columns. Reuses its buffers from step to step.
class MultibodyMassMatrix {
 public:
  /// Whether `body` is one this covers: a moving base and no kinematic links (Bullet's
  /// articulated-body pass treats those as fixed).
  static bool covers(const btMultiBody& body);

  /// M of `body` in its cached configuration, factorised; false when M is not positive
  /// definite (a massless body). REQUIRES covers(body) and Bullet's forward dynamics run
  /// for this configuration.
  bool update(const btMultiBody& body);

  /// out = M^-1 force, both of length size() and apart. REQUIRES a successful update().
  void solve(const double* force, double* out) const;

  /// The contact row of a unit impulse along the world `direction` at the world `point` on
  /// `link` (-1 for the base), as btMultiBody::fillContactJacobianMultiDof fills it to
  /// round-off: J_c = direction . (l_c + a_c x (point - c_0)) for the columns that move the
  /// link, zero for the others; and unit = M^-1 J^T. Both of length size() and apart.
  /// REQUIRES a successful update().
  void contact_row(int link, const btVector3& point, const btVector3& direction, double* jacobian,
                   double* unit) const;

  /// getNumDofs() + 6 of the body last updated.
  int size() const { return size_; }
  /// M(row, column) [kg, kg m or kg m^2].
  double entry(int row, int column) const { return mass_[index(row, column)]; }

 private:
  // A subtree's spatial inertia at c_0, in the world.
  struct Inertia {
    double mass{0};                                   // [kg]
    btVector3 moment;                                 // h [kg m]
    double xx{0}, yy{0}, zz{0}, xy{0}, xz{0}, yz{0};  // J [kg m^2]
    void add(const Inertia& other);
  };

  std::size_t index(int row, int column) const {
    return static_cast<std::size_t>(row * size_ + column);
  }

  int size_{0};
  btVector3 base_centre_;              // c_0 [m]
  std::vector<double> mass_;           // M, row-major
  std::vector<double> factor_;         // L with M = L^T L in its lower triangle, row-major
  std::vector<double> inverse_lower_;  // W = L^-1, lower, row-major
  double base_factor_[6][6]{};         // the base's block of L
  double base_inverse_[6][6]{};        // the base's block of W
  // Per column: the column above it in the tree (-1 for the first), its twist (a, l).
  std::vector<int> parent_;
  std::vector<btVector3> angular_, linear_;
  // Per body (0 the base, link i at i + 1): the last column that moves it, its rotation
  // into the world, its centre of mass and its subtree's inertia.
  std::vector<int> last_column_;
  std::vector<btMatrix3x3> rotation_;
  std::vector<btVector3> centre_;
  std::vector<Inertia> subtree_;
};

}  // namespace wmr
