#include "tools/report/metric_direction.h"

#include <cstdio>
#include <map>
#include <string>

namespace wmr {

namespace {

// Regression floors by kind of quantity (regression_floors_text() says them).
constexpr double kCountFloor = 2.0;       // [steps]: one step more is a rounding of timing
constexpr double kLengthFloor = 1e-3;     // [m]
constexpr double kAngleFloor = 1e-3;      // [rad]
constexpr double kTimeFloor = 0.1;        // [s]: the paper's control period (h = 100 ms)
constexpr double kSpeedFloor = 1e-3;      // [m/s]
constexpr double kSlipFloor = 1e-3;       // [1]: 0.1 % of slip
constexpr double kVariationFloor = 1e-2;  // [m/s + rad/s] summed over the run
constexpr double kNoFloor = 0.0;          // neutral: never a regression anyway

}  // namespace

MetricJudgement metric_judgement(std::string_view metric) {
  using enum MetricDirection;
  // "Same" floors: well below what a reviewer would call a change, well above the rounding
  // of the printed figures: 0.1 mm, 0.1 mrad, 1 ms, 0.1 mm/s, 1e-4 of slip; step counts
  // are integers (a floor of 0.5 means any changed count). Regression floors are coarser.
  static const std::map<std::string, MetricJudgement, std::less<>> judgements{
      {"rms_position_error_m", {kLowerIsBetter, 1e-4, kLengthFloor}},
      {"max_position_error_m", {kLowerIsBetter, 1e-4, kLengthFloor}},
      {"final_position_error_m", {kLowerIsBetter, 1e-4, kLengthFloor}},
      {"rms_heading_error_rad", {kLowerIsBetter, 1e-4, kAngleFloor}},
      {"max_heading_error_rad", {kLowerIsBetter, 1e-4, kAngleFloor}},
      {"final_heading_error_rad", {kLowerIsBetter, 1e-4, kAngleFloor}},
      {"settling_time_s", {kLowerIsBetter, 1e-3, kTimeFloor}},
      {"max_lateral_velocity_mps", {kLowerIsBetter, 1e-4, kSpeedFloor}},
      {"max_slip_ratio", {kLowerIsBetter, 1e-4, kSlipFloor}},
      {"odometry_drift_m", {kLowerIsBetter, 1e-4, kLengthFloor}},
      {"max_odometry_drift_m", {kLowerIsBetter, 1e-4, kLengthFloor}},
      {"odometry_drift_floor_m", {kLowerIsBetter, 1e-4, kLengthFloor}},
      {"control_total_variation", {kLowerIsBetter, 1e-3, kVariationFloor}},
      {"saturated_steps", {kLowerIsBetter, 0.5, kCountFloor}},
      {"guarded_denominator_steps", {kLowerIsBetter, 0.5, kCountFloor}},
      {"max_motor_current_a", {kNeutral, 1e-3, kNoFloor}},
      {"max_wheel_torque_nm", {kNeutral, 1e-4, kNoFloor}},
  };
  const auto found = judgements.find(metric);
  return found == judgements.end() ? MetricJudgement{} : found->second;
}

const char* regression_floors_text() {
  static const std::string text = [] {
    char buffer[256];
    std::snprintf(buffer, sizeof buffer,
                  "%g steps for counts, %g mm for lengths, %g mrad for angles, %g s for times, "
                  "%g mm/s for speeds, %g for the slip ratio, %g for control_total_variation",
                  kCountFloor, kLengthFloor * 1e3, kAngleFloor * 1e3, kTimeFloor, kSpeedFloor * 1e3,
                  kSlipFloor, kVariationFloor);
    return std::string(buffer);
  }();
  return text.c_str();
}

}  // namespace wmr
