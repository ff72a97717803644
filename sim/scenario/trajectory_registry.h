#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "controller/path_parameters.h"
#include "controller/pose.h"
#include "controller/reference_trajectory.h"
#include "sim/scenario/name_registry.h"
#include "sim/scenario/schema.h"

namespace wmr {

/// A reference path a scenario can name in `trajectory.type`.
struct TrajectoryEntry {
  std::string name;                         // trajectory.type
  std::string doc;                          // one line, for the reference
  std::vector<ParameterSchema> parameters;  // its trajectory keys besides type and start
  // Builds the reference from its start pose and validated parameters.
  std::function<std::unique_ptr<ReferenceTrajectory>(const Pose2& start,
                                                     const PathParameters& parameters)>
      make;
  // Time [s] after which the reference repeats its speeds (0: they never change), so
  // that the peaks found within it hold for any duration; a path that ends returns its
  // end, so that the whole of it is checked.
  std::function<double(const PathParameters& parameters)> repeat_period;
  // For a path that ends (drawn through samples or waypoints): the time [s] at which it
  // does. The loader refuses a longer duration, at the key `end_key`. Empty: endless.
  std::function<double(const PathParameters& parameters)> end_time{};
  std::string end_key{};
  // Checks of the path the validated keys make, beyond each key's own (samples of a
  // path that stops or reverses); throws InputError. Empty: none.
  std::function<void(const PathParameters& parameters)> check{};
  // Whether the path is placed by `start` (false: its keys hold world coordinates, and
  // `start` is not one of its keys).
  bool uses_start{true};
};

using TrajectoryRegistry = NameRegistry<TrajectoryEntry>;

/// The registry every scenario is loaded against, holding the built-in paths
/// (sim/scenario/builtin_trajectories.cc) from its first use.
TrajectoryRegistry& trajectory_registry();

}  // namespace wmr
