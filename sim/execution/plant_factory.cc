#include "sim/execution/plant_factory.h"

#include "sim/plant/kinematic_plant.h"

namespace wmr {

PhysicsPlantConfig physics_plant_config(const Scenario& scenario) {
  return {scenario.robot,   scenario.physics,      scenario.motors,
          scenario.payload, scenario.initial_pose, scenario.initial_velocity};
}

std::unique_ptr<Plant> make_plant(const Scenario& scenario) {
  if (scenario.mode == PlantMode::kKinematic) {
    return std::make_unique<KinematicPlant>(
        DifferentialDrive(scenario.robot.wheel_radius, scenario.robot.track_width),
        scenario.initial_pose, scenario.initial_velocity, scenario.physics.dt);
  }
  return std::make_unique<PhysicsPlant>(physics_plant_config(scenario));
}

}  // namespace wmr
