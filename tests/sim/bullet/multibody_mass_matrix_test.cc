// Tests MultibodyMassMatrix, a floating-base multibody's mass matrix: a lone rigid body
// against its closed form, and a tree of revolute, prismatic and fixed joints against
// Bullet's articulated-body pass (btMultiBody::calcAccelerationDeltasMultiDof) and, for
// contact rows, its contact Jacobian (btMultiBody::fillContactJacobianMultiDof).

#include "sim/bullet/multibody_mass_matrix.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

namespace wmr {
namespace {

// A free rigid body, turned: M = diag(R I R^T, m I), so M^-1 of a wrench (tau, f) is
// ((R I R^T)^-1 tau, f / m).
TEST(MultibodyMassMatrixTest, ALoneBodyIsItsInertiaAndMass) {
  btMultiBody body(0, 4.0, btVector3(0.2, 0.3, 0.5), false, false);
  body.finalizeMultiDof();
  const btQuaternion turn(btVector3(1, 2, 3).normalized(), 0.7);
  body.setBaseWorldTransform(btTransform(turn, btVector3(1, -2, 0.3)));
  ASSERT_TRUE(MultibodyMassMatrix::covers(body));
  MultibodyMassMatrix mass;
  ASSERT_TRUE(mass.update(body));
  const double force[6] = {0.3, -0.2, 0.5, 1.0, 2.0, -4.0};
  double out[6];
  mass.solve(force, out);
  const btMatrix3x3 r(turn);
  const btMatrix3x3 inverse_inertia =
      r * btMatrix3x3(1 / 0.2, 0, 0, 0, 1 / 0.3, 0, 0, 0, 1 / 0.5) * r.transpose();
  const btVector3 angular = inverse_inertia * btVector3(force[0], force[1], force[2]);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(out[i], angular[i], 1e-13);
    EXPECT_NEAR(out[3 + i], force[3 + i] / 4.0, 1e-15);
  }
}

// A wheeled robot's tree, off its rest pose and turned, moving, with Bullet's forward
// dynamics run: two wheels (revolute, links 0 and 1), a swivel (2) with its caster wheel
// (3, revolute under revolute), a lift (4, prismatic) and a bumper (5, fixed to the lift).
struct Tree {
  Tree() : body(6, 12.0, btVector3(0.3, 0.5, 0.6), false, false) {
    const btQuaternion none = btQuaternion::getIdentity();
    body.setupRevolute(0, 0.8, btVector3(0.004, 0.007, 0.004), -1, none, btVector3(0, 1, 0),
                       btVector3(0.05, 0.2, -0.05), btVector3(0, 0.01, 0));
    body.setupRevolute(1, 0.8, btVector3(0.004, 0.007, 0.004), -1, none, btVector3(0, 1, 0),
                       btVector3(0.05, -0.2, -0.05), btVector3(0, -0.01, 0));
    body.setupRevolute(2, 0.3, btVector3(0.001, 0.001, 0.002), -1, none, btVector3(0, 0, 1),
                       btVector3(-0.25, 0, -0.05), btVector3(-0.03, 0, -0.04));
    body.setupRevolute(3, 0.2, btVector3(0.0005, 0.0009, 0.0005), 2,
                       btQuaternion(btVector3(0, 0, 1), 0.3), btVector3(0, 1, 0),
                       btVector3(-0.02, 0, -0.05), btVector3(0, 0, 0));
    body.setupPrismatic(4, 1.5, btVector3(0.01, 0.02, 0.02), -1, none, btVector3(0, 0, 1),
                        btVector3(0, 0, 0.1), btVector3(0.02, 0, 0.05), false);
    body.setupFixed(5, 0.5, btVector3(0.003, 0.001, 0.003), 4,
                    btQuaternion(btVector3(1, 0, 0), 0.4), btVector3(0.2, 0, 0),
                    btVector3(0.05, 0, 0));
    body.finalizeMultiDof();
    body.setBaseWorldTransform(
        btTransform(btQuaternion(btVector3(0.1, 0.2, 1).normalized(), 2.1), btVector3(3, 1, 0.1)));
    const double positions[5] = {0.4, -1.3, 0.9, 2.2, 0.03};
    for (int i = 0; i < 5; ++i) body.setJointPos(i, positions[i]);
    body.setBaseVel(btVector3(0.5, -0.1, 0));
    body.setBaseOmega(btVector3(0, 0, 0.4));
    body.computeAccelerationsArticulatedBodyAlgorithmMultiDof(0.001, scratch_r, scratch_v,
                                                              scratch_m, false, false, false);
  }
  btMultiBody body;
  btAlignedObjectArray<btScalar> scratch_r;
  btAlignedObjectArray<btVector3> scratch_v;
  btAlignedObjectArray<btMatrix3x3> scratch_m;
};

// The largest |a_i - b_i| and the largest |b_i|.
std::pair<double, double> difference(const std::vector<double>& a, const std::vector<double>& b) {
  double largest = 0.0, worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    largest = std::max(largest, std::abs(b[i]));
    worst = std::max(worst, std::abs(a[i] - b[i]));
  }
  return {worst, largest};
}

// M^-1 of random generalised forces matches Bullet's pass to round-off (its articulated
// inertias: the same matrix by another factorisation).
TEST(MultibodyMassMatrixTest, ATreeMatchesBulletsArticulatedBodyPass) {
  Tree tree;
  btMultiBody& body = tree.body;
  ASSERT_TRUE(MultibodyMassMatrix::covers(body));
  MultibodyMassMatrix mass;
  ASSERT_TRUE(mass.update(body));
  ASSERT_EQ(mass.size(), 11);
  for (int r = 0; r < 11; ++r) {
    for (int c = 0; c < r; ++c) EXPECT_EQ(mass.entry(r, c), mass.entry(c, r));
  }

  std::mt19937_64 random(20261221);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> force(11), ours(11), bullets(11);
    for (double& f : force) f = unit(random);
    mass.solve(force.data(), ours.data());
    body.calcAccelerationDeltasMultiDof(force.data(), bullets.data(), tree.scratch_r,
                                        tree.scratch_v);
    const auto [worst, largest] = difference(ours, bullets);
    EXPECT_LT(worst, 1e-14 * largest) << "trial " << trial;  // measured 1.1e-15
  }
}

// The worst differences, relative to each row's largest entry, of contact rows on each
// link and on the base of `body` (Bullet's forward dynamics run), at random points about
// the link's centre of mass along random directions, from Bullet's: J against
// fillContactJacobianMultiDof, M^-1 J^T against the articulated-body pass of that J. The
// columns that do not move the link must be exactly zero, as in Bullet's row.
std::pair<double, double> contact_row_differences(btMultiBody& body,
                                                  btAlignedObjectArray<btScalar>& scratch_r,
                                                  btAlignedObjectArray<btVector3>& scratch_v,
                                                  btAlignedObjectArray<btMatrix3x3>& scratch_m) {
  MultibodyMassMatrix mass;
  EXPECT_TRUE(MultibodyMassMatrix::covers(body));
  EXPECT_TRUE(mass.update(body));
  const auto n = static_cast<std::size_t>(mass.size());
  std::mt19937_64 random(20261222);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double worst_jacobian = 0.0, worst_unit = 0.0;
  for (int link = -1; link < body.getNumLinks(); ++link) {
    const btVector3 centre =
        link < 0 ? body.getBasePos() : body.getLink(link).m_cachedWorldTransform.getOrigin();
    for (int trial = 0; trial < 10; ++trial) {
      const btVector3 point = centre + 0.3 * btVector3(unit(random), unit(random), unit(random));
      const btVector3 direction = btVector3(unit(random), unit(random), unit(random)).normalized();
      std::vector<double> jacobian(n), ours(n), bullets_jacobian(n), bullets(n);
      mass.contact_row(link, point, direction, jacobian.data(), ours.data());
      body.fillContactJacobianMultiDof(link, point, direction, bullets_jacobian.data(), scratch_r,
                                       scratch_v, scratch_m);
      body.calcAccelerationDeltasMultiDof(bullets_jacobian.data(), bullets.data(), scratch_r,
                                          scratch_v);
      const auto [jacobian_error, jacobian_size] = difference(jacobian, bullets_jacobian);
      const auto [unit_error, unit_size] = difference(ours, bullets);
      worst_jacobian = std::max(worst_jacobian, jacobian_error / jacobian_size);
      worst_unit = std::max(worst_unit, unit_error / unit_size);
      for (std::size_t i = 0; i < n; ++i) {
        if (bullets_jacobian[i] == 0.0) {
          EXPECT_EQ(jacobian[i], 0.0) << "link " << link << ", column " << i;
        }
      }
    }
  }
  return {worst_jacobian, worst_unit};
}

TEST(MultibodyMassMatrixTest, ContactRowsMatchBulletsJacobianAndPass) {
  Tree tree;
  const auto [jacobian, unit] =
      contact_row_differences(tree.body, tree.scratch_r, tree.scratch_v, tree.scratch_m);
  EXPECT_LT(jacobian, 4e-15);  // measured 3.8e-16
  EXPECT_LT(unit, 3e-14);      // measured 3.1e-15
}

// A planar joint (its rotation's motion has no linear part at the link's centre, which
// Bullet's contact Jacobian relies on) and a spherical joint under it, moved off rest.
TEST(MultibodyMassMatrixTest, ContactRowsOfPlanarAndSphericalJointsMatchBullets) {
  btMultiBody body(2, 5.0, btVector3(0.2, 0.3, 0.4), false, false);
  body.setupPlanar(0, 0.7, btVector3(0.01, 0.02, 0.03), -1, btQuaternion(btVector3(1, 0, 0), 0.2),
                   btVector3(0, 0, 1), btVector3(0.1, 0.05, -0.1));
  body.setupSpherical(1, 0.4, btVector3(0.004, 0.005, 0.006), 0, btQuaternion::getIdentity(),
                      btVector3(0.05, 0, 0), btVector3(0.02, 0.03, -0.04));
  body.finalizeMultiDof();
  body.setBaseWorldTransform(
      btTransform(btQuaternion(btVector3(0.3, -0.2, 1).normalized(), 0.8), btVector3(1, 2, 0.3)));
  const double planar[3] = {0.7, 0.05, -0.02};
  const double spherical[4] = {0.1, -0.2, 0.3, 0.927};  // x, y, z, w
  body.setJointPosMultiDof(0, planar);
  const btQuaternion turn(spherical[0], spherical[1], spherical[2], spherical[3]);
  const double normalised[4] = {turn.normalized().x(), turn.normalized().y(), turn.normalized().z(),
                                turn.normalized().w()};
  body.setJointPosMultiDof(1, normalised);
  btAlignedObjectArray<btScalar> scratch_r;
  btAlignedObjectArray<btVector3> scratch_v;
  btAlignedObjectArray<btMatrix3x3> scratch_m;
  body.computeAccelerationsArticulatedBodyAlgorithmMultiDof(0.001, scratch_r, scratch_v, scratch_m,
                                                            false, false, false);
  const auto [jacobian, unit] = contact_row_differences(body, scratch_r, scratch_v, scratch_m);
  EXPECT_LT(jacobian, 6e-15);  // measured 6.2e-16
  EXPECT_LT(unit, 3e-14);      // measured 1.6e-15
}

TEST(MultibodyMassMatrixTest, AFixedBaseIsNotCovered) {
  btMultiBody body(0, 1.0, btVector3(1, 1, 1), true, false);
  body.finalizeMultiDof();
  EXPECT_FALSE(MultibodyMassMatrix::covers(body));
}

}  // namespace
}  // namespace wmr
