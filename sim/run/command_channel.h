#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <random>

#include "controller/differential_drive.h"

namespace wmr {

/// The link between the controller and the wheel drivers, as the paper's 100 ms period
/// was chosen for: each command arrives `delay` after it was sent, or is lost.
struct CommunicationConfig {
  double delay{0.0};             // transport delay [s], >= 0, a multiple of physics.dt
  double drop_probability{0.0};  // chance that a command is lost [-], in [0, 1)
};

/// Carries wheel-speed set-points from the controller to the plant.
///
/// A command sent at step k reaches the plant at step k + round(delay / dt) (0: at once),
/// unless it is dropped (a seeded draw per command, u < drop_probability with u uniform on
/// [0, 1) from the top 53 bits of a 64-bit Mersenne Twister, the same on every standard
/// library). A dropped command never arrives: the drivers hold the last set-points that
/// did, as they would over an interrupted link. Commands arrive in the order sent.
class CommandChannel {
 public:
  /// REQUIRES: dt > 0, delay >= 0, 0 <= drop_probability < 1.
  CommandChannel(const CommunicationConfig& config, double dt, std::uint64_t seed);

  /// The controller sends `setpoints` at physics step `step`; false when it is lost.
  bool send(long step, const WheelSpeeds& setpoints);
  /// The set-points that arrive at `step` (the latest of those due), if any. Call once per
  /// step, in step order.
  std::optional<WheelSpeeds> receive(long step);

  long delay_steps() const { return delay_steps_; }
  long dropped() const { return dropped_; }  // commands lost so far

 private:
  struct InFlight {
    long arrival;  // physics step
    WheelSpeeds setpoints;
  };
  long delay_steps_;
  double drop_probability_;
  std::mt19937_64 random_;
  std::deque<InFlight> in_flight_;
  long dropped_{0};
};

}  // namespace wmr
