#include "sim/run/command_channel.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace wmr {

CommandChannel::CommandChannel(const CommunicationConfig& config, double dt, std::uint64_t seed)
    : delay_steps_(std::lround(config.delay / dt)),
      drop_probability_(config.drop_probability),
      random_(seed) {
  if (!(dt > 0.0) || !(config.delay >= 0.0) || !(config.drop_probability >= 0.0) ||
      !(config.drop_probability < 1.0)) {
    throw std::invalid_argument(
        "communication: need delay >= 0 and 0 <= drop_probability < 1 (got " +
        std::to_string(config.delay) + ", " + std::to_string(config.drop_probability) + ")");
  }
}

bool CommandChannel::send(long step, const WheelSpeeds& setpoints) {
  if (drop_probability_ > 0.0) {
    const double u = static_cast<double>(random_() >> 11) * 0x1.0p-53;
    if (u < drop_probability_) {
      ++dropped_;
      return false;
    }
  }
  in_flight_.push_back({step + delay_steps_, setpoints});
  return true;
}

std::optional<WheelSpeeds> CommandChannel::receive(long step) {
  std::optional<WheelSpeeds> arrived;
  while (!in_flight_.empty() && in_flight_.front().arrival <= step) {
    arrived = in_flight_.front().setpoints;
    in_flight_.pop_front();
  }
  return arrived;
}

}  // namespace wmr
