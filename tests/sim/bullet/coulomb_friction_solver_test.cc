// Tests that contact friction obeys Coulomb's law in combined slip (CoulombFrictionSolver
// in GroundWorld): single-wheel probes at several headings, slip mixes and spin inertias,
// and no creep while sticking.

#include "sim/bullet/coulomb_friction_solver.h"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "sim/bullet/anisotropic_friction.h"
#include "sim/bullet/ground_world.h"
#include "tests/sim/bullet/physics_test_support.h"

namespace wmr {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180.0;

/// One rigid body (a multibody without links) resting on the ground of a GroundWorld.
class Probe {
 public:
  Probe(GroundWorld& world, std::unique_ptr<btCollisionShape> shape, double mass,
        const btVector3& inertia, const btTransform& pose)
      : world_(world), shape_(std::move(shape)) {
    body_ = std::make_unique<btMultiBody>(0, mass, inertia, false, false);
    body_->finalizeMultiDof();
    body_->setBaseWorldTransform(pose);
    body_->setLinearDamping(0.0);
    body_->setAngularDamping(0.0);
    body_->setCanSleep(false);
    collider_ = std::make_unique<btMultiBodyLinkCollider>(body_.get(), -1);
    collider_->setCollisionShape(shape_.get());
    collider_->setWorldTransform(pose);
    collider_->setFriction(1.0);  // mu = 1 x the ground's
    collider_->setRestitution(0.0);
    collider_->setActivationState(DISABLE_DEACTIVATION);
    body_->setBaseCollider(collider_.get());
    world_.world().addMultiBody(body_.get());
    world_.world().addCollisionObject(collider_.get(), btBroadphaseProxy::DefaultFilter,
                                      btBroadphaseProxy::AllFilter);
  }
  ~Probe() {
    world_.world().removeCollisionObject(collider_.get());
    world_.world().removeMultiBody(body_.get());
  }
  btMultiBody& body() { return *body_; }
  /// Gives the collider Gazebo's mu1 along its rolling direction, mu2 along `friction`'s
  /// axle (friction max(mu1, mu2) x the ground's).
  void set_anisotropic_friction(const AnisotropicFriction* friction) {
    collider_->setUserPointer(const_cast<AnisotropicFriction*>(friction));
  }

  /// The ground's total impulse on the body in the last step: normal and friction [N s].
  void contact_impulse(btVector3* normal, btVector3* friction) const {
    *normal = btVector3(0, 0, 0);
    *friction = btVector3(0, 0, 0);
    btDispatcher* dispatcher = world_.world().getDispatcher();
    for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
      const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
      const bool is_a = manifold->getBody0() == collider_.get();
      if (!is_a && manifold->getBody1() != collider_.get()) continue;
      const double sign = is_a ? 1.0 : -1.0;  // the normal points from B towards A
      for (int p = 0; p < manifold->getNumContacts(); ++p) {
        const btManifoldPoint& point = manifold->getContactPoint(p);
        *normal += sign * point.m_normalWorldOnB * point.m_appliedImpulse;
        *friction += sign * (point.m_lateralFrictionDir1 * point.m_appliedImpulseLateral1 +
                             point.m_lateralFrictionDir2 * point.m_appliedImpulseLateral2);
      }
    }
  }

 private:
  GroundWorld& world_;
  std::unique_ptr<btCollisionShape> shape_;
  std::unique_ptr<btMultiBody> body_;
  std::unique_ptr<btMultiBodyLinkCollider> collider_;
};

struct SlidingCase {
  double heading;       // [rad]
  double along;         // slip along the wheel's rolling direction [m/s]
  double across;        // slip along its axle [m/s]
  double spin_inertia;  // about the axle [kg m^2]
};

/// A sphere wheel of the paper robot's radius (0.085 m) carrying 17 kg (half the robot),
/// stiff about its other axes (2 kg m^2), spinning about its body y axis, turned to
/// `heading` and sliding at (along, across) in its own frame, not spinning. Returns the
/// angle [rad] between the friction impulse of one step and minus the end-of-step slip
/// velocity of the contact point, and |friction| / (mu |normal|).
void slide_once(const SlidingCase& c, double* angle, double* ratio) {
  constexpr double kRadius = 0.085, kMass = 17.0, kMu = 0.9;
  PhysicsConfig physics;
  physics.ground_friction = kMu;
  GroundWorld world(physics);
  const btQuaternion turn(btVector3(0, 0, 1), c.heading);
  Probe wheel(world, std::make_unique<btSphereShape>(kRadius), kMass,
              btVector3(2.0, c.spin_inertia, 2.0), btTransform(turn, btVector3(0, 0, kRadius)));
  for (int i = 0; i < 20; ++i) world.step();  // settle onto the contact
  const btMatrix3x3 basis(turn);
  wheel.body().setBaseVel(basis * btVector3(c.along, c.across, 0.0));
  wheel.body().setBaseOmega(btVector3(0, 0, 0));
  world.step();
  // Contact point 0.085 m below the centre: u = v + omega x (0, 0, -r), tangential part.
  const btVector3 slip =
      wheel.body().getBaseVel() + wheel.body().getBaseOmega().cross(btVector3(0, 0, -kRadius));
  const btVector3 tangential_slip(slip.x(), slip.y(), 0.0);
  btVector3 normal, friction;
  wheel.contact_impulse(&normal, &friction);
  *angle = friction.angle(-tangential_slip);
  *ratio = friction.length() / (kMu * normal.length());
}

// Coulomb's law: the friction of a sliding contact opposes its slip velocity (within
// 1 deg) with magnitude mu N (within 0.5 %), at any heading, slip mix and wheel inertia.
// The slip stays far from 0 over the step (mu g dt = 9 mm/s of a 0.3-0.7 m/s slip).
// Bullet's own two-row cone is off by up to 27 deg at J = 0.08 kg m^2 and 45 deg at 0.008
// (its rows along the world's x and y, each scaled by its own effective mass).
TEST(CoulombFrictionSolverTest, SlidingFrictionOpposesSlipAtEveryHeadingMixAndInertia) {
  double worst_angle = 0.0, worst_ratio = 0.0;
  for (const double heading : {0.0, 30.0, 45.0, 90.0, 137.0}) {
    for (const auto& [along, across] :
         {std::pair{0.5, 0.5}, {0.5, 0.0}, {0.0, 0.5}, {0.6, -0.2}, {-0.3, 0.4}}) {
      for (const double inertia : {0.008, 0.08, 1000.0}) {
        SCOPED_TRACE(testing::Message() << "heading " << heading << " deg, slip (" << along << ", "
                                        << across << ") m/s, J " << inertia);
        double angle = 0.0, ratio = 0.0;
        slide_once({heading * kDegree, along, across, inertia}, &angle, &ratio);
        EXPECT_LT(angle, 1.0 * kDegree);
        EXPECT_NEAR(ratio, 1.0, 0.005);
        worst_angle = std::max(worst_angle, angle);
        worst_ratio = std::max(worst_ratio, std::abs(ratio - 1.0));
      }
    }
  }
  RecordProperty("worst_angle_deg", std::to_string(worst_angle / kDegree));
  RecordProperty("worst_magnitude_error", std::to_string(worst_ratio));
}

// Gazebo's friction ellipse: a sphere wheel with mu1 = 0.9 along its rolling direction and
// mu2 = 0.4 x 0.9 = 0.36 along its axle (its body y), sliding as above. Maximum dissipation
// on |(lambda_1 / mu1, lambda_2 / mu2)| <= N puts the friction where the ellipse's normal
// is the end-of-step slip u: in the wheel's axes F_i = -N mu_i^2 u_i / |(mu1 u_1, mu2 u_2)|;
// along (u_2 = 0) that is -mu1 N, across (u_1 = 0) -mu2 N. Within 0.5 % of mu1 N, at every
// heading (the ellipse turns with the wheel, not with the world's axes).
TEST(CoulombFrictionSolverTest, AnAnisotropicWheelSlidesOnItsFrictionEllipse) {
  constexpr double kRadius = 0.085, kMass = 17.0, kMu = 0.9, kRatio = 0.4;
  const AnisotropicFriction gazebo{btVector3(0, 1, 0), 1.0, kRatio};
  for (const double heading : {0.0, 30.0, 137.0}) {
    for (const auto& [along, across] :
         {std::pair{0.5, 0.0}, {0.0, 0.5}, {0.5, 0.5}, {0.6, -0.2}, {-0.3, 0.4}}) {
      for (const double inertia : {0.08, 1000.0}) {
        SCOPED_TRACE(testing::Message() << "heading " << heading << " deg, slip (" << along << ", "
                                        << across << ") m/s, J " << inertia);
        PhysicsConfig physics;
        physics.ground_friction = kMu;
        GroundWorld world(physics);
        const btQuaternion turn(btVector3(0, 0, 1), heading * kDegree);
        Probe wheel(world, std::make_unique<btSphereShape>(kRadius), kMass,
                    btVector3(2.0, inertia, 2.0), btTransform(turn, btVector3(0, 0, kRadius)));
        wheel.set_anisotropic_friction(&gazebo);
        for (int i = 0; i < 20; ++i) world.step();
        const btMatrix3x3 basis(turn);
        wheel.body().setBaseVel(basis * btVector3(along, across, 0.0));
        wheel.body().setBaseOmega(btVector3(0, 0, 0));
        world.step();
        const btVector3 slip = wheel.body().getBaseVel() +
                               wheel.body().getBaseOmega().cross(btVector3(0, 0, -kRadius));
        btVector3 normal, friction;
        wheel.contact_impulse(&normal, &friction);
        // In the wheel's axes (its rolling direction x, its axle y).
        const btMatrix3x3 axes = wheel.body().getBaseWorldTransform().getBasis();
        const btVector3 u = axes.transpose() * slip, f = axes.transpose() * friction;
        const double mu1 = kMu, mu2 = kRatio * kMu, n = normal.length();
        const double scale = std::hypot(mu1 * u.x(), mu2 * u.y());
        EXPECT_NEAR(f.x(), -n * mu1 * mu1 * u.x() / scale, 0.005 * mu1 * n);
        EXPECT_NEAR(f.y(), -n * mu2 * mu2 * u.y() / scale, 0.005 * mu1 * n);
        EXPECT_NEAR(std::hypot(f.x() / mu1, f.y() / mu2), n, 0.005 * n);  // on the ellipse
      }
    }
  }
}

constexpr double kSlope = 20.0 * kDegree;  // [rad], rising along +x
constexpr double kBoxHalf = 0.1;           // [m]
constexpr double kBoxMass = 10.0;          // [kg]
// A solid cube's inertia about its centre: m (2 h)^2 / 6 [kg m^2].
constexpr double kBoxInertia = kBoxMass * 4.0 * kBoxHalf * kBoxHalf / 6.0;

/// The 20 deg slope of ground friction `mu`.
PhysicsConfig slope_ground(double mu) {
  PhysicsConfig physics;
  physics.ground_friction = mu;
  physics.terrain.type = TerrainConfig::Type::kSlope;
  physics.terrain.angle = kSlope;
  physics.terrain.uphill = 0.0;
  return physics;
}

/// The 10 kg box resting on the slope, its base parallel to the surface.
Probe box_on_slope(GroundWorld& world) {
  const btVector3 normal(-std::sin(kSlope), 0.0, std::cos(kSlope));
  return Probe(world, std::make_unique<btBoxShape>(btVector3(kBoxHalf, kBoxHalf, kBoxHalf)),
               kBoxMass, btVector3(kBoxInertia, kBoxInertia, kBoxInertia),
               btTransform(btQuaternion(btVector3(0, 1, 0), -kSlope), normal * kBoxHalf));
}

const btVector3 kDownhill(-std::cos(kSlope), 0.0, -std::sin(kSlope));

// Sticking: the box on the 20 deg slope with mu = 0.5 > tan 20 deg = 0.364 stays put. Any
// creep would show as a drift; over 2 s of 1 kHz steps it must move less than 1e-6 m.
TEST(CoulombFrictionSolverTest, ABoxBelowTheFrictionAngleDoesNotCreep) {
  GroundWorld world(slope_ground(0.5));
  Probe box = box_on_slope(world);
  for (int i = 0; i < 200; ++i) world.step();  // settle
  const btVector3 start = box.body().getBasePos();
  for (int i = 0; i < 2000; ++i) world.step();
  const btVector3 moved = box.body().getBasePos() - start;
  EXPECT_LT(std::abs(moved.dot(kDownhill)), 1e-6);
  EXPECT_LT(moved.length(), 1e-6);
}

// Above the friction angle the same box slides straight down at g (sin a - mu cos a):
// with mu = 0.2 on 20 deg, 9.81 (0.342 - 0.188) = 1.511 m/s^2, and no sideways drift.
// A box at rest on a slope carries the same impulses every step: started from the last
// step's (normal and friction rows alike), each solve's first sweep changes no velocity
// by more than the residual allows, so it stops after at most 2 sweeps; started from zero
// each solve took 15 sweeps to rebuild the four contacts' impulses.
TEST(CoulombFrictionSolverTest, AResolveAtRestStartsFromTheLastImpulses) {
  GroundWorld world(slope_ground(0.5));
  Probe box = box_on_slope(world);
  for (int i = 0; i < 200; ++i) world.step();  // settle
  const auto& solver =
      *static_cast<const btSequentialImpulseConstraintSolver*>(world.world().getConstraintSolver());
  int most = 0;
  for (int i = 0; i < 100; ++i) {
    world.step();
    most = std::max(most, solver.m_analyticsData.m_numIterationsUsed);
  }
  EXPECT_GE(most, 1);
  EXPECT_LE(most, 2);
}

TEST(CoulombFrictionSolverTest, ABoxAboveTheFrictionAngleSlidesAtTheCoulombRate) {
  GroundWorld world(slope_ground(0.2));
  Probe box = box_on_slope(world);
  for (int i = 0; i < 100; ++i) world.step();
  const btVector3 v0 = box.body().getBaseVel();
  for (int i = 0; i < 1000; ++i) world.step();
  const btVector3 v1 = box.body().getBaseVel();
  const double expected = physics_test::kGravity * (std::sin(kSlope) - 0.2 * std::cos(kSlope));
  EXPECT_NEAR((v1 - v0).dot(kDownhill), expected, 0.005 * expected);  // over 1 s
  // Sideways: only the Gauss-Seidel order of the four corner contacts breaks the symmetry,
  // within the solver's residual (1e-5 m/s a sweep); measured 2e-5 m/s after 1 s.
  EXPECT_LT(std::abs(v1.y()), 1e-4);
}

// On level ground a box thrown at 1 m/s decelerates at mu g = 4.905 m/s^2 (mu = 0.5) along
// its own direction, which barely turns (30 deg, box turned 17 deg: off its axes), stops
// after v0 / (mu g) = 0.204 s, and then stays put.
TEST(CoulombFrictionSolverTest, AThrownBoxStopsAtTheCoulombRateAndStays) {
  PhysicsConfig physics;
  physics.ground_friction = 0.5;
  GroundWorld world(physics);
  Probe box(
      world, std::make_unique<btBoxShape>(btVector3(kBoxHalf, kBoxHalf, kBoxHalf)), kBoxMass,
      btVector3(kBoxInertia, kBoxInertia, kBoxInertia),
      btTransform(btQuaternion(btVector3(0, 0, 1), 17.0 * kDegree), btVector3(0, 0, kBoxHalf)));
  for (int i = 0; i < 100; ++i) world.step();
  const btVector3 direction(std::cos(30.0 * kDegree), std::sin(30.0 * kDegree), 0.0);
  box.body().setBaseVel(direction);
  for (int i = 0; i < 100; ++i) world.step();  // 0.1 s
  const btVector3 v = box.body().getBaseVel();
  const double deceleration = 0.5 * physics_test::kGravity;
  EXPECT_NEAR(v.length(), 1.0 - 0.1 * deceleration, 0.005 * 0.1 * deceleration);
  // Pure translation gets no yaw moment from Coulomb friction (the centre of pressure
  // moves along the slip); the four corners' loads carry the solver's residual, which
  // turned the path by 0.21 deg in 0.1 s when measured.
  EXPECT_LT(v.angle(direction), 0.5 * kDegree);
  for (int i = 0; i < 150; ++i) world.step();  // past the stop at 0.204 s
  const btVector3 stopped = box.body().getBasePos();
  for (int i = 0; i < 1000; ++i) world.step();
  EXPECT_LT((box.body().getBasePos() - stopped).length(), 1e-6);
  EXPECT_LT(box.body().getBaseVel().length(), 1e-6);
}

}  // namespace
}  // namespace wmr
