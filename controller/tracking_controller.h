#pragma once

#include <string_view>

#include "controller/command_limits.h"
#include "controller/pose.h"
#include "controller/reference_trajectory.h"

namespace wmr {

/// What a tracking law returns at one control step.
struct ControllerOutput {
  BodyVelocity command;             // the law's (unsaturated) command
  double s1{0.0};                   // first sliding surface (0 for laws without one)
  double s2{0.0};                   // second sliding surface (0 for laws without one)
  bool denominator_guarded{false};  // true when a singular denominator was clamped
};

/// A trajectory-tracking law, called once per control period with the reference and
/// the estimated robot pose. Implementations may keep state between calls (e.g. the
/// previous command for a backward difference); `reset` forgets it.
/// Not thread-safe: one instance per run.
class TrackingController {
 public:
  virtual ~TrackingController() = default;

  virtual ControllerOutput update(const ReferenceSample& reference, const Pose2& pose) = 0;
  virtual void reset() = 0;
  virtual std::string_view name() const = 0;
};

}  // namespace wmr
