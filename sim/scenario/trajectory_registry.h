#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "controller/parameter_values.h"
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
                                                     const ParameterValues& parameters)>
      make;
  // Time [s] after which the reference repeats its speeds (0: they never change), so
  // that the peaks found within it hold for any duration.
  std::function<double(const ParameterValues& parameters)> repeat_period;
};

using TrajectoryRegistry = NameRegistry<TrajectoryEntry>;

/// The registry every scenario is loaded against, holding the built-in paths
/// (sim/scenario/builtin_trajectories.cc) from its first use.
TrajectoryRegistry& trajectory_registry();

}  // namespace wmr
