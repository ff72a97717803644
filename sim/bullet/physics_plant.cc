#include "sim/bullet/physics_plant.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "controller/angle.h"
#include "sim/drive/wheel_speed_driver.h"
#include "sim/io/input_error.h"
#include "sim/run/disturbance_schedule.h"
#include "sim/world/terrain_surface.h"

namespace wmr {
namespace {

// Below this speed [m/s] the slip ratio's denominator stops shrinking, so a robot at
// rest reports ~0 rather than the ratio of two round-off residues.
constexpr double kSlipSpeedFloor = 1e-3;

enum class Actuation { kWheelSpeed, kVoltage, kTorque };

}  // namespace

namespace {

WheelSpeedDriver make_driver(const MotorConfig& motors, double dt, long* steps) {
  if (!(motors.driver_rate > 0.0)) {
    throw InputError("motors.driver_rate: must be > 0 (got " + std::to_string(motors.driver_rate) +
                     ")");
  }
  *steps = std::max(1L, std::lround(1.0 / (motors.driver_rate * dt)));
  try {
    // Feed-forward of the motor's back-EMF at the wheel (WheelSpeedDriver header).
    return WheelSpeedDriver(motors.driver_kp, motors.driver_ki, motors.supply_voltage,
                            static_cast<double>(*steps) * dt,
                            motors.back_emf_constant * motors.gear_ratio);
  } catch (const std::invalid_argument& error) {
    throw InputError(error.what());
  }
}

DcMotor make_motor(const MotorConfig& motors) {
  try {
    return DcMotor(motors);
  } catch (const std::invalid_argument& error) {
    throw InputError(error.what());
  }
}

// Settling before t = 0 (wheels held, no torque): done when the base moves slower than
// these for kSettleQuietSteps steps in a row, or after kMaxSettleTime.
constexpr double kSettleSpeed = 1e-4;   // [m/s]
constexpr double kSettleRate = 1e-3;    // [rad/s]
constexpr long kSettleQuietSteps = 20;  // [-]
constexpr double kMaxSettleTime = 1.0;  // [s]
// On a heightfield the robot starts this far above the highest terrain under it [m].
constexpr double kHeightfieldClearance = 2e-3;

/// The Bullet body (-1: the base) that holds URDF link `name`: fixed joints are merged
/// into their parent's body. Throws InputError for a link the robot does not have.
int body_of_link(const RobotModel& robot, const UrdfMultibody& built, const std::string& name) {
  urdf::LinkConstSharedPtr link = robot.urdf->getLink(name);
  if (!link) {
    throw InputError("disturbances: link " + name + " is not in " + robot.source.string());
  }
  for (;;) {
    const urdf::JointConstSharedPtr joint = link->parent_joint;
    if (!joint) return -1;
    if (const std::optional<int> body = built.link_of_joint(joint->name)) return *body;
    link = robot.urdf->getLink(joint->parent_link_name);
  }
}

}  // namespace

/// One driven wheel: its joint, motor and driver.
struct DrivenWheel {
  DriveWheelLink link;
  DcMotor motor;
  WheelSpeedDriver driver;
  double inertia{0.0};         // of the wheel body about its axle [kg m^2]
  double torque_bound{0.0};    // N k_t I_max + tau_c: no motor torque is larger [N m]
  double viscous{0.0};         // viscous friction at the wheel [N m s/rad]
  double applied_torque{0.0};  // this step, forward positive [N m]
};

struct PhysicsPlant::Impl {
  Impl(const PhysicsPlantConfig& config, const MultibodyBuildOptions& options);

  void apply_actuation();
  void update_state();
  btTransform root_pose_for(const Pose2& axle_pose) const;
  void settle(const Pose2& pose);
  void align_with_heading();
  btTransform axle_frame_on_terrain(const Pose2& pose) const;
  void apply_disturbances();
  void set_initial_velocity(const BodyVelocity& velocity);
  double forward_speed(const DrivenWheel& wheel) const;
  /// The motor's torque on `wheel` this step at wheel speed `speed` (the driver updated
  /// first when due, its integral on the `sampled` speed), advancing its motor and driver;
  /// *slope = d torque / d speed.
  double drive_torque(DrivenWheel& wheel, double speed, double sampled, bool driver_update,
                      double* slope) const;

  // Declared before `robot`: the world outlives the bodies in it.
  GroundWorld world;
  double wheel_radius;                // nominal [m]
  std::array<double, 2> true_radius;  // left, right as simulated (uncertainty) [m]
  btVector3 axle_centre;              // in the root link frame [m]
  std::unique_ptr<UrdfMultibody> robot;
  std::vector<DrivenWheel> wheels;
  DisturbanceSchedule disturbances;
  std::vector<int> disturbed_bodies;  // per disturbance: its Bullet body (-1: the base)
  long driver_steps{1};               // physics steps per driver update
  long step_count{0};
  Actuation actuation{Actuation::kWheelSpeed};
  WheelSpeeds setpoints;      // [rad/s]
  double voltage_cmd_l{0.0};  // [V]
  double voltage_cmd_r{0.0};
  double torque_cmd_l{0.0};  // [N m] per wheel
  double torque_cmd_r{0.0};
  double previous_yaw{0.0};  // wrapped [rad]
  // The base link and the base's centre of mass in the world as the last step began: the
  // configuration whose contact Jacobians the solver used (see update_state).
  std::optional<btTransform> step_start_base_link;
  btVector3 step_start_com{0, 0, 0};
  // The world pose of the simulation's frame, which turns with the robot (see
  // align_with_heading); everything reported is mapped through it.
  btTransform world_from_sim{btTransform::getIdentity()};
  PlantState state;
};

PhysicsPlant::Impl::Impl(const PhysicsPlantConfig& config, const MultibodyBuildOptions& options)
    : world(config.physics),
      wheel_radius(config.robot.wheel_radius),
      true_radius{config.robot.wheel_radius * config.uncertainty.wheel_radius_scale[0],
                  config.robot.wheel_radius * config.uncertainty.wheel_radius_scale[1]},
      axle_centre(config.robot.axle_centre.x(), config.robot.axle_centre.y(),
                  config.robot.axle_centre.z()),
      disturbances(config.disturbances, config.physics.dt, config.seed) {
  if (!(wheel_radius > 0.0)) {
    throw InputError(config.robot.source.string() + ": wheel radius must be > 0 (got " +
                     std::to_string(wheel_radius) + ")");
  }
  make_motor(config.motors);  // its checks first: the build below uses its rotor inertia
  MultibodyBuildOptions build = options;
  for (const auto& [link, mu] : config.physics.link_friction) build.link_friction[link] = mu;
  build.uncertainty = config.uncertainty;
  build.drive_wheel_armature =
      config.motors.gear_ratio * config.motors.gear_ratio * config.motors.rotor_inertia;
  robot = std::make_unique<UrdfMultibody>(config.robot, config.payload, btTransform::getIdentity(),
                                          build, world.world());
  const btMultiBody& body = robot->body();
  for (const DriveWheelLink& link : robot->drive_wheels()) {
    // The wheel's inertia about its axle from Bullet's principal inertia and joint axis.
    const btVector3 axis = body.getLink(link.link).getAxisTop(0);
    const btVector3 principal = body.getLinkInertia(link.link);
    const double inertia = principal.x() * axis.x() * axis.x() +
                           principal.y() * axis.y() * axis.y() +
                           principal.z() * axis.z() * axis.z();
    const MotorConfig& m = config.motors;
    wheels.push_back({link, make_motor(m), make_driver(m, config.physics.dt, &driver_steps),
                      inertia,
                      m.gear_ratio * m.torque_constant * m.current_limit + m.coulomb_friction,
                      m.viscous_friction, 0.0});
  }
  for (const DisturbanceConfig& d : config.disturbances) {
    disturbed_bodies.push_back(d.link.empty() ? -1 : body_of_link(config.robot, *robot, d.link));
  }
  settle(config.initial_pose);
  set_initial_velocity(config.initial_velocity);
  robot->update_transforms();
  align_with_heading();
  previous_yaw = wrap_angle(config.initial_pose.theta);
  state.pose.theta = config.initial_pose.theta;
  update_state();
  state.pose.theta = config.initial_pose.theta;
}

btTransform PhysicsPlant::Impl::axle_frame_on_terrain(const Pose2& pose) const {
  const TerrainConfig& terrain = world.physics().terrain;
  if (terrain.type == TerrainConfig::Type::kFlat) {
    return btTransform(btQuaternion(btVector3(0, 0, 1), pose.theta), btVector3(pose.x, pose.y, 0));
  }
  // z along the normal n; x the tangent whose projection on the ground points along theta:
  // (cos th, sin th, s) with n . x = 0.
  const std::array<double, 3> n = terrain_normal(terrain, pose.x, pose.y);
  const btVector3 up(n[0], n[1], n[2]);
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const btVector3 forward = btVector3(c, s, -(n[0] * c + n[1] * s) / n[2]).normalized();
  const btVector3 left = up.cross(forward);
  const btMatrix3x3 basis(forward.x(), left.x(), up.x(), forward.y(), left.y(), up.y(), forward.z(),
                          left.z(), up.z());
  double z = terrain_height(terrain, pose.x, pose.y);
  if (terrain.type == TerrainConfig::Type::kHeightfield) {
    // Clear the highest terrain within the robot's reach: its farthest joint pivot from the
    // axle centre plus a wheel radius, sampled on a 17 x 17 grid.
    double reach = 0.0;
    for (int link = 0; link < robot->body().getNumLinks(); ++link) {
      const btVector3 d = robot->joint_pivot_in_base(link) - axle_centre;
      reach = std::max(reach, std::hypot(d.x(), d.y()));
    }
    reach += wheel_radius;
    double highest = z;
    for (int i = -8; i <= 8; ++i) {
      for (int j = -8; j <= 8; ++j) {
        highest = std::max(
            highest, terrain_height(terrain, pose.x + reach * i / 8.0, pose.y + reach * j / 8.0));
      }
    }
    return btTransform(basis, btVector3(pose.x, pose.y, z) +
                                  up * ((highest - z) / up.z() + kHeightfieldClearance));
  }
  return btTransform(basis, btVector3(pose.x, pose.y, z));
}

btTransform PhysicsPlant::Impl::root_pose_for(const Pose2& axle_pose) const {
  // world <- axle frame (on the ground, heading theta) <- root link (axle centre at -c).
  return axle_frame_on_terrain(axle_pose) * btTransform(btQuaternion::getIdentity(), -axle_centre);
}

void PhysicsPlant::Impl::settle(const Pose2& pose) {
  // Placed with the drive wheels touching the terrain, the robot rests on its contacts
  // (a light chassis rocks onto its caster, soft contacts sink) with the wheels held,
  // and is then moved back to the initial pose in x, y and heading, keeping the height,
  // roll and pitch it settled at.
  btMultiBody& body = robot->body();
  body.setBaseWorldTransform(root_pose_for(pose) * robot->base_inertial_frame());
  robot->update_transforms();
  const double dt = world.physics().dt;
  const long max_steps = std::max(1L, std::lround(kMaxSettleTime / dt));
  long quiet = 0;
  for (long step = 0; step < max_steps && quiet < kSettleQuietSteps; ++step) {
    for (const DrivenWheel& wheel : wheels) body.setJointVel(wheel.link.link, 0.0);
    world.step();
    robot->sync_extra_colliders();
    const bool still =
        body.getBaseVel().length() < kSettleSpeed && body.getBaseOmega().length() < kSettleRate;
    quiet = still ? quiet + 1 : 0;
  }
  const btTransform root = robot->base_link_world_transform();
  const btVector3 forward = root.getBasis().getColumn(0);
  const double yaw = std::atan2(forward.y(), forward.x());
  const btVector3 axle = root * axle_centre;
  // Turn about the axle centre by (theta - yaw), then move it onto (x, y), keeping its
  // height above the terrain.
  const TerrainConfig& terrain = world.physics().terrain;
  const double height = axle.z() + (terrain_height(terrain, pose.x, pose.y) -
                                    terrain_height(terrain, axle.x(), axle.y()));
  const btTransform turn(btQuaternion(btVector3(0, 0, 1), pose.theta - yaw), btVector3(0, 0, 0));
  btTransform moved = turn * btTransform(root.getBasis(), root.getOrigin() - axle);
  moved.setOrigin(moved.getOrigin() + btVector3(pose.x, pose.y, height));
  body.setBaseWorldTransform(moved * robot->base_inertial_frame());
  body.setBaseVel(btVector3(0, 0, 0));
  body.setBaseOmega(btVector3(0, 0, 0));
  for (int link = 0; link < body.getNumLinks(); ++link) {
    body.setJointVel(link, 0.0);
  }
  for (const DrivenWheel& wheel : wheels) body.setJointPos(wheel.link.link, 0.0);
  robot->update_transforms();
}

void PhysicsPlant::Impl::align_with_heading() {
  // Bullet's multibody solver fixes the two friction rows of a ground contact to the
  // world's x and y. Friction is isotropic (CoulombFrictionSolver), so a result does not
  // depend on them beyond round-off; the simulation still runs in a frame that keeps the
  // robot heading along x, so that it does not depend on the heading even to the bit (the
  // rows' directions and the solver's order would otherwise round differently at every
  // heading). The physics of a level, uniform ground is the same in any frame turned about
  // z: after every step the whole robot is turned back about the vertical through its root
  // link by its heading there, and the turn is added to world_from_sim (friction patches,
  // and every reported quantity, go through it).
  btMultiBody& body = robot->body();
  const btTransform root = robot->base_link_world_transform();
  const btVector3 forward = root.getBasis().getColumn(0);
  const double yaw = std::atan2(forward.y(), forward.x());
  if (yaw == 0.0) return;
  const btVector3 pivot(root.getOrigin().x(), root.getOrigin().y(), 0.0);
  const btTransform turn = btTransform(btQuaternion::getIdentity(), pivot) *
                           btTransform(btQuaternion(btVector3(0, 0, 1), -yaw)) *
                           btTransform(btQuaternion::getIdentity(), -pivot);
  body.setBaseWorldTransform(turn * body.getBaseWorldTransform());
  body.setBaseVel(turn.getBasis() * body.getBaseVel());
  body.setBaseOmega(turn.getBasis() * body.getBaseOmega());
  robot->update_transforms();
  world_from_sim = world_from_sim * turn.inverse();
  world.set_world_from_sim(world_from_sim);
}

void PhysicsPlant::Impl::set_initial_velocity(const BodyVelocity& velocity) {
  btMultiBody& body = robot->body();
  const btTransform base_link = robot->base_link_world_transform();
  const btVector3 omega(0, 0, velocity.w);
  const btVector3 forward = base_link.getBasis() * btVector3(velocity.v, 0, 0);
  const btVector3 com_from_axle =
      base_link.getBasis() * (robot->base_inertial_frame().getOrigin() - axle_centre);
  body.setBaseVel(forward + omega.cross(com_from_axle));
  body.setBaseOmega(omega);
  // Each wheel rolls at its pivot's forward speed v - w (y - y_c).
  for (const DrivenWheel& wheel : wheels) {
    const btVector3 pivot = robot->joint_pivot_in_base(wheel.link.link);
    const double rolling = velocity.v - velocity.w * (pivot.y() - axle_centre.y());
    body.setJointVel(wheel.link.link,
                     wheel.link.sign * rolling / true_radius[wheel.link.left ? 0 : 1]);
  }
  // Swivels trail along their pivot's velocity (body frame: v - w p_y, w p_x).
  for (int link = 0; link < body.getNumLinks(); ++link) {
    const bool driven = std::any_of(wheels.begin(), wheels.end(),
                                    [&](const DrivenWheel& w) { return w.link.link == link; });
    if (driven || robot->parent_link(link) != -1) continue;
    const btVector3 axis = robot->joint_axis_in_base(link);
    if (std::abs(axis.z()) < 0.99) continue;
    const btVector3 pivot = robot->joint_pivot_in_base(link) - axle_centre;
    const double vx = velocity.v - velocity.w * pivot.y();
    const double vy = velocity.w * pivot.x();
    if (std::hypot(vx, vy) < 1e-9) continue;
    body.setJointPos(link, std::atan2(vy, vx) * (axis.z() > 0.0 ? 1.0 : -1.0));
  }
}

double PhysicsPlant::Impl::forward_speed(const DrivenWheel& wheel) const {
  return wheel.link.sign * robot->body().getJointVel(wheel.link.link);
}

double PhysicsPlant::Impl::drive_torque(DrivenWheel& wheel, double speed, double sampled,
                                        bool driver_update, double* slope) const {
  const double dt = world.physics().dt;
  double speed_gain = 0.0;  // dV/dw of this step's driver update [V s/rad]
  double torque = 0.0;
  if (actuation == Actuation::kWheelSpeed) {
    if (driver_update) {
      const auto [low, high] = wheel.motor.usable_voltage(speed);
      wheel.driver.update(wheel.link.left ? setpoints.left : setpoints.right, speed, sampled, low,
                          high);
      speed_gain = wheel.driver.speed_gain();
    }
    torque = wheel.motor.step(wheel.driver.voltage(), speed, dt);
  } else {
    torque = wheel.motor.step(wheel.link.left ? voltage_cmd_l : voltage_cmd_r, speed, dt);
  }
  if (slope != nullptr) {
    *slope = wheel.motor.torque_speed_slope() + wheel.motor.torque_voltage_slope() * speed_gain;
  }
  return torque;
}

void PhysicsPlant::Impl::apply_actuation() {
  btMultiBody& body = robot->body();
  const double dt = world.physics().dt;
  const bool driver_update = step_count % driver_steps == 0;
  for (DrivenWheel& wheel : wheels) {
    const double w = forward_speed(wheel);
    double torque = wheel.link.left ? torque_cmd_l : torque_cmd_r;
    if (actuation != Actuation::kTorque) {
      // Implicit coupling. The motor and driver act on the wheel as a stiff, saturating
      // damper tau = f(w); applied explicitly (f(w_k) held over the step) it flips a light
      // wheel's speed every step once -f' dt / J > 2 (a 1 kg robot's 2e-5 kg m^2 wheel on
      // the paper's motors: -f' dt / J ~ 600). Instead the torque solves
      //   tau = f(w_k + tau dt / J),  J: the wheel's own inertia about its axle,
      // i.e. f is evaluated at the speed the wheel would reach by the end of the step
      // (implicit Euler on the wheel alone; a wheel on the ground carries more inertia and
      // moves less, so this never overshoots). g(tau) = tau - f(w_k + tau dt / J) is
      // increasing (f' <= 0), so the root is unique: safeguarded Newton from the explicit
      // torque, inside a bracket that |f| <= M bounds. The motor and driver then advance
      // once, at that speed; the driver's integral accumulates the sampled speed w_k's
      // error, so that a wheel under a steady load (a slope, a push) still settles on its
      // set-point rather than tau dt / J below it. On the paper robot -f' dt / J ~ 1e-4: the root
      // is the explicit torque to 1e-4 relative.
      const double c = dt / wheel.inertia;  // [rad/s per N m]
      const auto g = [&](double tau, double* derivative) {
        DrivenWheel trial = wheel;  // the motor and driver are small values: try on a copy
        double slope = 0.0;
        const double value = tau - drive_torque(trial, w + c * tau, w, driver_update, &slope);
        if (derivative != nullptr) *derivative = 1.0 - slope * c;
        return value;
      };
      double derivative = 1.0;
      double tau = -g(0.0, &derivative) / derivative;  // Newton from 0: the linear implicit
      const double bound = wheel.torque_bound + wheel.viscous * std::abs(w) + 1e-12;
      double low = -bound, high = bound;
      for (int iteration = 0; iteration < 60; ++iteration) {
        const double value = g(tau, &derivative);
        if (std::abs(value) <= 1e-12 * (std::abs(tau) + 1e-9)) break;
        (value > 0.0 ? high : low) = tau;
        double next = tau - value / derivative;
        if (!(next > low && next < high)) next = 0.5 * (low + high);  // keep to the bracket
        tau = next;
      }
      torque = drive_torque(wheel, w + c * tau, w, driver_update, nullptr);
    }
    wheel.applied_torque = torque;
    body.addJointTorque(wheel.link.link, wheel.link.sign * torque);
  }
}

void PhysicsPlant::Impl::apply_disturbances() {
  if (disturbed_bodies.empty()) return;  // no work in the stepping loop of an undisturbed run
  disturbances.update(step_count);
  btMultiBody& body = robot->body();
  const btMatrix3x3 sim_from_world = world_from_sim.getBasis().transpose();
  btVector3 force_sum(0, 0, 0), torque_sum(0, 0, 0);  // in the world frame
  for (std::size_t i = 0; i < disturbed_bodies.size(); ++i) {
    const DisturbanceConfig& d = disturbances.disturbances()[i];
    const std::array<double, 3>& v = disturbances.value(i);
    if (v[0] == 0.0 && v[1] == 0.0 && v[2] == 0.0) continue;
    const int target = disturbed_bodies[i];
    btVector3 in_sim(v[0], v[1], v[2]);
    if (d.frame == DisturbanceConfig::Frame::kBody) {
      // The base link's axes; a link's body's principal axes (its URDF axes when its
      // inertia tensor is diagonal, urdf_multibody_builder.h).
      in_sim = (target < 0 ? robot->base_link_world_transform().getBasis()
                           : body.getLink(target).m_cachedWorldTransform.getBasis()) *
               in_sim;
    } else {
      in_sim = sim_from_world * in_sim;
    }
    const bool is_torque = d.type == DisturbanceConfig::Type::kTorque;
    if (target < 0) {
      is_torque ? body.addBaseTorque(in_sim) : body.addBaseForce(in_sim);
    } else {
      is_torque ? body.addLinkTorque(target, in_sim) : body.addLinkForce(target, in_sim);
    }
    (is_torque ? torque_sum : force_sum) += world_from_sim.getBasis() * in_sim;
  }
  state.disturbance_force = {force_sum.x(), force_sum.y(), force_sum.z()};
  state.disturbance_torque = {torque_sum.x(), torque_sum.y(), torque_sum.z()};
}

void PhysicsPlant::Impl::update_state() {
  const btMultiBody& body = robot->body();
  const btTransform base_link = world_from_sim * robot->base_link_world_transform();
  const btMatrix3x3& rotation = base_link.getBasis();
  const btVector3 x_axis = rotation.getColumn(0);
  const btVector3 y_axis = rotation.getColumn(1);
  const btVector3 z_axis = rotation.getColumn(2);

  const double yaw = std::atan2(x_axis.y(), x_axis.x());
  const btVector3 axle = base_link * axle_centre;
  state.pose.x = axle.x();
  state.pose.y = axle.y();
  state.pose.theta += wrap_angle(yaw - previous_yaw);
  previous_yaw = yaw;
  state.tilt = std::acos(std::clamp(z_axis.z(), -1.0, 1.0));
  state.z = axle.z();
  state.pitch = std::asin(std::clamp(-x_axis.z(), -1.0, 1.0));
  state.roll = std::atan2(y_axis.z(), z_axis.z());

  // Velocities are those at the end of the step, taken in the configuration at its start:
  // the step's contact rows (no slip while sticking) were built there, and the positions
  // then moved with the new velocities (semi-implicit Euler). Measured in the end pose
  // instead, a robot rolling without slip showed a lateral velocity of |v w| dt, a turn of
  // the frame, not a slip (paper circle: 2.3 mm/s at 1 ms, 11 mm/s at 5 ms).
  const btMatrix3x3& to_world = world_from_sim.getBasis();
  const btVector3 omega = to_world * body.getBaseOmega();
  const btVector3 com_velocity = to_world * body.getBaseVel();
  const btTransform& solved = step_start_base_link.value_or(base_link);
  const btVector3 com = step_start_base_link ? step_start_com : world_from_sim * body.getBasePos();
  const btVector3 solved_x = solved.getBasis().getColumn(0);
  const auto velocity_of = [&](const btVector3& point_in_base) {
    return com_velocity + omega.cross(solved * point_in_base - com);
  };
  const btVector3 axle_velocity = velocity_of(axle_centre);
  state.v = axle_velocity.dot(solved_x);
  state.v_lat = axle_velocity.dot(solved.getBasis().getColumn(1));
  state.w = omega.dot(solved.getBasis().getColumn(2));

  // Per side: mean angle, speed, slip, current and voltage; summed torque and normal force.
  struct Side {
    double angle{0}, speed{0}, slip{0}, torque{0}, current{0}, voltage{0};
    int count{0};
  } left, right;
  const bool motors_on = actuation != Actuation::kTorque;
  for (const DrivenWheel& wheel : wheels) {
    Side& side = wheel.link.left ? left : right;
    const double speed = forward_speed(wheel);
    const double rolling = true_radius[wheel.link.left ? 0 : 1] * speed;
    const double ground = velocity_of(robot->joint_pivot_in_base(wheel.link.link)).dot(solved_x);
    side.angle += wheel.link.sign * body.getJointPos(wheel.link.link);
    side.speed += speed;
    side.slip +=
        (rolling - ground) / std::max({std::abs(rolling), std::abs(ground), kSlipSpeedFloor});
    side.torque += wheel.applied_torque;
    side.current += motors_on ? wheel.motor.current() : 0.0;
    side.voltage += motors_on ? wheel.motor.voltage() : 0.0;
    ++side.count;
  }
  const auto mean = [](double sum, const Side& side) { return sum / side.count; };
  state.wheel_angle_l = mean(left.angle, left);
  state.wheel_angle_r = mean(right.angle, right);
  state.wheel_w_l = mean(left.speed, left);
  state.wheel_w_r = mean(right.speed, right);
  state.slip_l = mean(left.slip, left);
  state.slip_r = mean(right.slip, right);
  state.torque_l = left.torque;
  state.torque_r = right.torque;
  state.motor_current_l = mean(left.current, left);
  state.motor_current_r = mean(right.current, right);
  state.motor_voltage_l = mean(left.voltage, left);
  state.motor_voltage_r = mean(right.voltage, right);

  // Contact forces: impulse (normal and both friction directions) over dt, as the
  // force on the robot's collider; the normal force is its vertical (ground-normal) part.
  double normal[3] = {0.0, 0.0, 0.0};  // left wheels, right wheels, everything else
  bool touching[3] = {false, false, false};
  const double dt = world.physics().dt;
  btDispatcher* dispatcher = const_cast<btMultiBodyDynamicsWorld&>(world.world()).getDispatcher();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    const std::optional<int> link_a = robot->link_of_collider(manifold->getBody0());
    const std::optional<int> link_b = robot->link_of_collider(manifold->getBody1());
    if (link_a.has_value() == link_b.has_value()) continue;  // not robot-versus-world
    const int link = link_a ? *link_a : *link_b;
    const double sign = link_a ? 1.0 : -1.0;  // normalWorldOnB points from B towards A
    int group = 2;
    for (const DrivenWheel& wheel : wheels) {
      if (wheel.link.link == link) group = wheel.link.left ? 0 : 1;
    }
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& point = manifold->getContactPoint(p);
      const btVector3 impulse = point.m_normalWorldOnB * point.m_appliedImpulse +
                                point.m_lateralFrictionDir1 * point.m_appliedImpulseLateral1 +
                                point.m_lateralFrictionDir2 * point.m_appliedImpulseLateral2;
      const double vertical = sign * impulse.z() / dt;
      normal[group] += vertical;
      if (point.m_appliedImpulse > 0.0 || point.getDistance() <= 0.0) touching[group] = true;
    }
  }
  state.normal_force_l = normal[0];
  state.normal_force_r = normal[1];
  state.normal_force_caster = normal[2];
  state.contact_l = touching[0];
  state.contact_r = touching[1];
}

PhysicsPlant::PhysicsPlant(const PhysicsPlantConfig& config, const MultibodyBuildOptions& options) {
  try {
    impl_ = std::make_unique<Impl>(config, options);
  } catch (const std::invalid_argument& error) {
    throw InputError(error.what());
  }
}

PhysicsPlant::~PhysicsPlant() = default;

void PhysicsPlant::set_wheel_speed_setpoints(const WheelSpeeds& setpoints) {
  impl_->actuation = Actuation::kWheelSpeed;
  impl_->setpoints = setpoints;
}

void PhysicsPlant::set_motor_voltages(double left, double right) {
  impl_->actuation = Actuation::kVoltage;
  impl_->voltage_cmd_l = left;
  impl_->voltage_cmd_r = right;
}

void PhysicsPlant::set_joint_torques(double left, double right) {
  impl_->actuation = Actuation::kTorque;
  impl_->torque_cmd_l = left;
  impl_->torque_cmd_r = right;
}

void PhysicsPlant::step() {
  impl_->step_start_base_link = impl_->world_from_sim * impl_->robot->base_link_world_transform();
  impl_->step_start_com = impl_->world_from_sim * impl_->robot->body().getBasePos();
  impl_->apply_actuation();
  impl_->apply_disturbances();
  impl_->world.step();
  impl_->robot->sync_extra_colliders();
  impl_->align_with_heading();
  ++impl_->step_count;
  impl_->update_state();
}

const PlantState& PhysicsPlant::state() const { return impl_->state; }

double PhysicsPlant::time() const {
  return static_cast<double>(impl_->step_count) * impl_->world.physics().dt;
}

double PhysicsPlant::dt() const { return impl_->world.physics().dt; }

const UrdfMultibody& PhysicsPlant::robot() const { return *impl_->robot; }

}  // namespace wmr
