#pragma once

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>

#include <cstddef>
#include <optional>
#include <vector>

#include "sim/bullet/friction_ellipse.h"
#include "sim/bullet/multibody_mass_matrix.h"

namespace wmr {

/// Bullet's multibody constraint solver with isotropic Coulomb friction at every contact.
///
/// Bullet 3.24 gives each contact two friction rows along fixed tangent directions t1, t2
/// and updates each with its own diagonal scaling before clamping the pair to the cone
/// |lambda| <= mu N. A sliding contact then gets friction along -D^-1 u rather than -u
/// (u: the slip velocity, D: the rows' diagonal effective inverse masses), so a drive wheel
/// (mobile along its spin, stiff across) in combined slip gets friction up to 45 deg off
/// its slip and a skid steer turns several times too stiffly.
///
/// Here the two rows of a contact are solved together, exactly. With K = J M^-1 J^T + C
/// the contact's 2 x 2 Delassus block (C: the rows' constraint-force mixing, 0 unless set)
/// and g its tangential velocity with this contact's own friction removed, the tangential
/// impulse is the maximum-dissipation one:
///   lambda = argmin_{|lambda| <= mu N} 1/2 lambda^T K lambda + g^T lambda,
/// i.e. sticking (end-of-step slip u = K lambda + g = 0) when the unconstrained impulse
/// -K^-1 g lies inside the disk, else sliding with lambda = -mu N u / |u|: friction opposes
/// the end-of-step slip velocity exactly, with magnitude mu N, whatever the wheel's
/// inertia, the contact's heading or the mix of longitudinal and lateral slip. On the rim
/// lambda = -(K + rho I)^-1 g for the rho >= 0 with |lambda| = mu N, found by safeguarded
/// Newton iteration on 1/mu N - 1/|lambda(rho)| (convex and decreasing in rho, so Newton
/// from below converges monotonically). The block solves take part in Bullet's
/// Gauss-Seidel sweeps in place of its cone step; everything else (joint limits, normal
/// rows, rolling and spinning friction) is Bullet's own.
///
/// A contact of a collider that carries AnisotropicFriction (Gazebo's mu1 along its
/// wheel's rolling direction, mu2 along the axle) is bounded by the ellipse
/// |(lambda_1 / mu1, lambda_2 / mu2)| <= N with its axes along the rolling and axle
/// directions of that contact, solved exactly (minimise_on_friction_ellipse); Bullet's
/// rows keep their directions, the ellipse is expressed in their basis. Every other contact
/// is solved on the disk as above, to the bit.
///
/// J, M^-1 J^T, the rows' mixing and their targets are fixed during one solve, so each
/// contact's K and targets are computed once in the setup, not in every sweep. Each solve
/// starts every persisting contact's normal and friction rows from the impulses of the
/// step before (Bullet starts them from zero), and the coupled rows' impulses reach the
/// multibodies' own velocity change once, in the finish, rather than in every sweep.
///
/// The rows of a multibody's contacts with a fixed body (the ground) are set up field for
/// field as Bullet's convertMultiBodyContact sets them, except that each row's J and
/// M^-1 J^T come from one factorisation of the multibody's mass matrix a step
/// (MultibodyMassMatrix::contact_row) instead of Bullet's Jacobian and an articulated-body
/// pass a row; every other contact, and the solver modes this does not follow, take
/// Bullet's own conversion.
///
/// Deterministic: the same operations in the same order for the same inputs.
class CoulombFrictionSolver final : public btMultiBodyConstraintSolver {
 protected:
  /// Bullet's setup, then what stays fixed during the solve of each contact's friction rows
  /// (FrictionPair) and the friction ellipse of each anisotropic contact.
  btScalar solveGroupCacheFriendlySetup(btCollisionObject** bodies, int numBodies,
                                        btPersistentManifold** manifolds, int numManifolds,
                                        btTypedConstraint** constraints, int numConstraints,
                                        const btContactSolverInfo& info,
                                        btIDebugDraw* debugDrawer) override;
  btScalar solveSingleIteration(int iteration, btCollisionObject** bodies, int numBodies,
                                btPersistentManifold** manifolds, int numManifolds,
                                btTypedConstraint** constraints, int numConstraints,
                                const btContactSolverInfo& info,
                                btIDebugDraw* debugDrawer) override;
  /// Bullet's conversion of contacts into solver rows, with each multibody's M^-1 J^T
  /// from one factorisation of its mass matrix a step (convert_ground_contact) for the
  /// contacts of a multibody with a fixed body.
  void convertContacts(btPersistentManifold** manifolds, int numManifolds,
                       const btContactSolverInfo& info) override;
  /// The coupled friction rows' impulses applied to the multibodies, then Bullet's finish.
  btScalar solveGroupCacheFriendlyFinish(btCollisionObject** bodies, int numBodies,
                                         const btContactSolverInfo& info) override;

 private:
  /// How a friction row is solved, and for the first row of a contact's pair what stays
  /// fixed during one solve.
  struct FrictionPair {
    enum class Kind {
      kLone,      // one row of its contact: Bullet's update (a segment of the disk) is exact
      kSingular,  // a pair with a row Bullet disabled: each row's own (no-op) update
      kCoupled,   // a pair solved together on the disk or ellipse
      kSecond,    // the second row of a pair, solved with the first
    };
    Kind kind{Kind::kLone};
    FrictionBlock block;  // K = J M^-1 J^T + C of the pair [1/kg]
    Tangent mixing;       // each row's constraint-force mixing in velocity per impulse [1/kg]
    Tangent target;       // each row's rhs / jacDiagABInv: target minus initial velocity [m/s]
  };

  /// Solves one contact's two friction rows on the disk of radius `radius` (or on its
  /// `ellipse`); returns the squared norm of the velocity change it made (Bullet's
  /// residual measure).
  btScalar solve_contact_friction(const FrictionPair& pair, btMultiBodySolverConstraint& first,
                                  btMultiBodySolverConstraint& second, btScalar radius,
                                  const FrictionEllipse* ellipse);
  /// Whether convert_ground_contact handles `manifold` exactly as Bullet would: one side a
  /// multibody MultibodyMassMatrix covers, the other fixed, no spinning or rolling
  /// friction, no friction anchors, no Bullet anisotropic friction.
  bool is_ground_contact(btPersistentManifold& manifold, const btContactSolverInfo& info);
  /// Bullet's convertMultiBodyContact for such a manifold: a normal row and two friction
  /// rows per point in reach.
  void convert_ground_contact(btPersistentManifold& manifold, const btContactSolverInfo& info);
  /// Bullet's setupMultiBodyContactConstraint for such a row, M^-1 J^T from the
  /// multibody's MultibodyMassMatrix.
  void set_up_ground_row(btMultiBodySolverConstraint& row, const btVector3& normal,
                         btManifoldPoint& point, const btContactSolverInfo& info, bool is_friction);
  /// The factorised mass matrix of `body` this step, made on first use; null when it has
  /// none (MultibodyMassMatrix::update).
  const MultibodyMassMatrix* mass_matrix(const btMultiBody& body);

  /// Sorts the friction rows into pairs and computes what stays fixed during their solve.
  void set_up_friction_pairs();
  /// J Delta v of a row: its relative velocity change so far in this solve [m/s].
  btScalar row_velocity_change(const btMultiBodySolverConstraint& row);
  /// J_a M^-1 J_b^T of two rows of one contact [1/kg].
  btScalar coupling(const btMultiBodySolverConstraint& a, const btMultiBodySolverConstraint& b);
  /// Starts each contact's normal and coupled friction rows from its impulses of the
  /// previous step.
  void warm_start(const btContactSolverInfo& info);
  /// Adds `impulse` along `row` to the solver's velocity changes of its bodies.
  void add_velocity_change(const btMultiBodySolverConstraint& row, btScalar impulse);
  /// Adds `impulse` along `row` to its multibodies' pending velocity change.
  void add_multibody_change(const btMultiBodySolverConstraint& row, btScalar impulse);
  /// Bullet's generic row update, with the multibodies' positions marked stale.
  btScalar resolve_row(const btMultiBodySolverConstraint& row);

  // The mass matrices of this step's multibodies, the first mass_matrix_count_ in
  // first-use order (the entries and their buffers are kept from step to step).
  struct BodyMassMatrix {
    const btMultiBody* body{nullptr};
    MultibodyMassMatrix matrix;
    bool factorised{false};
  };
  std::vector<BodyMassMatrix> mass_matrices_;
  std::size_t mass_matrix_count_{0};
  // Per contact friction row: how it is solved (the first row of a pair carries the pair).
  std::vector<FrictionPair> pairs_;
  // Per contact friction row (the first of each pair): its ellipse, if anisotropic; empty
  // when no contact of this solve is.
  std::vector<std::optional<FrictionEllipse>> ellipses_;
};

}  // namespace wmr
