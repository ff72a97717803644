#pragma once

#include <string_view>

// Installed for plugins (controller/plugin/wmrsim/controller_plugin.h): it includes its
// siblings by file name, so that they resolve the same in the source and the install
// tree, and nothing beyond the standard library.
#include "body_velocity.h"
#include "pose.h"
#include "reference_sample.h"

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
/// Not thread-safe: one instance per run. Its layout is part of the controller plugin
/// ABI (WMRSIM_CONTROLLER_PLUGIN_ABI_VERSION): a changed member bumps the version.
class TrackingController {
 public:
  virtual ~TrackingController() = default;

  virtual ControllerOutput update(const ReferenceSample& reference, const Pose2& pose) = 0;
  virtual void reset() = 0;
  virtual std::string_view name() const = 0;
};

}  // namespace wmr
