#include "sim/bullet/caster_mount.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <cmath>

namespace wmr {

CasterMountSpring caster_mount_spring(double load, double gravity) {
  const double stiffness = load / kCasterMountDeflection;
  return {stiffness, 2.0 * std::sqrt(stiffness * load / gravity)};
}

CasterMountConstraint::CasterMountConstraint(btMultiBody* body, int link,
                                             const CasterMountSpring& spring)
    : btMultiBodyJointMotor(body, link, /*desiredVelocity=*/0.0,
                            /*maxMotorImpulse=*/BT_LARGE_FLOAT),
      spring_(spring) {}

void CasterMountConstraint::createConstraintRows(btMultiBodyConstraintArray& rows,
                                                 btMultiBodyJacobianData& data,
                                                 const btContactSolverInfo& info) {
  if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
  if (m_numDofsFinalized != m_jacSizeBoth) return;
  const double dt = info.m_timeStep;
  const double k = spring_.stiffness;
  const double c = spring_.damping;
  const btVector3 zero(0, 0, 0);
  btMultiBodySolverConstraint& row = rows.expandNonInitializing();
  fillMultiBodyConstraint(row, data, jacobianA(0), jacobianB(0), zero, zero, zero, zero,
                          /*posError=*/0.0, info, -m_maxAppliedImpulse, m_maxAppliedImpulse);
  row.m_orgConstraint = this;
  row.m_orgDofIndex = 0;
  // J M^-1 J^T of the joint's own row (the row's second Jacobian is zero).
  const int dofs = m_bodyA->getNumDofs() + 6;
  double inverse_mass = 0.0;
  for (int i = 0; i < dofs; ++i) {
    inverse_mass += data.m_jacobians[row.m_jacAindex + i] *
                    data.m_deltaVelocitiesUnitImpulse[row.m_jacAindex + i];
  }
  // Bullet's row update is dP = rhs - cfm P - (J dv) jacDiagABInv; with these three it
  // converges to J v + gamma P = target.
  const double gamma = 1.0 / (dt * (c + k * dt));
  const double target = -k * m_bodyA->getJointPos(m_linkA) / (c + k * dt);
  const double denominator = inverse_mass + gamma;
  row.m_jacDiagABInv = 1.0 / denominator;
  row.m_rhs = (target - m_bodyA->getJointVel(m_linkA)) / denominator;
  row.m_rhsPenetration = 0.0;
  row.m_cfm = gamma / denominator;
}

}  // namespace wmr
