#include "sim/run/divergence_monitor.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "sim/plant/plant.h"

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

/// "flips between +330 and -306" when the speeds differ in sign, else
/// "alternates between 17 and 23".
std::string chatter_text(const char* wheel, double before, double after) {
  const bool flips = before * after < 0.0;
  std::ostringstream out;
  out << wheel << " wheel speed chatters: " << (flips ? "flips" : "alternates") << " between "
      << std::setprecision(4) << (flips ? std::showpos : std::noshowpos) << before << " and "
      << after << std::noshowpos
      << " rad/s step to step (an unstable motor loop; lower physics.dt or the motor gains)";
  return out.str();
}

}  // namespace

bool DivergenceMonitor::ChatterTracker::update(double wheel_speed) {
  if (!has_speed) {
    has_speed = true;
    speed = wheel_speed;
    return false;
  }
  const double delta = wheel_speed - speed;
  const double threshold = std::max(
      kChatterMinChange, kChatterRelativeChange * std::max(std::abs(wheel_speed), std::abs(speed)));
  const bool large = std::abs(delta) > threshold;
  const bool reverses = has_change && large && change_large && delta * change < 0.0;
  reversals = reverses ? reversals + 1 : 0;
  has_change = true;
  change = delta;
  change_large = large;
  before = speed;
  speed = wheel_speed;
  return reversals >= kChatterSteps;
}

DivergenceMonitor::DivergenceMonitor(double dt) : dt_(dt) {}

std::optional<std::string> DivergenceMonitor::check(const PlantState& state, long step) {
  // The message is built only for a step that diverged: this runs every physics step.
  const auto diverged = [&](const auto&... what) {
    std::ostringstream text;
    text << "step " << step << " (t = " << static_cast<double>(step) * dt_ << " s): ";
    (text << ... << what);
    return std::optional<std::string>(text.str());
  };
  if (const char* name = first_non_finite(state)) return diverged(name, " is not finite");
  if (state.tilt > kMaxTilt) {
    return diverged("tilt ", state.tilt * 180.0 / 3.141592653589793, " deg exceeds 45 deg");
  }
  const bool chatter_l = chatter_l_.update(state.wheel_w_l);
  const bool chatter_r = chatter_r_.update(state.wheel_w_r);
  if (chatter_l || chatter_r) {
    const ChatterTracker& wheel = chatter_l ? chatter_l_ : chatter_r_;
    return diverged(chatter_text(chatter_l ? "left" : "right", wheel.before, wheel.speed));
  }
  airborne_steps_ = (!state.contact_l && !state.contact_r) ? airborne_steps_ + 1 : 0;
  if (static_cast<double>(airborne_steps_) * dt_ >= kMaxAirborneTime) {
    return diverged("both drive wheels off the ground for ", kMaxAirborneTime, " s");
  }
  return std::nullopt;
}

}  // namespace wmr
