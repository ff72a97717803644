#include "sim/bullet/disturbance_schedule.h"

#include <cmath>
#include <numbers>

namespace wmr {

DisturbanceSchedule::DisturbanceSchedule(std::vector<DisturbanceConfig> disturbances, double dt,
                                         std::uint64_t seed)
    : disturbances_(std::move(disturbances)),
      dt_(dt),
      random_(seed ^ 0x6469737475726273ULL),  // "disturbs": a stream of its own
      values_(disturbances_.size(), {0.0, 0.0, 0.0}),
      gusts_(disturbances_.size(), {0.0, 0.0, 0.0}),
      started_(disturbances_.size(), false) {}

double DisturbanceSchedule::standard_normal() {
  // Box-Muller on two 53-bit uniforms; u1 in (0, 1] keeps the logarithm finite.
  const double scale = 1.0 / 9007199254740992.0;  // 2^-53
  const double u1 = (static_cast<double>(random_() >> 11) + 1.0) * scale;
  const double u2 = static_cast<double>(random_() >> 11) * scale;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

void DisturbanceSchedule::update(long step) {
  const double t = static_cast<double>(step) * dt_;
  for (std::size_t i = 0; i < disturbances_.size(); ++i) {
    const DisturbanceConfig& d = disturbances_[i];
    // Active on the steps that start in [start, start + duration), to half a step.
    const bool active = t >= d.start - 0.5 * dt_ && t < d.start + d.duration - 0.5 * dt_;
    if (d.type != DisturbanceConfig::Type::kRandomForce) {
      values_[i] = active ? d.value : std::array<double, 3>{0.0, 0.0, 0.0};
      continue;
    }
    if (!active) {
      values_[i] = {0.0, 0.0, 0.0};
      continue;
    }
    const double keep = std::exp(-dt_ / d.correlation_time);
    const double spread = std::sqrt(1.0 - keep * keep);
    for (std::size_t axis = 0; axis < 3; ++axis) {
      double& x = gusts_[i][axis];
      const double n = standard_normal();
      x = started_[i] ? x * keep + d.stddev[axis] * spread * n : d.stddev[axis] * n;
    }
    started_[i] = true;
    values_[i] = gusts_[i];
  }
}

}  // namespace wmr
