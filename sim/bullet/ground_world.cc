#include "sim/bullet/ground_world.h"

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <LinearMath/btQuickprof.h>

#include <sstream>
#include <stdexcept>

namespace wmr {
namespace {

constexpr double kGravity = 9.81;  // [m/s^2]

/// The multibody world with one hook: ground contact friction set per point just
/// before the constraint solver reads it (solveConstraints runs after collision
/// detection in every internal step).
class PatchFrictionWorld final : public btMultiBodyDynamicsWorld {
 public:
  PatchFrictionWorld(btDispatcher* dispatcher, btBroadphaseInterface* broadphase,
                     btMultiBodyConstraintSolver* solver, btCollisionConfiguration* config,
                     const PhysicsConfig* physics)
      : btMultiBodyDynamicsWorld(dispatcher, broadphase, solver, config), physics_(physics) {}

  void set_ground(const btCollisionObject* ground) { ground_ = ground; }
  void set_world_from_sim(const btTransform& world_from_sim) { world_from_sim_ = world_from_sim; }

  void solveConstraints(btContactSolverInfo& solver_info) override {
    btDispatcher* dispatcher = getDispatcher();
    const int manifold_count = dispatcher->getNumManifolds();
    for (int m = 0; m < manifold_count; ++m) {
      btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
      const bool ground_is_a = manifold->getBody0() == ground_;
      const bool ground_is_b = manifold->getBody1() == ground_;
      if (!ground_is_a && !ground_is_b) continue;
      const btCollisionObject* other = ground_is_a ? manifold->getBody1() : manifold->getBody0();
      for (int p = 0; p < manifold->getNumContacts(); ++p) {
        btManifoldPoint& point = manifold->getContactPoint(p);
        const btVector3 on_ground = world_from_sim_ * (ground_is_a ? point.getPositionWorldOnA()
                                                                   : point.getPositionWorldOnB());
        point.m_combinedFriction =
            other->getFriction() * ground_friction_at(*physics_, on_ground.x(), on_ground.y());
      }
    }
    btMultiBodyDynamicsWorld::solveConstraints(solver_info);
  }

 private:
  const PhysicsConfig* physics_;
  const btCollisionObject* ground_{nullptr};
  btTransform world_from_sim_{btTransform::getIdentity()};
};

void validate(const PhysicsConfig& physics) {
  std::ostringstream message;
  if (!(physics.dt > 0.0)) {
    message << "physics.dt: must be > 0 (got " << physics.dt << ")";
  } else if (!(physics.ground_friction >= 0.0)) {
    message << "physics.ground_friction: must be >= 0 (got " << physics.ground_friction << ")";
  } else {
    for (std::size_t i = 0; i < physics.friction_patches.size(); ++i) {
      const FrictionPatch& patch = physics.friction_patches[i];
      if (!(patch.friction >= 0.0)) {
        message << "physics.friction_patches[" << i << "].friction: must be >= 0 (got "
                << patch.friction << ")";
        break;
      }
      if (!(patch.x_min <= patch.x_max) || !(patch.y_min <= patch.y_max)) {
        message << "physics.friction_patches[" << i << "]: empty rectangle (got x " << patch.x_min
                << ".." << patch.x_max << ", y " << patch.y_min << ".." << patch.y_max << ")";
        break;
      }
    }
  }
  if (!message.str().empty()) throw std::invalid_argument(message.str());
}

}  // namespace

double ground_friction_at(const PhysicsConfig& physics, double x, double y) {
  double friction = physics.ground_friction;
  for (const FrictionPatch& patch : physics.friction_patches) {
    if (x >= patch.x_min && x <= patch.x_max && y >= patch.y_min && y <= patch.y_max) {
      friction = patch.friction;
    }
  }
  return friction;
}

// Members in construction order; destroyed in reverse (the world before what it uses).
struct GroundWorld::Bullet {
  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  std::unique_ptr<PatchFrictionWorld> world;
  btStaticPlaneShape ground_shape{btVector3(0, 0, 1), 0};
  std::unique_ptr<btRigidBody> ground;
};

GroundWorld::GroundWorld(const PhysicsConfig& physics) : physics_(physics) {
  validate(physics_);
  // Bullet's built-in profiler times some 20 zones of every step (a clock read and a tree
  // walk each) for a report nothing here prints: its zones become no-ops, once per process.
  static const bool profiler_off = [] {
    btSetCustomEnterProfileZoneFunc([](const char*) {});
    btSetCustomLeaveProfileZoneFunc([] {});
    return true;
  }();
  static_cast<void>(profiler_off);
  bullet_ = std::make_unique<Bullet>();
  Bullet& b = *bullet_;
  b.world = std::make_unique<PatchFrictionWorld>(&b.dispatcher, &b.broadphase, &b.solver,
                                                 &b.collision_config, &physics_);
  b.world->setGravity(btVector3(0, 0, -kGravity));
  btContactSolverInfo& info = b.world->getSolverInfo();
  info.m_solverMode &= ~SOLVER_RANDMIZE_ORDER;
  info.m_restitution = 0;
  // Iterate the contact solver to convergence (residual 1e-10), at most 50 sweeps: with
  // Bullet's fixed 10 a 1 kg robot's wheels creep 0.3-0.9 % against the ground even at
  // 0.0008 N m of torque (its odometry drifted 6 cm on a 20 s circle; converged, 0.9 mm),
  // while a converged step usually takes fewer than 10 sweeps.
  info.m_numIterations = 50;
  info.m_leastSquaresResidualThreshold = 1e-10;
  b.world->getDispatchInfo().m_deterministicOverlappingPairs = true;

  btRigidBody::btRigidBodyConstructionInfo ground_info(0.0, nullptr, &b.ground_shape);
  ground_info.m_friction = 1.0;  // the patch map supplies the ground's coefficient
  ground_info.m_restitution = 0.0;
  ground_info.m_rollingFriction = 0.0;
  ground_info.m_spinningFriction = 0.0;
  b.ground = std::make_unique<btRigidBody>(ground_info);
  b.world->addRigidBody(b.ground.get());
  b.world->set_ground(b.ground.get());
}

GroundWorld::~GroundWorld() {
  if (bullet_ && bullet_->world && bullet_->ground) {
    bullet_->world->removeRigidBody(bullet_->ground.get());
  }
}

btMultiBodyDynamicsWorld& GroundWorld::world() { return *bullet_->world; }

void GroundWorld::set_world_from_sim(const btTransform& world_from_sim) {
  bullet_->world->set_world_from_sim(world_from_sim);
}

const btMultiBodyDynamicsWorld& GroundWorld::world() const { return *bullet_->world; }
const btCollisionObject& GroundWorld::ground() const { return *bullet_->ground; }

void GroundWorld::step() { bullet_->world->stepSimulation(physics_.dt, 0, physics_.dt); }

}  // namespace wmr
