#pragma once

// The shipped robots as the planar reference model sees them: each link's mass, COM and
// yaw inertia as the URDF places it, and the wheel and caster contacts, written out by hand
// from robots/ (the arithmetic in planar_robots.cc), not read through wmrsim's loader.

#include <vector>

#include "tests/validation/planar_coulomb_model.h"

namespace wmr::validation {

// One rigid link as the URDF places it with every joint at zero, in base_link axes.
struct Link {
  const char* name;
  double mass;         // [kg]
  double x;            // link COM from the reference point [m]
  double y;            // [m]
  double height;       // link COM above the ground [m]
  double yaw_inertia;  // the link's izz about its own COM [kg m^2]
};

struct RobotEntry {
  const char* name{""};
  std::vector<Link> links;
  std::vector<DriveWheel> wheels;
  std::vector<Caster> casters;
};

/// robots/paper_wmr/paper_wmr.urdf; the reference point is the axle centre.
RobotEntry paper_wmr();
/// robots/skid_steer/urdf/skid_steer.urdf; the reference point is the body centre.
RobotEntry skid_steer();
/// The totals of the links (mass, COM, its height, yaw inertia about it) on ground `mu`.
PlanarRobot planar_robot(const RobotEntry& entry, double mu);

}  // namespace wmr::validation
