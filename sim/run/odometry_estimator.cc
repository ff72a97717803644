#include "sim/run/odometry_estimator.h"

#include "sim/plant/plant.h"

namespace wmr {

OdometryEstimator::OdometryEstimator(EncoderModel left, EncoderModel right,
                                     const DifferentialDrive& drive, const Pose2& initial_pose,
                                     const PlantState& initial_state)
    : left_(std::move(left)),
      right_(std::move(right)),
      odometry_(drive, initial_pose, OdometryIntegration::kExactArc),
      last_left_(left_.read(initial_state.wheel_angle_l)),
      last_right_(right_.read(initial_state.wheel_angle_r)) {}

const Pose2& OdometryEstimator::update(const PlantState& state) {
  const std::int64_t left = left_.read(state.wheel_angle_l);
  const std::int64_t right = right_.read(state.wheel_angle_r);
  odometry_.update(left_.counts_to_angle(left - last_left_),
                   right_.counts_to_angle(right - last_right_));
  last_left_ = left;
  last_right_ = right;
  return odometry_.pose();
}

}  // namespace wmr
