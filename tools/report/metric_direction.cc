#include "tools/report/metric_direction.h"

#include <map>
#include <string>

namespace wmr {

MetricJudgement metric_judgement(std::string_view metric) {
  using enum MetricDirection;
  // Floors: well below what a reviewer would call a change, well above the rounding of
  // the printed figures: 0.1 mm, 0.1 mrad, 1 ms, 0.1 mm/s, 1e-4 of slip; step counts are
  // integers (a floor of 0.5 means any changed count).
  static const std::map<std::string, MetricJudgement, std::less<>> judgements{
      {"rms_position_error_m", {kLowerIsBetter, 1e-4}},
      {"max_position_error_m", {kLowerIsBetter, 1e-4}},
      {"final_position_error_m", {kLowerIsBetter, 1e-4}},
      {"rms_heading_error_rad", {kLowerIsBetter, 1e-4}},
      {"max_heading_error_rad", {kLowerIsBetter, 1e-4}},
      {"final_heading_error_rad", {kLowerIsBetter, 1e-4}},
      {"settling_time_s", {kLowerIsBetter, 1e-3}},
      {"max_lateral_velocity_mps", {kLowerIsBetter, 1e-4}},
      {"max_slip_ratio", {kLowerIsBetter, 1e-4}},
      {"odometry_drift_m", {kLowerIsBetter, 1e-4}},
      {"max_odometry_drift_m", {kLowerIsBetter, 1e-4}},
      {"odometry_drift_floor_m", {kLowerIsBetter, 1e-4}},
      {"control_total_variation", {kLowerIsBetter, 1e-3}},
      {"saturated_steps", {kLowerIsBetter, 0.5}},
      {"guarded_denominator_steps", {kLowerIsBetter, 0.5}},
      {"max_motor_current_a", {kNeutral, 1e-3}},
      {"max_wheel_torque_nm", {kNeutral, 1e-4}},
  };
  const auto found = judgements.find(metric);
  return found == judgements.end() ? MetricJudgement{} : found->second;
}

}  // namespace wmr
