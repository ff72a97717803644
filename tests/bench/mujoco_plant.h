#pragma once

#include <memory>
#include <string>

#include "controller/body_velocity.h"
#include "controller/pose.h"
#include "sim/drive/motor_config.h"
#include "sim/plant/plant.h"

namespace wmr {

/// What a MujocoPlant is built from.
struct MujocoPlantConfig {
  std::string model_file;         // the robot's MJCF twin (tests/validation/mujoco/*.xml)
  double dt{0.001};               // physics step [s], > 0
  double ground_friction{0.8};    // mu of the ground plane [-], >= 0
  MotorConfig motors;             // every drive wheel's motor and driver (wmrsim's sizing)
  Pose2 initial_pose;             // axle centre on the ground at t = 0 [m, m, rad]
  BodyVelocity initial_velocity;  // at t = 0 [m/s, rad/s]
};

/// The robot in MuJoCo, behind wmrsim's Plant interface, so that the same run loop,
/// encoders, odometry, controller and metrics drive it as drive wmrsim's PhysicsPlant: the
/// accuracy benchmark's second engine (tests/bench/README.md), not a wmrsim mode.
///
/// Drive train: each drive joint has wmrsim's DcMotor under its WheelSpeedDriver (the same
/// MotorConfig, driver period and back-EMF feed-forward as WheelActuation). One step():
///   tau_k = f(w_k) from the motor and driver at the joint speed as the step begins, and
///   D = -df/dw (DcMotor's torque slopes and the driver's speed gain, >= 0);
///   the joint gets qfrc_applied = tau_k + D w_k and damping D, which MuJoCo's Euler
///   integrator treats implicitly, so the wheel sees tau = tau_k - D (w_{k+1} - w_k).
/// That is wmrsim's implicit coupling linearised about w_k, solved with the whole mass
/// matrix where wmrsim solves with the wheel's own inertia; the motor's rotor adds
/// N^2 J_r of armature to each drive joint, as wmrsim adds it to the wheel's inertia.
/// Placement and state: mujoco_twin::place and axle_state (the validation's replay),
/// the same point, frame and conventions as PhysicsPlant's. State per side: mean wheel
/// angle (from 0 at t = 0) and speed, slip of the side's axle-line ground speed, summed
/// torque, mean current and voltage; normal forces are not read (0).
/// Throws mujoco_twin::InputError for a model it cannot use and SimulationError from
/// step() when MuJoCo warns.
class MujocoPlant final : public Plant {
 public:
  explicit MujocoPlant(const MujocoPlantConfig& config);
  ~MujocoPlant() override;
  MujocoPlant(const MujocoPlant&) = delete;
  MujocoPlant& operator=(const MujocoPlant&) = delete;

  void set_wheel_speed_setpoints(const WheelSpeeds& setpoints) override;
  void step() override;
  const PlantState& state() const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wmr
