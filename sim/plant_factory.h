#pragma once

#include <memory>

#include "sim/plant.h"
#include "sim/scenario.h"

namespace wmr {

/// The plant of the scenario's mode: the kinematic model or the Bullet robot.
/// Throws InputError when the robot or its configuration cannot be built.
std::unique_ptr<Plant> make_plant(const Scenario& scenario);

}  // namespace wmr
