#pragma once

// Shared set-up for the physics plant tests: the paper robot as a Scenario.

#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/physics_plant.h"
#include "sim/scenario.h"

namespace wmr::physics_test {

inline constexpr double kGravity = 9.81;  // [m/s^2], as GroundWorld uses

inline const char* paper_urdf_path() { return WMRSIM_SOURCE_DIR "/robots/paper_wmr/paper_wmr.urdf"; }

/// The paper robot's model, read straight from the URDF (numbers from the URDF header
/// comment and paper section 3), so these tests do not depend on the scenario loader.
inline RobotModel paper_robot() {
  RobotModel robot;
  robot.source = paper_urdf_path();
  robot.urdf = urdf::parseURDFFile(robot.source.string());
  if (!robot.urdf) throw std::runtime_error("cannot parse " + robot.source.string());
  robot.name = robot.urdf->getName();
  robot.wheel_radius = 0.085;  // [m]
  robot.track_width = 0.504;   // [m]
  robot.total_mass = 34.0;     // [kg]
  robot.centre_of_mass = Eigen::Vector3d(0.14, 0.0, 0.0);
  return robot;
}

/// A physics scenario on uniform ground of friction `mu`, robot at rest at the origin.
inline Scenario paper_scenario(double mu = 0.9) {
  Scenario scenario;
  scenario.robot = paper_robot();
  scenario.drive_joints = scenario.robot.drive_joints;
  scenario.physics.dt = 0.001;
  scenario.physics.ground_friction = mu;
  return scenario;
}

/// Steps `plant` for `seconds` of simulated time.
inline void run_for(PhysicsPlant& plant, double seconds) {
  const long steps = std::lround(seconds / plant.dt());
  for (long i = 0; i < steps; ++i) plant.step();
}

}  // namespace wmr::physics_test
