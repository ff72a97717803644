#pragma once

#include <cstdint>

#include "controller/odometry.h"
#include "sim/run/encoder_model.h"

namespace wmr {

struct PlantState;

/// Encoder odometry as a robot computes it: reads both wheel encoders at the control
/// period and integrates the count differences as exact arcs (controller/odometry.h)
/// with the nominal wheel radius and track width.
class OdometryEstimator {
 public:
  OdometryEstimator(EncoderModel left, EncoderModel right, const DifferentialDrive& drive,
                    const Pose2& initial_pose, const PlantState& initial_state);

  /// Reads the encoders against the plant's true wheel angles; returns the new pose.
  const Pose2& update(const PlantState& state);

  const Pose2& pose() const { return odometry_.pose(); }

 private:
  EncoderModel left_;
  EncoderModel right_;
  WheelOdometry odometry_;
  std::int64_t last_left_;   // [counts]
  std::int64_t last_right_;  // [counts]
};

}  // namespace wmr
