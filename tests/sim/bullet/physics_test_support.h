#pragma once

// Shared set-up for the physics plant tests: the paper robot as a PhysicsPlantConfig.

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <numbers>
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

/// A heightfield terrain of `points` x `points` samples 0.05 m apart, centred on the
/// origin, with bumps h = amplitude (1 - cos(2 pi x / 1.25)) (1 - cos(2 pi y / 1.25)) / 2
/// (peaks 2 amplitude [m] high, 1.25 m apart).
inline TerrainConfig cosine_bumps(std::size_t points, double amplitude) {
  auto grid = std::make_shared<HeightGrid>();
  grid->columns = grid->rows = points;
  grid->height.resize(points * points);
  const double half = 0.05 * static_cast<double>(points - 1) / 2.0;
  for (std::size_t j = 0; j < points; ++j) {
    for (std::size_t i = 0; i < points; ++i) {
      const double x = -half + 0.05 * static_cast<double>(i),
                   y = -half + 0.05 * static_cast<double>(j);
      grid->height[j * points + i] = amplitude * (1 - std::cos(2 * std::numbers::pi * x / 1.25)) *
                                     (1 - std::cos(2 * std::numbers::pi * y / 1.25)) / 2;
    }
  }
  TerrainConfig terrain;
  terrain.type = TerrainConfig::Type::kHeightfield;
  terrain.grid = grid;
  terrain.size = {2.0 * half, 2.0 * half};
  return terrain;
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
