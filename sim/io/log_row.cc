#include "sim/io/log_row.h"

#include <cmath>

#include "controller/angle.h"

namespace wmr {

const std::array<const char*, kLogColumns>& log_column_names() {
  static const std::array<const char*, kLogColumns> names{"t",
                                                          "x",
                                                          "y",
                                                          "theta",
                                                          "x_odom",
                                                          "y_odom",
                                                          "theta_odom",
                                                          "x_ref",
                                                          "y_ref",
                                                          "theta_ref",
                                                          "v_ref",
                                                          "w_ref",
                                                          "v_cmd",
                                                          "w_cmd",
                                                          "v",
                                                          "w",
                                                          "e_x",
                                                          "e_y",
                                                          "e_theta",
                                                          "s1",
                                                          "s2",
                                                          "wheel_w_l",
                                                          "wheel_w_r",
                                                          "torque_l",
                                                          "torque_r",
                                                          "slip_l",
                                                          "slip_r",
                                                          "v_lat",
                                                          "position_error",
                                                          "odometry_drift",
                                                          "wheel_setpoint_l",
                                                          "wheel_setpoint_r",
                                                          "v_law",
                                                          "w_law",
                                                          "denominator_guarded",
                                                          "normal_force_l",
                                                          "normal_force_r",
                                                          "normal_force_caster",
                                                          "motor_current_l",
                                                          "motor_current_r",
                                                          "motor_voltage_l",
                                                          "motor_voltage_r",
                                                          "tilt",
                                                          "z",
                                                          "roll",
                                                          "pitch",
                                                          "disturbance_fx",
                                                          "disturbance_fy",
                                                          "disturbance_fz",
                                                          "disturbance_tx",
                                                          "disturbance_ty",
                                                          "disturbance_tz"};
  return names;
}

const std::string& log_header() {
  static const std::string header = [] {
    std::string text;
    for (const char* name : log_column_names()) text.append(text.empty() ? "" : ",").append(name);
    return text;
  }();
  return header;
}

std::array<double, kLogColumns> log_row(const StepRecord& r) {
  const PlantState& s = *r.plant;
  return {r.t,
          s.pose.x,
          s.pose.y,
          wrap_angle(s.pose.theta),
          r.odometry.x,
          r.odometry.y,
          wrap_angle(r.odometry.theta),
          r.reference().pose.x,
          r.reference().pose.y,
          r.reference().pose.theta,
          r.reference().u_r,
          r.reference().w_r,
          r.command.v,
          r.command.w,
          s.v,
          s.w,
          r.error().x_e,
          r.error().y_e,
          r.error().phi_e,
          r.control.s1,
          r.control.s2,
          s.wheel_w_l,
          s.wheel_w_r,
          s.torque_l,
          s.torque_r,
          s.slip_l,
          s.slip_r,
          s.v_lat,
          std::hypot(r.reference().pose.x - s.pose.x, r.reference().pose.y - s.pose.y),
          std::hypot(r.odometry.x - s.pose.x, r.odometry.y - s.pose.y),
          r.setpoints.left,
          r.setpoints.right,
          r.control.command.v,
          r.control.command.w,
          (r.control.denominator_guarded ? 1.0 : 0.0),
          s.normal_force_l,
          s.normal_force_r,
          s.normal_force_caster,
          s.motor_current_l,
          s.motor_current_r,
          s.motor_voltage_l,
          s.motor_voltage_r,
          s.tilt,
          s.z,
          s.roll,
          s.pitch,
          s.disturbance_force[0],
          s.disturbance_force[1],
          s.disturbance_force[2],
          s.disturbance_torque[0],
          s.disturbance_torque[1],
          s.disturbance_torque[2]};
}

}  // namespace wmr
