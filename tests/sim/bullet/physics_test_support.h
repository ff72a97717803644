#pragma once

// Shared set-up for the physics plant tests: the paper robot as a PhysicsPlantConfig.

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "sim/bullet/physics_plant.h"
#include "sim/robot/robot_model.h"

namespace wmr::physics_test {

inline constexpr double kGravity = 9.81;  // [m/s^2], as GroundWorld uses

inline const char* paper_urdf_path() {
  return WMRSIM_SOURCE_DIR "/robots/paper_wmr/paper_wmr.urdf";
}

/// The paper robot's model through the project's loader (wheel radius 0.085 m, track
/// 0.504 m, 34 kg: URDF header and paper section 3).
inline RobotModel paper_robot() { return load_robot_model(paper_urdf_path(), RobotLoadOptions{}); }

/// The paper robot on uniform ground of friction `mu`, at rest at the origin.
inline PhysicsPlantConfig paper_plant_config(double mu = 0.9) {
  PhysicsPlantConfig config;
  config.robot = paper_robot();
  config.physics.dt = 0.001;
  config.physics.ground_friction = mu;
  return config;
}

/// The shipped example robots (robots/).
inline const std::filesystem::path& robots_folder() {
  static const std::filesystem::path folder = std::filesystem::path(WMRSIM_SOURCE_DIR) / "robots";
  return folder;
}

/// The built robot's whole mass [kg]: base and every link (payload included).
inline double total_mass(const PhysicsPlant& plant) {
  const btMultiBody& body = plant.robot().body();
  double mass = body.getBaseMass();
  for (int i = 0; i < body.getNumLinks(); ++i) mass += body.getLinkMass(i);
  return mass;
}

/// Steps `plant` for `seconds` of simulated time.
inline void run_for(PhysicsPlant& plant, double seconds) {
  const long steps = std::lround(seconds / plant.dt());
  for (long i = 0; i < steps; ++i) plant.step();
}

}  // namespace wmr::physics_test
