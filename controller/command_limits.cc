#include "controller/command_limits.h"

#include <algorithm>
#include <cmath>

namespace wmr {

BodyVelocity saturate(const BodyVelocity& command, const CommandLimits& limits) {
  return {std::clamp(command.v, -limits.v_max, limits.v_max),
          std::clamp(command.w, -limits.w_max, limits.w_max)};
}

bool within_limits(const BodyVelocity& command, const CommandLimits& limits) {
  return std::abs(command.v) <= limits.v_max && std::abs(command.w) <= limits.w_max;
}

}  // namespace wmr
