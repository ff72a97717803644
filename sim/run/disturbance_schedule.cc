#include "sim/run/disturbance_schedule.h"

#include <cmath>

#include "sim/run/portable_random.h"

namespace wmr {

DisturbanceSchedule::DisturbanceSchedule(std::vector<DisturbanceConfig> disturbances, double dt,
                                         std::uint64_t seed)
    : disturbances_(std::move(disturbances)),
      dt_(dt),
      random_(seed ^ 0x6469737475726273ULL),  // "disturbs": a stream of its own
      values_(disturbances_.size(), {0.0, 0.0, 0.0}),
      gusts_(disturbances_.size(), {0.0, 0.0, 0.0}),
      started_(disturbances_.size(), false) {}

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
      const double n = standard_normal(random_);
      x = started_[i] ? x * keep + d.stddev[axis] * spread * n : d.stddev[axis] * n;
    }
    started_[i] = true;
    values_[i] = gusts_[i];
  }
}

}  // namespace wmr
