#pragma once

#include <memory>

#include "sim/bullet/physics_plant.h"
#include "sim/drive/motor_sizing.h"
#include "sim/plant/plant.h"
#include "sim/scenario/scenario.h"

namespace wmr {

/// The plant of the scenario's mode: the kinematic model or the Bullet robot.
/// Throws InputError when the robot or its configuration cannot be built.
std::unique_ptr<Plant> make_plant(const Scenario& scenario);

/// What motors_for sizes the motors from when the scenario has no motors: block.
MotorSizingInput motor_sizing_input(const Scenario& scenario);

/// The scenario's motors: its motors: block, else motors sized from the robot
/// (size_motors: mass with payload, wheel radius and inertia, the command limits, the
/// ground's friction, the drive joints' URDF effort and velocity limits, dt).
MotorConfig motors_for(const Scenario& scenario);

/// The Bullet plant's part of a scenario.
PhysicsPlantConfig physics_plant_config(const Scenario& scenario);

}  // namespace wmr
