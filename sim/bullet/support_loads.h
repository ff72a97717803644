#pragma once

#include <string>
#include <vector>

#include "sim/bullet/ground_world.h"
#include "sim/bullet/urdf_multibody_builder.h"
#include "sim/bullet/wheel_actuation.h"

namespace wmr {

/// A link other than a drive wheel that the robot rests on (a caster) and its load.
struct SupportLoad {
  std::string link;   // the URDF link
  double force{0.0};  // vertical [N]
};

/// How the robot's weight is shared among what touches the ground, from the contact
/// impulses of the last step (after settling: the static split).
struct SupportLoads {
  double drive_wheels{0.0};         // all drive wheels together [N]
  std::vector<SupportLoad> others;  // every other link touching the ground, by name
  /// The drive wheels' load on a rigid chassis over evenly stiff supports at the same
  /// contacts: the least-norm N_k = a + b . p_k with sum N_k = W, sum N_k p_k = W c (c the
  /// centre of mass; with three supports the only static split) [N]; the measured total
  /// when the supports lie on one line. A drive wheel off the ground counts as a support
  /// under its hub.
  double drive_wheels_rigid{0.0};
};

/// Reads the split; `wheels` are the drive wheels.
SupportLoads read_support_loads(const UrdfMultibody& robot, const GroundWorld& world,
                                const std::vector<DrivenWheel>& wheels);

}  // namespace wmr
