#include "sim/bullet/ground_world.h"

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btHeightfieldTerrainShape.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <LinearMath/btQuickprof.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "sim/bullet/coulomb_friction_solver.h"
#include "sim/bullet/robot_ground_collision.h"

namespace wmr {
namespace {

constexpr double kGravity = 9.81;          // [m/s^2]
constexpr double kMaxSlope = 1.2;          // [rad]: ~69 degrees, beyond any wheeled robot's grip
constexpr double kPlaneBelowField = 1e-3;  // [m]: so the plane never touches the field itself

/// A static body of the ground: the plane or slope, the heightfield, or every obstacle
/// together (one compound: the turning frame then moves one body a step, not one per box,
/// and contact queries go through the compound's tree of boxes).
struct GroundBody {
  std::unique_ptr<btCollisionShape> shape;
  std::unique_ptr<btRigidBody> body;
  btTransform world_pose{btTransform::getIdentity()};  // where it lies in the world
  bool turns_with_frame{true};  // false for the level plane z = 0, the same in any turned frame
  std::vector<std::unique_ptr<btCollisionShape>> children;  // a compound's boxes
  std::vector<std::optional<double>> child_friction;  // per box: its own; unset: the patch map's
};

/// A ground body of one shape (the terrain's), whose friction is the patch map's.
GroundBody terrain_body(std::unique_ptr<btCollisionShape> shape, const btTransform& world_pose,
                        bool turns_with_frame) {
  GroundBody g;
  g.shape = std::move(shape);
  g.world_pose = world_pose;
  g.turns_with_frame = turns_with_frame;
  return g;
}

/// The multibody world with three hooks:
/// - ground contact friction set per point just before the constraint solver reads it
///   (solveConstraints runs after collision detection in every internal step);
/// - collision detection of the robot against the ground without the generic pipeline
///   (RobotGroundCollision), whenever the world is one robot on a static ground;
/// - then no prediction of the multibody's motion before collision detection: Bullet
///   predicts only the colliders' interpolation poses, which only continuous collision
///   detection reads (off here) and nothing of this project reads.
class PatchFrictionWorld final : public btMultiBodyDynamicsWorld {
 public:
  PatchFrictionWorld(btDispatcher* dispatcher, btBroadphaseInterface* broadphase,
                     btMultiBodyConstraintSolver* solver, btCollisionConfiguration* config,
                     const PhysicsConfig* physics)
      : btMultiBodyDynamicsWorld(dispatcher, broadphase, solver, config), physics_(physics) {}

  void performDiscreteCollisionDetection() override {
    if (direct()) {
      robot_ground_.detect(*this);
    } else {
      robot_ground_.clear();
      btMultiBodyDynamicsWorld::performDiscreteCollisionDetection();
    }
  }

  void predictUnconstraintMotion(btScalar time_step) override {
    if (direct()) {
      btDiscreteDynamicsWorld::predictUnconstraintMotion(time_step);  // rigid bodies: none move
    } else {
      btMultiBodyDynamicsWorld::predictUnconstraintMotion(time_step);
    }
  }

  void set_ground(const std::vector<GroundBody>* ground) { ground_ = ground; }
  void set_world_from_sim(const btTransform& world_from_sim) { world_from_sim_ = world_from_sim; }

  void solveConstraints(btContactSolverInfo& solver_info) override {
    btDispatcher* dispatcher = getDispatcher();
    const int manifold_count = dispatcher->getNumManifolds();
    for (int m = 0; m < manifold_count; ++m) {
      btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
      const GroundBody* ground_a = ground_body(manifold->getBody0());
      const GroundBody* ground_b = ground_body(manifold->getBody1());
      if ((ground_a == nullptr) == (ground_b == nullptr)) continue;  // not robot-versus-ground
      const bool ground_is_a = ground_a != nullptr;
      const GroundBody& ground = ground_is_a ? *ground_a : *ground_b;
      const btCollisionObject* other = ground_is_a ? manifold->getBody1() : manifold->getBody0();
      for (int p = 0; p < manifold->getNumContacts(); ++p) {
        btManifoldPoint& point = manifold->getContactPoint(p);
        const btVector3 on_ground = world_from_sim_ * (ground_is_a ? point.getPositionWorldOnA()
                                                                   : point.getPositionWorldOnB());
        // A compound's point names the child it touched (Bullet's shape identifiers).
        const int child = ground_is_a ? point.m_index0 : point.m_index1;
        const std::optional<double> own =
            child >= 0 && static_cast<std::size_t>(child) < ground.child_friction.size()
                ? ground.child_friction[static_cast<std::size_t>(child)]
                : std::nullopt;
        point.m_combinedFriction =
            other->getFriction() *
            own.value_or(ground_friction_at(*physics_, on_ground.x(), on_ground.y()));
      }
    }
    btMultiBodyDynamicsWorld::solveConstraints(solver_info);
  }

 private:
  bool direct() const {
    return physics_->collision == CollisionDetection::kDirect &&
           RobotGroundCollision::covers(*this);
  }

  const GroundBody* ground_body(const btCollisionObject* object) const {
    for (const GroundBody& ground : *ground_) {
      if (ground.body.get() == object) return &ground;
    }
    return nullptr;
  }

  const PhysicsConfig* physics_;
  RobotGroundCollision robot_ground_;  // frees its manifolds while the dispatcher exists
  const std::vector<GroundBody>* ground_{nullptr};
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
  const TerrainConfig& terrain = physics.terrain;
  if (message.str().empty() && terrain.type == TerrainConfig::Type::kSlope &&
      !(terrain.angle >= 0.0 && terrain.angle <= kMaxSlope)) {
    message << "terrain.angle: must be in [0, " << kMaxSlope << "] (got " << terrain.angle << ")";
  }
  if (message.str().empty() && terrain.type == TerrainConfig::Type::kHeightfield &&
      (!terrain.grid || terrain.grid->columns < 2 || terrain.grid->rows < 2 ||
       terrain.grid->height.size() != terrain.grid->columns * terrain.grid->rows ||
       !(terrain.size[0] > 0.0) || !(terrain.size[1] > 0.0))) {
    message << "terrain: a heightfield needs at least 2 x 2 heights and a size > 0";
  }
  for (std::size_t i = 0; message.str().empty() && i < physics.obstacles.size(); ++i) {
    const ObstacleConfig& box = physics.obstacles[i];
    if (!(box.size[0] > 0.0 && box.size[1] > 0.0 && box.size[2] > 0.0)) {
      message << "obstacles[" << i << "].size: every edge must be > 0";
    } else if (box.friction && !(*box.friction >= 0.0)) {
      message << "obstacles[" << i << "].friction: must be >= 0 (got " << *box.friction << ")";
    }
  }
  if (!message.str().empty()) throw std::invalid_argument(message.str());
}

btTransform from_rpy(const std::array<double, 3>& rpy, const std::array<double, 3>& position) {
  btQuaternion rotation;
  rotation.setEulerZYX(rpy[2], rpy[1], rpy[0]);  // URDF: R = Rz(yaw) Ry(pitch) Rx(roll)
  return btTransform(rotation, btVector3(position[0], position[1], position[2]));
}

/// The ground's bodies: the terrain, then every obstacle in one compound (boxes in the order
/// given).
std::vector<GroundBody> make_ground(const PhysicsConfig& physics, std::vector<double>* heights) {
  std::vector<GroundBody> ground;
  const TerrainConfig& terrain = physics.terrain;
  switch (terrain.type) {
    case TerrainConfig::Type::kFlat:
      ground.push_back(terrain_body(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0),
                                    btTransform::getIdentity(), false));
      break;
    case TerrainConfig::Type::kSlope: {
      // The plane z = 0 tilted about the horizontal axis across the uphill heading.
      const btVector3 across(-std::sin(terrain.uphill), std::cos(terrain.uphill), 0.0);
      ground.push_back(terrain_body(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0),
                                    btTransform(btQuaternion(across, -terrain.angle)), true));
      break;
    }
    case TerrainConfig::Type::kHeightfield: {
      const HeightGrid& grid = *terrain.grid;
      heights->assign(grid.height.begin(), grid.height.end());
      const auto [low, high] = std::minmax_element(heights->begin(), heights->end());
      const double min_height = *low, max_height = std::max(*high, *low + 1e-6);
      auto shape = std::make_unique<btHeightfieldTerrainShape>(
          static_cast<int>(grid.columns), static_cast<int>(grid.rows), heights->data(), min_height,
          max_height, 2, false);
      shape->setLocalScaling(btVector3(terrain.size[0] / static_cast<double>(grid.columns - 1),
                                       terrain.size[1] / static_cast<double>(grid.rows - 1), 1.0));
      // Bullet centres the shape on its bounding box: the middle of the height range.
      const btVector3 centre(terrain.centre[0], terrain.centre[1], 0.5 * (min_height + max_height));
      ground.push_back(
          terrain_body(std::move(shape), btTransform(btQuaternion::getIdentity(), centre), true));
      // Beyond the heightfield's edges the ground goes on as a plane just below its zero.
      ground.push_back(
          terrain_body(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0),
                       btTransform(btQuaternion::getIdentity(),
                                   btVector3(0, 0, std::min(0.0, min_height) - kPlaneBelowField)),
                       false));
      break;
    }
  }
  if (!physics.obstacles.empty()) {
    GroundBody boxes;
    auto compound =
        std::make_unique<btCompoundShape>(true, static_cast<int>(physics.obstacles.size()));
    for (const ObstacleConfig& box : physics.obstacles) {
      boxes.children.push_back(
          std::make_unique<btBoxShape>(btVector3(box.size[0], box.size[1], box.size[2]) * 0.5));
      compound->addChildShape(from_rpy(box.rpy, box.position), boxes.children.back().get());
      boxes.child_friction.push_back(box.friction);
    }
    boxes.shape = std::move(compound);
    ground.push_back(std::move(boxes));
  }
  for (GroundBody& g : ground) {
    btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, g.shape.get());
    info.m_friction = 1.0;  // the patch map (or the body's own friction) supplies the ground's
    info.m_restitution = 0.0;
    info.m_rollingFriction = 0.0;
    info.m_spinningFriction = 0.0;
    info.m_startWorldTransform = g.world_pose;
    g.body = std::make_unique<btRigidBody>(info);
  }
  return ground;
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

namespace {

/// Pools sized for one robot on a few ground bodies. Bullet's default of 4096 manifolds and
/// 4096 collision algorithms is several MB cleared at every start (3 % of a 60 s run);
/// past a pool's end Bullet allocates from the heap, with the same results.
btDefaultCollisionConstructionInfo small_pools() {
  btDefaultCollisionConstructionInfo info;
  info.m_defaultMaxPersistentManifoldPoolSize = 64;
  info.m_defaultMaxCollisionAlgorithmPoolSize = 64;
  return info;
}

}  // namespace

// Members in construction order; destroyed in reverse (the world before what it uses).
struct GroundWorld::Bullet {
  btDefaultCollisionConfiguration collision_config{small_pools()};
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  CoulombFrictionSolver solver;
  std::vector<double> heights;  // the heightfield's samples, which Bullet reads in place
  std::vector<GroundBody> ground;
  std::unique_ptr<PatchFrictionWorld> world;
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
  b.ground = make_ground(physics_, &b.heights);
  b.world = std::make_unique<PatchFrictionWorld>(&b.dispatcher, &b.broadphase, &b.solver,
                                                 &b.collision_config, &physics_);
  b.world->setGravity(btVector3(0, 0, -kGravity));
  btContactSolverInfo& info = b.world->getSolverInfo();
  info.m_solverMode &= ~SOLVER_RANDMIZE_ORDER;
  info.m_restitution = 0;
  // Iterate the contact solver to convergence (residual 1e-10), at most 50 sweeps: with
  // Bullet's fixed 10 a 1 kg robot's wheels creep 0.3-0.9 % against the ground even at
  // 0.0008 N m of torque (its odometry drifted 6 cm on a 20 s circle; converged, 0.9 mm),
  // while a converged step started from the previous step's impulses takes about 2 sweeps
  // (CoulombFrictionSolver's warm start).
  info.m_numIterations = 50;
  info.m_leastSquaresResidualThreshold = 1e-10;
  b.world->getDispatchInfo().m_deterministicOverlappingPairs = true;

  for (GroundBody& g : b.ground) b.world->addRigidBody(g.body.get());
  b.world->set_ground(&b.ground);
}

GroundWorld::~GroundWorld() {
  if (bullet_ && bullet_->world) {
    for (GroundBody& g : bullet_->ground) bullet_->world->removeRigidBody(g.body.get());
  }
}

btMultiBodyDynamicsWorld& GroundWorld::world() { return *bullet_->world; }

void GroundWorld::set_world_from_sim(const btTransform& world_from_sim) {
  bullet_->world->set_world_from_sim(world_from_sim);
  const btTransform sim_from_world = world_from_sim.inverse();
  for (GroundBody& g : bullet_->ground) {
    if (!g.turns_with_frame) continue;
    g.body->setWorldTransform(sim_from_world * g.world_pose);
    bullet_->world->updateSingleAabb(g.body.get());
  }
}

const btMultiBodyDynamicsWorld& GroundWorld::world() const { return *bullet_->world; }
const btCollisionObject& GroundWorld::ground() const { return *bullet_->ground.front().body; }

void GroundWorld::step() { bullet_->world->stepSimulation(physics_.dt, 0, physics_.dt); }

}  // namespace wmr
