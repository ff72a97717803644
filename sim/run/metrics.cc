#include "sim/run/metrics.h"

namespace wmr {

std::vector<std::pair<std::string_view, double>> metric_values(const Metrics& m) {
  return {{"rms_position_error_m", m.rms_position_error_m},
          {"max_position_error_m", m.max_position_error_m},
          {"final_position_error_m", m.final_position_error_m},
          {"rms_heading_error_rad", m.rms_heading_error_rad},
          {"max_heading_error_rad", m.max_heading_error_rad},
          {"final_heading_error_rad", m.final_heading_error_rad},
          {"settling_time_s", m.settling_time_s},
          {"max_lateral_velocity_mps", m.max_lateral_velocity_mps},
          {"max_slip_ratio", m.max_slip_ratio},
          {"odometry_drift_m", m.odometry_drift_m},
          {"max_odometry_drift_m", m.max_odometry_drift_m},
          {"odometry_drift_floor_m", m.odometry_drift_floor_m},
          {"control_total_variation", m.control_total_variation},
          {"saturated_steps", m.saturated_steps},
          {"guarded_denominator_steps", m.guarded_denominator_steps},
          {"max_motor_current_a", m.max_motor_current_a},
          {"max_wheel_torque_nm", m.max_wheel_torque_nm}};
}

const std::vector<std::string>& metric_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& [name, value] : metric_values(Metrics{})) out.emplace_back(name);
    return out;
  }();
  return names;
}

}  // namespace wmr
