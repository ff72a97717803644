#include "sim/bullet/coulomb_friction_solver.h"

#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "sim/bullet/anisotropic_friction.h"
#include "sim/bullet/friction_disk.h"

namespace wmr {

btScalar CoulombFrictionSolver::resolve_row(const btMultiBodySolverConstraint& row) {
  const btScalar residual = resolveSingleConstraintRowGeneric(row);
  if (row.m_multiBodyA) row.m_multiBodyA->setPosUpdated(false);
  if (row.m_multiBodyB) row.m_multiBodyB->setPosUpdated(false);
  return residual;
}

namespace {

/// One body's side of a solver row: Bullet keeps the two in parallel fields, a multibody's
/// as indices into the solver's Jacobian arrays, a rigid body's as the row's vectors.
struct RowSide {
  btMultiBody* multibody;                // null for a rigid body (or none)
  int jacobian;                          // J and M^-1 J^T of the row in the arrays
  int velocity;                          // the multibody's velocity change
  int solver_body;                       // the rigid body in the solver's pool, -1: none
  const btVector3* normal;               // rigid body: the row's direction
  const btVector3* relpos_cross_normal;  // rigid body: r x n
  const btVector3* angular_component;    // rigid body: I^-1 (r x n)
};

std::array<RowSide, 2> sides(const btMultiBodySolverConstraint& row) {
  return {{{row.m_multiBodyA, row.m_jacAindex, row.m_deltaVelAindex, row.m_solverBodyIdA,
            &row.m_contactNormal1, &row.m_relpos1CrossNormal, &row.m_angularComponentA},
           {row.m_multiBodyB, row.m_jacBindex, row.m_deltaVelBindex, row.m_solverBodyIdB,
            &row.m_contactNormal2, &row.m_relpos2CrossNormal, &row.m_angularComponentB}}};
}

}  // namespace

btScalar CoulombFrictionSolver::row_velocity_change(const btMultiBodySolverConstraint& row) {
  btScalar change = 0.0;
  for (const RowSide& side : sides(row)) {
    if (side.multibody) {
      const int dofs = side.multibody->getNumDofs() + 6;
      for (int i = 0; i < dofs; ++i) {
        change +=
            m_data.m_jacobians[side.jacobian + i] * m_data.m_deltaVelocities[side.velocity + i];
      }
    } else if (side.solver_body >= 0) {
      const btSolverBody& body = m_tmpSolverBodyPool[side.solver_body];
      change += side.normal->dot(body.m_deltaLinearVelocity) +
                side.relpos_cross_normal->dot(body.m_deltaAngularVelocity);
    }
  }
  return change;
}

btScalar CoulombFrictionSolver::coupling(const btMultiBodySolverConstraint& a,
                                         const btMultiBodySolverConstraint& b) {
  // Both rows belong to one contact, so they act on the same bodies: J_a times the
  // velocity change a unit impulse along b makes (Bullet keeps M^-1 J_b^T per row).
  btScalar value = 0.0;
  const std::array<RowSide, 2> of_a = sides(a), of_b = sides(b);
  for (std::size_t k = 0; k < 2; ++k) {
    const RowSide& side = of_a[k];
    if (side.multibody) {
      const int dofs = side.multibody->getNumDofs() + 6;
      for (int i = 0; i < dofs; ++i) {
        value += m_data.m_jacobians[side.jacobian + i] *
                 m_data.m_deltaVelocitiesUnitImpulse[of_b[k].jacobian + i];
      }
    } else if (side.solver_body >= 0) {
      const btSolverBody& body = m_tmpSolverBodyPool[side.solver_body];
      if (body.m_originalBody) {
        value += side.normal->dot(*of_b[k].normal * body.m_invMass * body.m_linearFactor) +
                 side.relpos_cross_normal->dot(*of_b[k].angular_component * body.m_angularFactor);
      }
    }
  }
  return value;
}

// Bullet's header defines DIRECTLY_UPDATE_VELOCITY_DURING_SOLVER_ITERATIONS: its own row
// updates put an impulse into the solver's velocity changes and into the multibody's own
// pending change (applyDeltaVeeMultiDof2, applied after the solve). The sweeps read only
// the former, so the coupled friction rows leave the latter to the finish, once per solve.
void CoulombFrictionSolver::add_velocity_change(const btMultiBodySolverConstraint& row,
                                                btScalar impulse) {
  for (const RowSide& side : sides(row)) {
    if (side.multibody) {
      applyDeltaVee(&m_data.m_deltaVelocitiesUnitImpulse[side.jacobian], impulse, side.velocity,
                    side.multibody->getNumDofs() + 6);
    } else if (side.solver_body >= 0) {
      btSolverBody& body = m_tmpSolverBodyPool[side.solver_body];
      body.internalApplyImpulse(*side.normal * body.internalGetInvMass(), *side.angular_component,
                                impulse);
    }
  }
}

void CoulombFrictionSolver::add_multibody_change(const btMultiBodySolverConstraint& row,
                                                 btScalar impulse) {
  for (const RowSide& side : sides(row)) {
    if (!side.multibody) continue;
    side.multibody->applyDeltaVeeMultiDof2(&m_data.m_deltaVelocitiesUnitImpulse[side.jacobian],
                                           impulse);
    side.multibody->setPosUpdated(false);
  }
}

void CoulombFrictionSolver::set_up_friction_pairs() {
  // The multibody world always asks for two rows per contact
  // (SOLVER_USE_2_FRICTION_DIRECTIONS), stored as consecutive pairs.
  const int rows = m_multiBodyFrictionContactConstraints.size();
  pairs_.assign(static_cast<std::size_t>(rows), FrictionPair{});
  for (int j = 0; j < rows;) {
    const btMultiBodySolverConstraint& first = m_multiBodyFrictionContactConstraints[j];
    if (!(j + 1 < rows &&
          m_multiBodyFrictionContactConstraints[j + 1].m_frictionIndex == first.m_frictionIndex)) {
      j += 1;  // a lone row
      continue;
    }
    const btMultiBodySolverConstraint& second = m_multiBodyFrictionContactConstraints[j + 1];
    FrictionPair& pair = pairs_[static_cast<std::size_t>(j)];
    pairs_[static_cast<std::size_t>(j + 1)].kind = FrictionPair::Kind::kSecond;
    j += 2;
    if (first.m_jacDiagABInv == 0.0 || second.m_jacDiagABInv == 0.0) {
      pair.kind = FrictionPair::Kind::kSingular;
      continue;
    }
    // Constraint-force mixing per row in velocity units per impulse (m_cfm carries a
    // factor jacDiagABInv), the block K and the targets relative to any target motion
    // (rhs / jacDiagABInv is target - initial velocity).
    pair.kind = FrictionPair::Kind::kCoupled;
    pair.mixing = {first.m_cfm / first.m_jacDiagABInv, second.m_cfm / second.m_jacDiagABInv};
    pair.block = {coupling(first, first) + pair.mixing.first, coupling(first, second),
                  coupling(second, second) + pair.mixing.second};
    pair.target = {first.m_rhs / first.m_jacDiagABInv, second.m_rhs / second.m_jacDiagABInv};
  }
}

void CoulombFrictionSolver::warm_start(const btContactSolverInfo& info) {
  // Bullet starts every contact row from zero (and warm-starts the normal rows only with
  // SOLVER_USE_ARTICULATED_WARMSTARTING, never the friction rows): a wheel rolling or
  // sticking carries nearly last step's impulses, so starting from those leaves the
  // sweeps less to do to reach the same residual. The manifold keeps each point's last
  // impulses (Bullet's finish writes them back), along the same tangents while its normal
  // stays.
  const bool normals_started = (info.m_solverMode & SOLVER_USE_ARTICULATED_WARMSTARTING) != 0;
  for (int i = 0; i < m_multiBodyNormalContactConstraints.size(); ++i) {
    btMultiBodySolverConstraint& normal = m_multiBodyNormalContactConstraints[i];
    const auto* point = static_cast<const btManifoldPoint*>(normal.m_originalContactPoint);
    if (!normals_started && point->m_appliedImpulse > 0.0) {
      normal.m_appliedImpulse = point->m_appliedImpulse;
      add_velocity_change(normal, point->m_appliedImpulse);
      add_multibody_change(normal, point->m_appliedImpulse);
    }
    const int j = normal.m_frictionIndex;
    if (j < 0 || j >= m_multiBodyFrictionContactConstraints.size() ||
        pairs_[static_cast<std::size_t>(j)].kind != FrictionPair::Kind::kCoupled) {
      continue;
    }
    btMultiBodySolverConstraint& first = m_multiBodyFrictionContactConstraints[j];
    btMultiBodySolverConstraint& second = m_multiBodyFrictionContactConstraints[j + 1];
    first.m_appliedImpulse = point->m_appliedImpulseLateral1;
    second.m_appliedImpulse = point->m_appliedImpulseLateral2;
    add_velocity_change(first, point->m_appliedImpulseLateral1);
    add_velocity_change(second, point->m_appliedImpulseLateral2);
  }
}

btScalar CoulombFrictionSolver::solveGroupCacheFriendlyFinish(btCollisionObject** bodies,
                                                              int numBodies,
                                                              const btContactSolverInfo& info) {
  // The coupled friction rows' impulses reach the multibodies here, whole (see
  // add_velocity_change).
  for (int j = 0; j < m_multiBodyFrictionContactConstraints.size(); ++j) {
    if (pairs_[static_cast<std::size_t>(j)].kind != FrictionPair::Kind::kCoupled) continue;
    for (int k = j; k < j + 2; ++k) {
      const btMultiBodySolverConstraint& row = m_multiBodyFrictionContactConstraints[k];
      add_multibody_change(row, row.m_appliedImpulse);
    }
  }
  return btMultiBodyConstraintSolver::solveGroupCacheFriendlyFinish(bodies, numBodies, info);
}

btScalar CoulombFrictionSolver::solveGroupCacheFriendlySetup(
    btCollisionObject** bodies, int numBodies, btPersistentManifold** manifolds, int numManifolds,
    btTypedConstraint** constraints, int numConstraints, const btContactSolverInfo& info,
    btIDebugDraw* debugDrawer) {
  const btScalar result = btMultiBodyConstraintSolver::solveGroupCacheFriendlySetup(
      bodies, numBodies, manifolds, numManifolds, constraints, numConstraints, info, debugDrawer);
  set_up_friction_pairs();
  warm_start(info);
  ellipses_.clear();
  // Each anisotropic contact: its point and its axle in the world.
  struct Axled {
    const btManifoldPoint* point;
    btVector3 axle;
    const AnisotropicFriction* friction;
  };
  std::vector<Axled> axled;
  for (int m = 0; m < numManifolds; ++m) {
    const btPersistentManifold& manifold = *manifolds[m];
    for (const btCollisionObject* body : {manifold.getBody0(), manifold.getBody1()}) {
      const auto* friction = static_cast<const AnisotropicFriction*>(body->getUserPointer());
      if (friction == nullptr) continue;
      for (int p = 0; p < manifold.getNumContacts(); ++p) {
        axled.push_back({&manifold.getContactPoint(p),
                         body->getWorldTransform().getBasis() * friction->axle, friction});
      }
      break;  // one side's friction per contact
    }
  }
  if (axled.empty()) return result;
  const int rows = m_multiBodyFrictionContactConstraints.size();
  ellipses_.resize(static_cast<std::size_t>(rows));
  for (int j = 0; j < rows; ++j) {
    const auto* point = static_cast<const btManifoldPoint*>(
        m_multiBodyFrictionContactConstraints[j].m_originalContactPoint);
    for (const Axled& contact : axled) {
      if (contact.point != point) continue;
      // The rolling direction, axle x normal, in the rows' basis (Bullet's tangents).
      const btVector3 rolling = contact.axle.cross(point->m_normalWorldOnB);
      const AnisotropicFriction& f = *contact.friction;
      FrictionEllipse ellipse{
          {rolling.dot(point->m_lateralFrictionDir1), rolling.dot(point->m_lateralFrictionDir2)},
          f.first_scale,
          f.second_scale};
      if (!(rolling.length() > 1e-6)) {
        // The axle along the normal (a wheel on its side): no rolling direction, so the
        // lower coefficient both ways.
        const double lower = std::min(f.first_scale, f.second_scale);
        ellipse = {{1.0, 0.0}, lower, lower};
      }
      ellipses_[static_cast<std::size_t>(j)] = ellipse;
      break;
    }
    if (ellipses_[static_cast<std::size_t>(j)]) ++j;  // its pair's second row shares it
  }
  return result;
}

btScalar CoulombFrictionSolver::solve_contact_friction(const FrictionPair& pair,
                                                       btMultiBodySolverConstraint& first,
                                                       btMultiBodySolverConstraint& second,
                                                       btScalar radius,
                                                       const FrictionEllipse* ellipse) {
  first.m_lowerLimit = second.m_lowerLimit = -radius;
  first.m_upperLimit = second.m_upperLimit = radius;
  // The end-of-step tangential velocities w relative to any target motion.
  const FrictionBlock& block = pair.block;
  const btScalar lambda1 = first.m_appliedImpulse, lambda2 = second.m_appliedImpulse;
  const btScalar w1 = row_velocity_change(first) - pair.target.first + pair.mixing.first * lambda1;
  const btScalar w2 =
      row_velocity_change(second) - pair.target.second + pair.mixing.second * lambda2;
  // Without this contact's own friction impulse: g = w - K lambda.
  const Tangent free_velocity{w1 - (block.k11 * lambda1 + block.k12 * lambda2),
                              w2 - (block.k12 * lambda1 + block.k22 * lambda2)};
  const Tangent next = ellipse
                           ? minimise_on_friction_ellipse(block, free_velocity, radius, *ellipse)
                           : minimise_on_friction_disk(block, free_velocity, radius);
  const btScalar delta1 = next.first - lambda1, delta2 = next.second - lambda2;
  first.m_appliedImpulse = next.first;
  second.m_appliedImpulse = next.second;
  add_velocity_change(first, delta1);
  add_velocity_change(second, delta2);
  const btScalar change1 = block.k11 * delta1 + block.k12 * delta2;
  const btScalar change2 = block.k12 * delta1 + block.k22 * delta2;
  return change1 * change1 + change2 * change2;
}

btScalar CoulombFrictionSolver::solveSingleIteration(
    int iteration, btCollisionObject** bodies, int numBodies, btPersistentManifold** manifolds,
    int numManifolds, btTypedConstraint** constraints, int numConstraints,
    const btContactSolverInfo& info, btIDebugDraw* debugDrawer) {
  // The order of Bullet's own sweep: rigid bodies' rows, multibody joint rows, normal
  // contact rows, then friction.
  btScalar residual = btSequentialImpulseConstraintSolver::solveSingleIteration(
      iteration, bodies, numBodies, manifolds, numManifolds, constraints, numConstraints, info,
      debugDrawer);
  btScalar joint_residual = 0.0;
  const int joint_rows = m_multiBodyNonContactConstraints.size();
  for (int inner = 0; inner < info.m_numNonContactInnerIterations; ++inner) {
    joint_residual = 0.0;
    for (int j = 0; j < joint_rows; ++j) {
      const int index = (iteration & 1) ? j : joint_rows - 1 - j;  // alternate, as Bullet does
      const btScalar r = resolve_row(m_multiBodyNonContactConstraints[index]);
      joint_residual = std::max(joint_residual, r * r);
    }
  }
  residual = std::max(residual, joint_residual);
  if (iteration >= info.m_numIterations) return residual;

  for (int j = 0; j < m_multiBodyNormalContactConstraints.size(); ++j) {
    const btScalar r = resolve_row(m_multiBodyNormalContactConstraints[j]);
    residual = std::max(residual, r * r);
  }
  const auto normal_impulse = [&](const btMultiBodySolverConstraint& row) {
    return btScalar(m_multiBodyNormalContactConstraints[row.m_frictionIndex].m_appliedImpulse);
  };
  // Spinning and rolling friction (rows Bullet adds only for colliders that set them)
  // as Bullet solves them.
  for (int j = 0; j < m_multiBodySpinningFrictionContactConstraints.size(); ++j) {
    btMultiBodySolverConstraint& row = m_multiBodySpinningFrictionContactConstraints[j];
    const btScalar normal = normal_impulse(row);
    if (!(normal > 0.0)) continue;
    row.m_lowerLimit = -row.m_friction * normal;
    row.m_upperLimit = row.m_friction * normal;
    const btScalar r = resolve_row(row);
    residual = std::max(residual, r * r);
  }
  for (int j = 0; j + 1 < m_multiBodyTorsionalFrictionContactConstraints.size(); j += 2) {
    btMultiBodySolverConstraint& a = m_multiBodyTorsionalFrictionContactConstraints[j];
    btMultiBodySolverConstraint& b = m_multiBodyTorsionalFrictionContactConstraints[j + 1];
    const btScalar normal = normal_impulse(a);
    if (!(normal > 0.0) || a.m_frictionIndex != b.m_frictionIndex) continue;
    a.m_lowerLimit = -a.m_friction * normal;
    a.m_upperLimit = a.m_friction * normal;
    b.m_lowerLimit = -b.m_friction * normal;
    b.m_upperLimit = b.m_friction * normal;
    const btScalar r = resolveConeFrictionConstraintRows(a, b);
    residual = std::max(residual, r * r);
    for (btMultiBody* body : {a.m_multiBodyA, a.m_multiBodyB, b.m_multiBodyA, b.m_multiBodyB}) {
      if (body) body->setPosUpdated(false);
    }
  }
  // Contact friction, by the pairs found in the setup.
  const int friction_rows = m_multiBodyFrictionContactConstraints.size();
  for (int j = 0; j < friction_rows; ++j) {
    const FrictionPair& pair = pairs_[static_cast<std::size_t>(j)];
    if (pair.kind == FrictionPair::Kind::kSecond) continue;
    btMultiBodySolverConstraint& first = m_multiBodyFrictionContactConstraints[j];
    const btScalar radius = first.m_friction * std::max(btScalar(0.0), normal_impulse(first));
    if (pair.kind == FrictionPair::Kind::kCoupled) {
      const std::optional<FrictionEllipse>* ellipse =
          ellipses_.empty() ? nullptr : &ellipses_[static_cast<std::size_t>(j)];
      residual = std::max(residual, solve_contact_friction(
                                        pair, first, m_multiBodyFrictionContactConstraints[j + 1],
                                        radius, ellipse && *ellipse ? &**ellipse : nullptr));
      continue;
    }
    // A lone row (a segment of the disk: Bullet's update is exact) or a pair with a row
    // Bullet disabled (nothing to couple, its own update is a no-op).
    const int count = pair.kind == FrictionPair::Kind::kSingular ? 2 : 1;
    btScalar squares = 0.0;
    for (int k = j; k < j + count; ++k) {
      btMultiBodySolverConstraint& row = m_multiBodyFrictionContactConstraints[k];
      row.m_lowerLimit = -radius;
      row.m_upperLimit = radius;
      const btScalar r = resolve_row(row);
      squares += r * r;
    }
    residual = std::max(residual, squares);
  }
  return residual;
}

namespace {

/// The multibody side of a manifold's bodies, null for a plain collision object.
const btMultiBodyLinkCollider* link_collider(const btCollisionObject* object) {
  return btMultiBodyLinkCollider::upcast(object);
}

}  // namespace

const MultibodyMassMatrix* CoulombFrictionSolver::mass_matrix(const btMultiBody& body) {
  for (std::size_t i = 0; i < mass_matrix_count_; ++i) {
    const BodyMassMatrix& entry = mass_matrices_[i];
    if (entry.body == &body) return entry.factorised ? &entry.matrix : nullptr;
  }
  if (mass_matrix_count_ == mass_matrices_.size()) mass_matrices_.emplace_back();
  BodyMassMatrix& entry = mass_matrices_[mass_matrix_count_++];
  entry.body = &body;
  entry.factorised = entry.matrix.update(body);
  return entry.factorised ? &entry.matrix : nullptr;
}

bool CoulombFrictionSolver::is_ground_contact(btPersistentManifold& manifold,
                                              const btContactSolverInfo& info) {
  const btCollisionObject* body0 = manifold.getBody0();
  const btCollisionObject* body1 = manifold.getBody1();
  const btMultiBodyLinkCollider* link0 = link_collider(body0);
  const btMultiBodyLinkCollider* link1 = link_collider(body1);
  if ((link0 == nullptr) == (link1 == nullptr)) return false;
  const btMultiBodyLinkCollider& link = link0 ? *link0 : *link1;
  const btCollisionObject& other = link0 ? *body1 : *body0;
  if (!MultibodyMassMatrix::covers(*link.m_multiBody) || !mass_matrix(*link.m_multiBody)) {
    return false;
  }
  // Fixed: Bullet maps it to its one solver body without an original body.
  if (btRigidBody::upcast(&other) == nullptr || !other.isStaticObject() ||
      other.isKinematicObject()) {
    return false;
  }
  const int fixed = getOrInitSolverBody(const_cast<btCollisionObject&>(other), info.m_timeStep);
  if (m_tmpSolverBodyPool[fixed].m_originalBody != nullptr) return false;
  if (body0->hasAnisotropicFriction(btCollisionObject::CF_ANISOTROPIC_FRICTION) ||
      body1->hasAnisotropicFriction(btCollisionObject::CF_ANISOTROPIC_FRICTION)) {
    return false;
  }
  for (int p = 0; p < manifold.getNumContacts(); ++p) {
    const btManifoldPoint& point = manifold.getContactPoint(p);
    if (point.m_combinedSpinningFriction > 0 || point.m_combinedRollingFriction > 0 ||
        (point.m_contactPointFlags & BT_CONTACT_FLAG_FRICTION_ANCHOR)) {
      return false;
    }
  }
  return true;
}

void CoulombFrictionSolver::convertContacts(btPersistentManifold** manifolds, int numManifolds,
                                            const btContactSolverInfo& info) {
  // Bullet's own conversion for the solver modes this does not follow.
  const int mode = info.m_solverMode;
  if ((mode & SOLVER_USE_ARTICULATED_WARMSTARTING) || !(mode & SOLVER_USE_2_FRICTION_DIRECTIONS) ||
      (mode & SOLVER_ENABLE_FRICTION_DIRECTION_CACHING)) {
    btMultiBodyConstraintSolver::convertContacts(manifolds, numManifolds, info);
    return;
  }
  mass_matrix_count_ = 0;
  for (int i = 0; i < numManifolds; ++i) {
    btPersistentManifold& manifold = *manifolds[i];
    if (is_ground_contact(manifold, info)) {
      convert_ground_contact(manifold, info);
    } else if (!link_collider(manifold.getBody0()) && !link_collider(manifold.getBody1())) {
      convertContact(&manifold, info);
    } else {
      convertMultiBodyContact(&manifold, info);
    }
  }
  // The rest of Bullet's convertContacts: the multibody constraints' rows, started from
  // zero (no articulated warm-starting).
  for (int i = 0; i < m_tmpNumMultiBodyConstraints; ++i) {
    m_data.m_solverBodyPool = &m_tmpSolverBodyPool;
    m_data.m_fixedBodyId = m_fixedBodyId;
    m_tmpMultiBodyConstraints[i]->createConstraintRows(m_multiBodyNonContactConstraints, m_data,
                                                       info);
  }
  for (int i = 0; i < m_multiBodyNonContactConstraints.size(); ++i) {
    m_multiBodyNonContactConstraints[i].m_appliedImpulse = 0;
  }
}

void CoulombFrictionSolver::convert_ground_contact(btPersistentManifold& manifold,
                                                   const btContactSolverInfo& info) {
  auto* body0 = const_cast<btCollisionObject*>(manifold.getBody0());
  auto* body1 = const_cast<btCollisionObject*>(manifold.getBody1());
  const btMultiBodyLinkCollider* link0 = link_collider(body0);
  const btMultiBodyLinkCollider* link1 = link_collider(body1);
  const int solver_body0 = link0 ? -1 : getOrInitSolverBody(*body0, info.m_timeStep);
  const int solver_body1 = link1 ? -1 : getOrInitSolverBody(*body1, info.m_timeStep);
  // Both sides of a row, as Bullet's convertMultiBodyContact and
  // addMultiBodyFrictionConstraint set them.
  const auto sides = [&](btMultiBodySolverConstraint& row, btManifoldPoint& point) {
    row.m_orgConstraint = nullptr;
    row.m_orgDofIndex = -1;
    row.m_solverBodyIdA = solver_body0;
    row.m_solverBodyIdB = solver_body1;
    row.m_multiBodyA = link0 ? link0->m_multiBody : nullptr;
    if (link0) row.m_linkA = link0->m_link;
    row.m_multiBodyB = link1 ? link1->m_multiBody : nullptr;
    if (link1) row.m_linkB = link1->m_link;
    row.m_originalContactPoint = &point;
  };
  for (int p = 0; p < manifold.getNumContacts(); ++p) {
    btManifoldPoint& point = manifold.getContactPoint(p);
    if (!(point.getDistance() <= manifold.getContactProcessingThreshold())) {
      point.m_appliedImpulse = 0;  // Bullet resets what warm-starting would read
      point.m_prevRHS = 0;
      continue;
    }
    const int normal_index = m_multiBodyNormalContactConstraints.size();
    btMultiBodySolverConstraint& normal =
        m_multiBodyNormalContactConstraints.expandNonInitializing();
    sides(normal, point);
    set_up_ground_row(normal, point.m_normalWorldOnB, point, info, false);
    normal.m_frictionIndex = m_multiBodyFrictionContactConstraints.size();
    btPlaneSpace1(point.m_normalWorldOnB, point.m_lateralFrictionDir1, point.m_lateralFrictionDir2);
    point.m_lateralFrictionDir1.normalize();
    point.m_lateralFrictionDir2.normalize();
    for (const btVector3* direction :
         {&point.m_lateralFrictionDir1, &point.m_lateralFrictionDir2}) {
      btMultiBodySolverConstraint& friction =
          m_multiBodyFrictionContactConstraints.expandNonInitializing();
      sides(friction, point);
      friction.m_frictionIndex = normal_index;
      set_up_ground_row(friction, *direction, point, info, true);
    }
    if (info.m_solverMode & SOLVER_DISABLE_VELOCITY_DEPENDENT_FRICTION_DIRECTION) {
      point.m_contactPointFlags |= BT_CONTACT_FLAG_LATERAL_FRICTION_INITIALIZED;
    }
  }
}

void CoulombFrictionSolver::set_up_ground_row(btMultiBodySolverConstraint& row,
                                              const btVector3& normal, btManifoldPoint& point,
                                              const btContactSolverInfo& info, bool is_friction) {
  const btScalar relaxation = info.m_sor;
  btScalar cfm = is_friction ? info.m_frictionCFM : info.m_globalCfm;
  btScalar erp = is_friction ? info.m_frictionERP : info.m_erp2;
  if (!is_friction) {
    const int flags = point.m_contactPointFlags;
    if (flags & (BT_CONTACT_FLAG_HAS_CONTACT_CFM | BT_CONTACT_FLAG_HAS_CONTACT_ERP)) {
      if (flags & BT_CONTACT_FLAG_HAS_CONTACT_CFM) cfm = point.m_contactCFM;
      if (flags & BT_CONTACT_FLAG_HAS_CONTACT_ERP) erp = point.m_contactERP;
    } else if (flags & BT_CONTACT_FLAG_CONTACT_STIFFNESS_DAMPING) {
      btScalar denominator =
          info.m_timeStep * point.m_combinedContactStiffness1 + point.m_combinedContactDamping1;
      if (denominator < SIMD_EPSILON) denominator = SIMD_EPSILON;
      cfm = btScalar(1) / denominator;
      erp = (info.m_timeStep * point.m_combinedContactStiffness1) / denominator;
    }
  }
  cfm *= btScalar(1) / info.m_timeStep;

  // One side is the multibody, the other the fixed body, which adds nothing to the
  // effective mass or the relative velocity.
  btScalar effective_inverse_mass = 0, relative_velocity = 0;
  for (int side = 0; side < 2; ++side) {
    btMultiBody* body = side == 0 ? row.m_multiBodyA : row.m_multiBodyB;
    const btVector3& position =
        side == 0 ? point.getPositionWorldOnA() : point.getPositionWorldOnB();
    const btVector3 direction = side == 0 ? normal : -normal;
    btVector3 offset;
    if (body) {
      const int link = side == 0 ? row.m_linkA : row.m_linkB;
      offset = position - (link < 0 ? body->getBasePos()
                                    : body->getLink(link).m_cachedWorldTransform.getOrigin());
      const int dofs = body->getNumDofs() + 6;
      int& velocity = side == 0 ? row.m_deltaVelAindex : row.m_deltaVelBindex;
      velocity = body->getCompanionId();
      if (velocity < 0) {
        velocity = m_data.m_deltaVelocities.size();
        body->setCompanionId(velocity);
        m_data.m_deltaVelocities.resize(m_data.m_deltaVelocities.size() + dofs);
      }
      int& jacobian = side == 0 ? row.m_jacAindex : row.m_jacBindex;
      jacobian = m_data.m_jacobians.size();
      // contact_row writes every entry of both.
      m_data.m_jacobians.resizeNoInitialize(m_data.m_jacobians.size() + dofs);
      m_data.m_deltaVelocitiesUnitImpulse.resizeNoInitialize(
          m_data.m_deltaVelocitiesUnitImpulse.size() + dofs);
      btScalar* jac = &m_data.m_jacobians[jacobian];
      btScalar* unit = &m_data.m_deltaVelocitiesUnitImpulse[jacobian];
      mass_matrix(*body)->contact_row(link, position, direction, jac, unit);
      for (int i = 0; i < dofs; ++i) {
        effective_inverse_mass += jac[i] * unit[i];
        relative_velocity += body->getVelocityVector()[i] * jac[i];
      }
    } else {
      const btSolverBody& fixed =
          m_tmpSolverBodyPool[side == 0 ? row.m_solverBodyIdA : row.m_solverBodyIdB];
      offset = position - fixed.getWorldTransform().getOrigin();
      (side == 0 ? row.m_angularComponentA : row.m_angularComponentB).setValue(0, 0, 0);
    }
    if (side == 0) {
      row.m_relpos1CrossNormal = offset.cross(normal);
      row.m_contactNormal1 = normal;
    } else {
      row.m_relpos2CrossNormal = -offset.cross(normal);
      row.m_contactNormal2 = -normal;
    }
  }
  const btScalar denominator = effective_inverse_mass + cfm;
  row.m_jacDiagABInv = denominator > SIMD_EPSILON ? relaxation / denominator : btScalar(0);

  row.m_friction = point.m_combinedFriction;
  btScalar velocity_error = -relative_velocity, positional_error = 0;
  if (is_friction) {
    row.m_lowerLimit = -row.m_friction;
    row.m_upperLimit = row.m_friction;
  } else {
    const btScalar restitution =
        std::max(btScalar(0), restitutionCurve(relative_velocity, point.m_combinedRestitution,
                                               info.m_restitutionVelocityThreshold));
    velocity_error += restitution;
    const btScalar distance = point.getDistance() + info.m_linearSlop;
    if (distance > 0) {
      velocity_error -= distance / info.m_timeStep;
    } else {
      positional_error = -distance * erp / info.m_timeStep;
    }
    row.m_lowerLimit = 0;
    row.m_upperLimit = 1e10f;
  }
  row.m_rhs = positional_error * row.m_jacDiagABInv + velocity_error * row.m_jacDiagABInv;
  row.m_rhsPenetration = 0;
  row.m_cfm = cfm * row.m_jacDiagABInv;
  row.m_appliedImpulse = 0;
  row.m_appliedPushImpulse = 0;
}

}  // namespace wmr
