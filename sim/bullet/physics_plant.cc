#include "sim/bullet/physics_plant.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "controller/angle.h"
#include "sim/bullet/wheel_speed_driver.h"
#include "sim/io/input_error.h"

namespace wmr {
namespace {

// Below this speed [m/s] the slip ratio's denominator stops shrinking, so a robot at
// rest reports ~0 rather than the ratio of two round-off residues.
constexpr double kSlipSpeedFloor = 1e-3;

enum class Actuation { kWheelSpeed, kVoltage, kTorque };

}  // namespace

struct PhysicsPlant::Impl {
  Impl(const PhysicsPlantConfig& config, const MultibodyBuildOptions& options);

  void apply_actuation();
  void update_state();
  btTransform initial_base_link_pose(const PhysicsPlantConfig& config) const;
  void set_initial_velocity(const BodyVelocity& velocity);

  // Declared before `robot`: the world outlives the bodies in it.
  GroundWorld world;
  double wheel_radius;  // [m]
  std::unique_ptr<UrdfMultibody> robot;
  DcMotor motor_l;
  DcMotor motor_r;
  WheelSpeedDriver driver_l;
  WheelSpeedDriver driver_r;
  long driver_steps{1};  // physics steps per driver update
  long step_count{0};
  Actuation actuation{Actuation::kWheelSpeed};
  WheelSpeeds setpoints;      // [rad/s]
  double voltage_cmd_l{0.0};  // [V]
  double voltage_cmd_r{0.0};
  double torque_cmd_l{0.0};  // [N m]
  double torque_cmd_r{0.0};
  double applied_torque_l{0.0};  // applied this step [N m]
  double applied_torque_r{0.0};
  double track_width{0.0};   // between the drive-wheel pivots [m]
  double previous_yaw{0.0};  // wrapped [rad]
  PlantState state;
};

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

}  // namespace

PhysicsPlant::Impl::Impl(const PhysicsPlantConfig& config, const MultibodyBuildOptions& options)
    : world(config.physics),
      wheel_radius(config.robot.wheel_radius),
      motor_l(make_motor(config.motors)),
      motor_r(make_motor(config.motors)),
      driver_l(make_driver(config.motors, config.physics.dt, &driver_steps)),
      driver_r(make_driver(config.motors, config.physics.dt, &driver_steps)) {
  if (!(wheel_radius > 0.0)) {
    throw InputError(config.robot.source.string() + ": wheel radius must be > 0 (got " +
                     std::to_string(wheel_radius) + ")");
  }
  robot = std::make_unique<UrdfMultibody>(config.robot, config.payload, btTransform::getIdentity(),
                                          options, world.world());
  track_width = (robot->joint_pivot_in_base(robot->left_wheel_link()) -
                 robot->joint_pivot_in_base(robot->right_wheel_link()))
                    .length();
  btMultiBody& body = robot->body();
  body.setBaseWorldTransform(initial_base_link_pose(config) * robot->base_inertial_frame());
  set_initial_velocity(config.initial_velocity);
  robot->update_transforms();
  previous_yaw = wrap_angle(config.initial_pose.theta);
  state.pose.theta = config.initial_pose.theta;
  update_state();
  state.pose.theta = config.initial_pose.theta;
  state.contact_l = state.contact_r = true;  // placed touching; nothing solved yet
}

btTransform PhysicsPlant::Impl::initial_base_link_pose(const PhysicsPlantConfig& config) const {
  const double axle_height = 0.5 * (robot->joint_pivot_in_base(robot->left_wheel_link()).z() +
                                    robot->joint_pivot_in_base(robot->right_wheel_link()).z());
  btTransform pose;
  pose.setOrigin(
      btVector3(config.initial_pose.x, config.initial_pose.y, wheel_radius - axle_height));
  pose.setRotation(btQuaternion(btVector3(0, 0, 1), config.initial_pose.theta));
  return pose;
}

void PhysicsPlant::Impl::set_initial_velocity(const BodyVelocity& velocity) {
  btMultiBody& body = robot->body();
  const btTransform base_link = robot->base_link_world_transform();
  const btVector3 omega(0, 0, velocity.w);
  const btVector3 axle_velocity = base_link.getBasis() * btVector3(velocity.v, 0, 0);
  const btVector3 com_offset = base_link.getBasis() * robot->base_inertial_frame().getOrigin();
  body.setBaseVel(axle_velocity + omega.cross(com_offset));
  body.setBaseOmega(omega);
  const double half_track = 0.5 * track_width;
  body.setJointVel(
      robot->left_wheel_link(),
      robot->left_wheel_sign() * (velocity.v - velocity.w * half_track) / wheel_radius);
  body.setJointVel(
      robot->right_wheel_link(),
      robot->right_wheel_sign() * (velocity.v + velocity.w * half_track) / wheel_radius);
  // Swivels trail along their pivot's velocity (body frame: v - w p_y, w p_x).
  for (int link = 0; link < body.getNumLinks(); ++link) {
    if (link == robot->left_wheel_link() || link == robot->right_wheel_link()) continue;
    if (robot->parent_link(link) != -1) continue;
    const btVector3 axis = robot->joint_axis_in_base(link);
    if (std::abs(axis.z()) < 0.99) continue;
    const btVector3 pivot = robot->joint_pivot_in_base(link);
    const double vx = velocity.v - velocity.w * pivot.y();
    const double vy = velocity.w * pivot.x();
    if (std::hypot(vx, vy) < 1e-9) continue;
    body.setJointPos(link, std::atan2(vy, vx) * (axis.z() > 0.0 ? 1.0 : -1.0));
  }
}

void PhysicsPlant::Impl::apply_actuation() {
  btMultiBody& body = robot->body();
  const double w_l = robot->left_wheel_sign() * body.getJointVel(robot->left_wheel_link());
  const double w_r = robot->right_wheel_sign() * body.getJointVel(robot->right_wheel_link());
  const double dt = world.physics().dt;
  switch (actuation) {
    case Actuation::kWheelSpeed:
      if (step_count % driver_steps == 0) {
        const auto [low_l, high_l] = motor_l.usable_voltage(w_l);
        const auto [low_r, high_r] = motor_r.usable_voltage(w_r);
        driver_l.update(setpoints.left, w_l, low_l, high_l);
        driver_r.update(setpoints.right, w_r, low_r, high_r);
      }
      applied_torque_l = motor_l.step(driver_l.voltage(), w_l, dt);
      applied_torque_r = motor_r.step(driver_r.voltage(), w_r, dt);
      break;
    case Actuation::kVoltage:
      applied_torque_l = motor_l.step(voltage_cmd_l, w_l, dt);
      applied_torque_r = motor_r.step(voltage_cmd_r, w_r, dt);
      break;
    case Actuation::kTorque:
      applied_torque_l = torque_cmd_l;
      applied_torque_r = torque_cmd_r;
      break;
  }
  body.addJointTorque(robot->left_wheel_link(), robot->left_wheel_sign() * applied_torque_l);
  body.addJointTorque(robot->right_wheel_link(), robot->right_wheel_sign() * applied_torque_r);
}

void PhysicsPlant::Impl::update_state() {
  const btMultiBody& body = robot->body();
  const btTransform base_link = robot->base_link_world_transform();
  const btMatrix3x3& rotation = base_link.getBasis();
  const btVector3 x_axis = rotation.getColumn(0);
  const btVector3 y_axis = rotation.getColumn(1);
  const btVector3 z_axis = rotation.getColumn(2);

  const double yaw = std::atan2(x_axis.y(), x_axis.x());
  state.pose.x = base_link.getOrigin().x();
  state.pose.y = base_link.getOrigin().y();
  state.pose.theta += wrap_angle(yaw - previous_yaw);
  previous_yaw = yaw;
  state.tilt = std::acos(std::clamp(z_axis.z(), -1.0, 1.0));

  const btVector3 omega = body.getBaseOmega();
  const btVector3 com = body.getBasePos();
  const btVector3 com_velocity = body.getBaseVel();
  const auto velocity_of = [&](const btVector3& point_in_base) {
    return com_velocity + omega.cross(base_link * point_in_base - com);
  };
  const btVector3 axle_velocity = velocity_of(btVector3(0, 0, 0));
  state.v = axle_velocity.dot(x_axis);
  state.v_lat = axle_velocity.dot(y_axis);
  state.w = omega.dot(z_axis);

  const int left = robot->left_wheel_link();
  const int right = robot->right_wheel_link();
  state.wheel_angle_l = robot->left_wheel_sign() * body.getJointPos(left);
  state.wheel_angle_r = robot->right_wheel_sign() * body.getJointPos(right);
  state.wheel_w_l = robot->left_wheel_sign() * body.getJointVel(left);
  state.wheel_w_r = robot->right_wheel_sign() * body.getJointVel(right);
  const auto slip = [&](double wheel_speed, int link) {
    const double rolling = wheel_radius * wheel_speed;
    const double ground = velocity_of(robot->joint_pivot_in_base(link)).dot(x_axis);
    return (rolling - ground) / std::max({std::abs(rolling), std::abs(ground), kSlipSpeedFloor});
  };
  state.slip_l = slip(state.wheel_w_l, left);
  state.slip_r = slip(state.wheel_w_r, right);
  state.torque_l = applied_torque_l;
  state.torque_r = applied_torque_r;

  // Contact forces: impulse (normal and both friction directions) over dt, as the
  // force on the robot's collider; the normal force is its vertical (ground-normal) part.
  double normal[3] = {0.0, 0.0, 0.0};  // left, right, everything else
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
    const int group = link == left ? 0 : (link == right ? 1 : 2);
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

  const bool motors_on = actuation != Actuation::kTorque;
  state.motor_current_l = motors_on ? motor_l.current() : 0.0;
  state.motor_current_r = motors_on ? motor_r.current() : 0.0;
  state.motor_voltage_l = motors_on ? motor_l.voltage() : 0.0;
  state.motor_voltage_r = motors_on ? motor_r.voltage() : 0.0;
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
  impl_->apply_actuation();
  impl_->world.step();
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
