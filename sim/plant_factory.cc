#include "sim/plant_factory.h"

#include "sim/kinematic_plant.h"
#include "sim/physics_plant.h"

namespace wmr {

std::unique_ptr<Plant> make_plant(const Scenario& scenario) {
  if (scenario.mode == PlantMode::kKinematic) {
    return std::make_unique<KinematicPlant>(
        DifferentialDrive(scenario.robot.wheel_radius, scenario.robot.track_width),
        scenario.initial_pose, scenario.initial_velocity, scenario.physics.dt);
  }
  return std::make_unique<PhysicsPlant>(scenario);
}

}  // namespace wmr
