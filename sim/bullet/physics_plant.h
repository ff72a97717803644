#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "controller/pose.h"
#include "sim/bullet/ground_world.h"
#include "sim/bullet/urdf_multibody_builder.h"
#include "sim/drive/dc_motor.h"
#include "sim/plant/plant.h"
#include "sim/robot/robot_model.h"
#include "sim/run/disturbance_config.h"

namespace wmr {

/// What a PhysicsPlant is built from.
struct PhysicsPlantConfig {
  RobotModel robot;                               // the parsed URDF, drive joints and wheel radius
  PhysicsConfig physics;                          // dt, ground friction and patches
  MotorConfig motors;                             // every drive wheel's motor and driver
  std::optional<PayloadConfig> payload;           // extra mass on the chassis
  Pose2 initial_pose;                             // axle centre on the ground at t = 0 [m, m, rad]
  BodyVelocity initial_velocity;                  // at t = 0 [m/s, rad/s]
  UncertaintyConfig uncertainty{};                // the simulated robot's deviation from the URDF
  std::vector<DisturbanceConfig> disturbances{};  // external wrenches over time
  std::uint64_t seed{0};                          // seeds the random forces
};

/// The robot in Bullet: a btMultiBody from the URDF on a ground plane with friction
/// patches, each drive wheel turned by its own DC motor (DcMotor) under a PI wheel-speed
/// driver (WheelSpeedDriver); skid steer gives every wheel of a side that side's set-point.
///
/// One step(), of physics.dt:
///   driver (every round(1 / (driver_rate dt)) steps, at least every step; speed
///   feed-forward k_ff = k_e N; output window DcMotor::usable_voltage, so the current
///   limit cannot wind its integral up)
///     -> voltage -> motor -> wheel torque, made implicit in the motor's damping
///        (tau / (1 + D dt / J_wheel), see apply_actuation) -> joint torque (applied once)
///     -> stepSimulation(dt, 0, dt) -> state().
/// State per side (left, right): mean wheel angle, speed, slip, motor current and voltage;
/// summed joint torque and normal force.
///
/// Actuation modes, chosen by the last setter called (the Plant interface's default is
/// the driver):
///   set_wheel_speed_setpoints  driver + motors (the run loop's mode)
///   set_motor_voltages         motors at the given armature voltages, no driver
///   set_joint_torques          bare world: the torques go straight to the joints, no
///                              motor (currents and voltages report 0)
/// All three take the "forward positive" wheel convention of WheelSpeeds; the URDF axis
/// sign is handled here.
///
/// Disturbances (DisturbanceSchedule): before each step every active one adds its force
/// or torque, mapped from its frame (the world's, or the body's axes) into the simulation's,
/// at the centre of mass of the body that holds its link (the base by default; a link
/// joined by fixed joints belongs to its parent's body). The state reports their sum in
/// the world frame.
///
/// Velocities (v, v_lat, w, each wheel's ground speed for its slip): at the end of the step,
/// in the body frame as the step began, where its contacts were solved (semi-implicit Euler
/// moves the pose with the new velocities afterwards; measured in the end pose a robot that
/// rolls without slip would show a lateral velocity of |v w| dt).
/// Pose: of the axle centre (RobotModel::axle_centre) with the root link's heading, i.e.
/// its projection on the ground plane; z, roll and pitch (REP-103: R = Rz Ry Rx, a nose-up
/// pitch is negative) are reported besides.
/// Initial state: config.initial_pose is the axle centre on the ground (the terrain's
/// height at x, y); the base is placed with its z axis along the terrain's normal there and
/// its heading's projection along theta, so that the drive wheels touch the terrain (on a
/// heightfield, raised to clear the highest point under the robot), then settles onto its
/// contacts with the wheels held (up to 1 s of physics before t = 0, until the base is
/// still), and is moved back to the initial x, y and heading along the terrain. Every joint is at 0
/// except a swivel (a joint of the base about its z axis, e.g. a caster), which is turned to trail
/// along the initial velocity of its pivot. config.initial_velocity (v, w) sets the base velocity
/// and the drive-wheel speeds (v -/+ w b/2) / r for rolling without slip; other joints start at
/// rest (the caster wheel spins up from friction within a few steps; its inertia is 1e-4 of the
/// robot's).
///
/// Each job above is a component of its own (wheel_actuation, disturbance_wrenches,
/// heading_frame, robot_placement, plant_state_readout); the plant orders them.
/// Deterministic: a fresh Bullet world per plant, fixed insertion order.
/// Not thread-safe; distinct plants may run on distinct threads.
class PhysicsPlant final : public Plant {
 public:
  /// Throws InputError for an invalid robot, physics or motor configuration.
  explicit PhysicsPlant(const PhysicsPlantConfig& config,
                        const MultibodyBuildOptions& options = MultibodyBuildOptions{});
  ~PhysicsPlant() override;
  PhysicsPlant(const PhysicsPlant&) = delete;
  PhysicsPlant& operator=(const PhysicsPlant&) = delete;

  void set_wheel_speed_setpoints(const WheelSpeeds& setpoints) override;
  /// Open-loop armature voltages [V] (clamped to the supply), held until changed.
  void set_motor_voltages(double left, double right);
  /// Joint torques per wheel of each side [N m], held until changed; bypasses driver and
  /// motors.
  void set_joint_torques(double left, double right);

  void step() override;
  const PlantState& state() const override;
  /// "the casters carry the robot: ..." when, after settling, the drive wheels carry under
  /// half the load a rigid chassis would put on them (also warned about at construction,
  /// with each support's load [N] and each fixed caster's height against the wheels [mm]).
  std::string failure_hint() const override;

  double time() const;  // simulated time since construction [s]
  double dt() const;    // physics step [s]

  /// The built robot and its world, for tests and diagnostics.
  const UrdfMultibody& robot() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wmr
