#pragma once

#include <memory>

#include "controller/reference_trajectory.h"
#include "sim/scenario.h"

namespace wmr {

/// The reference trajectory a validated scenario asks for.
std::unique_ptr<ReferenceTrajectory> make_reference_trajectory(const TrajectoryConfig& config);

}  // namespace wmr
