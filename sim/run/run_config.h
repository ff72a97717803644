#pragma once

#include <cstdint>
#include <optional>

#include "controller/command_limits.h"
#include "controller/pose.h"
#include "controller/rate_limiter.h"
#include "sim/run/command_channel.h"
#include "sim/run/encoder_model.h"
#include "sim/run/metrics_config.h"

namespace wmr {

/// Which pose the controller is fed.
enum class FeedbackSource { kGroundTruth, kOdometry };

/// Everything the run loop needs besides its plant, controller and reference: plain
/// data, filled from a scenario (sim/scenario/) or by hand in tests.
struct RunConfig {
  double dt{0.001};                         // physics step [s], > 0
  double duration{0.0};                     // simulated time [s], >= dt
  double control_period{0.1};               // h [s], a positive multiple of dt (paper: 0.1)
  CommandLimits limits;                     // paper section 3: 1.5 m/s, 1.5 rad/s
  CommandRateLimits rate_limits;            // acceleration and jerk; none by default
  std::optional<double> wheel_speed_limit;  // [rad/s]; unset: none (the paper limits only v, w)
  double wheel_radius{0.0};                 // nominal drive-wheel radius r [m], > 0
  double track_width{0.0};                  // nominal distance b between the wheels [m], > 0
  Pose2 initial_pose;                       // where odometry starts [m, m, rad]
  FeedbackSource feedback{FeedbackSource::kOdometry};
  EncoderConfig encoders;
  CommunicationConfig communication;  // delay and loss between controller and drivers
  std::uint64_t seed{0};              // seeds the encoders' fault streams and the command losses
};

/// Physics steps in the duration: round(duration / dt).
long total_steps(const RunConfig& config);
/// Physics steps per control period: round(period / dt).
long steps_per_control_period(const RunConfig& config);

}  // namespace wmr
