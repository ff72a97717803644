#include "sim/run/divergence_monitor.h"

#include <cmath>
#include <sstream>

namespace wmr {
namespace {

/// The first non-finite field, by name, or nullptr.
const char* first_non_finite(const PlantState& s) {
  const std::pair<const char*, double> fields[] = {{"x", s.pose.x},
                                                   {"y", s.pose.y},
                                                   {"theta", s.pose.theta},
                                                   {"v", s.v},
                                                   {"w", s.w},
                                                   {"v_lat", s.v_lat},
                                                   {"wheel_w_l", s.wheel_w_l},
                                                   {"wheel_w_r", s.wheel_w_r},
                                                   {"torque_l", s.torque_l},
                                                   {"torque_r", s.torque_r},
                                                   {"tilt", s.tilt}};
  for (const auto& [name, value] : fields) {
    if (!std::isfinite(value)) return name;
  }
  return nullptr;
}

}  // namespace

DivergenceMonitor::DivergenceMonitor(double dt) : dt_(dt) {}

std::optional<std::string> DivergenceMonitor::check(const PlantState& state, long step) {
  std::ostringstream why;
  why << "step " << step << " (t = " << static_cast<double>(step) * dt_ << " s): ";
  if (const char* name = first_non_finite(state)) {
    why << name << " is not finite";
    return why.str();
  }
  if (state.tilt > kMaxTilt) {
    why << "tilt " << state.tilt * 180.0 / 3.141592653589793 << " deg exceeds 45 deg";
    return why.str();
  }
  airborne_steps_ = (!state.contact_l && !state.contact_r) ? airborne_steps_ + 1 : 0;
  if (static_cast<double>(airborne_steps_) * dt_ >= kMaxAirborneTime) {
    why << "both drive wheels off the ground for " << kMaxAirborneTime << " s";
    return why.str();
  }
  return std::nullopt;
}

}  // namespace wmr
