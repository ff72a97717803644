// Tests MultibodyMassMatrix, a floating-base multibody's mass matrix: a lone rigid body
// against its closed form, and a tree of revolute, prismatic and fixed joints against
// Bullet's articulated-body pass (btMultiBody::calcAccelerationDeltasMultiDof).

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

TEST(MultibodyMassMatrixTest, AFixedBaseIsNotCovered) {
  btMultiBody body(0, 1.0, btVector3(1, 1, 1), true, false);
  body.finalizeMultiDof();
  EXPECT_FALSE(MultibodyMassMatrix::covers(body));
}

}  // namespace
}  // namespace wmr
