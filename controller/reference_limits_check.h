#pragma once

#include "controller/command_limits.h"
#include "controller/reference_trajectory.h"

namespace wmr {

/// The largest reference speeds met over a sampled interval.
struct ReferencePeaks {
  double u_r_max{0.0};  // max |u_r| [m/s]
  double w_r_max{0.0};  // max |w_r| [rad/s]
  double t_u_max{0.0};  // time of the speed peak [s]
  double t_w_max{0.0};  // time of the turn-rate peak [s]
};

/// Samples the reference on [0, duration] every `step` seconds (both ends included)
/// and returns its peak speeds. REQUIRES: duration >= 0, step > 0.
ReferencePeaks reference_peaks(const ReferenceTrajectory& reference, double duration, double step);

/// True when the peaks fit inside the command limits: a reference the robot may not
/// follow at all cannot be tracked to zero error.
bool reference_within_limits(const ReferencePeaks& peaks, const CommandLimits& limits);

}  // namespace wmr
