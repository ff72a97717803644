#include "sim/outputs/log_columns.h"

#include <cmath>
#include <iterator>

#include "controller/angle.h"
#include "sim/plant/plant.h"

namespace wmr {
namespace {

// In log order; each reader sees one record (its plant state through r.plant).
constexpr LogColumn kColumns[] = {
    {"t", "s", "time of the record", [](const StepRecord& r) { return r.t; }},
    {"x", "m", "ground-truth x of the axle centre",
     [](const StepRecord& r) { return r.plant->pose.x; }},
    {"y", "m", "ground-truth y of the axle centre",
     [](const StepRecord& r) { return r.plant->pose.y; }},
    {"theta", "rad", "ground-truth heading",
     [](const StepRecord& r) { return wrap_angle(r.plant->pose.theta); }},
    {"x_odom", "m", "encoder odometry x (the feedback in odometry mode)",
     [](const StepRecord& r) { return r.odometry.x; }},
    {"y_odom", "m", "encoder odometry y", [](const StepRecord& r) { return r.odometry.y; }},
    {"theta_odom", "rad", "encoder odometry heading",
     [](const StepRecord& r) { return wrap_angle(r.odometry.theta); }},
    {"x_ref", "m", "reference x", [](const StepRecord& r) { return r.reference().pose.x; }},
    {"y_ref", "m", "reference y", [](const StepRecord& r) { return r.reference().pose.y; }},
    {"theta_ref", "rad", "reference heading",
     [](const StepRecord& r) { return r.reference().pose.theta; }},
    {"v_ref", "m/s", "reference forward velocity",
     [](const StepRecord& r) { return r.reference().u_r; }},
    {"w_ref", "rad/s", "reference yaw rate", [](const StepRecord& r) { return r.reference().w_r; }},
    {"v_cmd", "m/s", "forward velocity sent to the wheels, after the limits",
     [](const StepRecord& r) { return r.command.v; }},
    {"w_cmd", "rad/s", "yaw rate sent to the wheels, after the limits",
     [](const StepRecord& r) { return r.command.w; }},
    {"v", "m/s", "true forward velocity of the axle centre, body frame",
     [](const StepRecord& r) { return r.plant->v; }},
    {"w", "rad/s", "true yaw rate", [](const StepRecord& r) { return r.plant->w; }},
    {"e_x", "m", "tracking error of the ground truth along the robot's heading",
     [](const StepRecord& r) { return r.error().x_e; }},
    {"e_y", "m", "tracking error of the ground truth across the robot's heading",
     [](const StepRecord& r) { return r.error().y_e; }},
    {"e_theta", "rad", "heading error of the ground truth",
     [](const StepRecord& r) { return r.error().phi_e; }},
    {"s1", "-", "the law's first sliding surface (0 for laws without one)",
     [](const StepRecord& r) { return r.control.s1; }},
    {"s2", "-", "the law's second sliding surface",
     [](const StepRecord& r) { return r.control.s2; }},
    {"wheel_w_l", "rad/s", "left drive-wheel speed",
     [](const StepRecord& r) { return r.plant->wheel_w_l; }},
    {"wheel_w_r", "rad/s", "right drive-wheel speed",
     [](const StepRecord& r) { return r.plant->wheel_w_r; }},
    {"torque_l", "N m", "joint torque on the left drive wheel",
     [](const StepRecord& r) { return r.plant->torque_l; }},
    {"torque_r", "N m", "joint torque on the right drive wheel",
     [](const StepRecord& r) { return r.plant->torque_r; }},
    {"slip_l", "-", "left longitudinal slip ratio (r w - v_x) / max(abs(r w), abs(v_x))",
     [](const StepRecord& r) { return r.plant->slip_l; }},
    {"slip_r", "-", "right longitudinal slip ratio",
     [](const StepRecord& r) { return r.plant->slip_r; }},
    {"v_lat", "m/s", "lateral velocity of the axle centre, body frame (0 without side slip)",
     [](const StepRecord& r) { return r.plant->v_lat; }},
    {"position_error", "m", "distance from the reference point to the ground truth",
     [](const StepRecord& r) {
       return std::hypot(r.reference().pose.x - r.plant->pose.x,
                         r.reference().pose.y - r.plant->pose.y);
     }},
    {"odometry_drift", "m", "distance from the odometry pose to the ground truth",
     [](const StepRecord& r) {
       return std::hypot(r.odometry.x - r.plant->pose.x, r.odometry.y - r.plant->pose.y);
     }},
    {"wheel_setpoint_l", "rad/s", "left wheel-speed set-point held by the driver",
     [](const StepRecord& r) { return r.setpoints.left; }},
    {"wheel_setpoint_r", "rad/s", "right wheel-speed set-point",
     [](const StepRecord& r) { return r.setpoints.right; }},
    {"v_law", "m/s", "the law's forward velocity before the limits",
     [](const StepRecord& r) { return r.control.command.v; }},
    {"w_law", "rad/s", "the law's yaw rate before the limits",
     [](const StepRecord& r) { return r.control.command.w; }},
    {"denominator_guarded", "-", "1 when the law guarded a near-zero denominator this period",
     [](const StepRecord& r) { return r.control.denominator_guarded ? 1.0 : 0.0; }},
    {"normal_force_l", "N", "ground normal force on the left drive wheel",
     [](const StepRecord& r) { return r.plant->normal_force_l; }},
    {"normal_force_r", "N", "ground normal force on the right drive wheel",
     [](const StepRecord& r) { return r.plant->normal_force_r; }},
    {"normal_force_caster", "N", "ground normal force on the casters",
     [](const StepRecord& r) { return r.plant->normal_force_caster; }},
    {"motor_current_l", "A", "left armature current",
     [](const StepRecord& r) { return r.plant->motor_current_l; }},
    {"motor_current_r", "A", "right armature current",
     [](const StepRecord& r) { return r.plant->motor_current_r; }},
    {"motor_voltage_l", "V", "left armature voltage",
     [](const StepRecord& r) { return r.plant->motor_voltage_l; }},
    {"motor_voltage_r", "V", "right armature voltage",
     [](const StepRecord& r) { return r.plant->motor_voltage_r; }},
    {"tilt", "rad", "angle between the body's z axis and the world's",
     [](const StepRecord& r) { return r.plant->tilt; }},
    {"z", "m", "height of the axle centre's ground point",
     [](const StepRecord& r) { return r.plant->z; }},
    {"roll", "rad", "roll of the base (REP-103)",
     [](const StepRecord& r) { return r.plant->roll; }},
    {"pitch", "rad", "pitch of the base, nose up < 0",
     [](const StepRecord& r) { return r.plant->pitch; }},
    {"disturbance_fx", "N", "disturbance force applied, world x",
     [](const StepRecord& r) { return r.plant->disturbance_force[0]; }},
    {"disturbance_fy", "N", "disturbance force, world y",
     [](const StepRecord& r) { return r.plant->disturbance_force[1]; }},
    {"disturbance_fz", "N", "disturbance force, world z",
     [](const StepRecord& r) { return r.plant->disturbance_force[2]; }},
    {"disturbance_tx", "N m", "disturbance torque applied, world x",
     [](const StepRecord& r) { return r.plant->disturbance_torque[0]; }},
    {"disturbance_ty", "N m", "disturbance torque, world y",
     [](const StepRecord& r) { return r.plant->disturbance_torque[1]; }},
    {"disturbance_tz", "N m", "disturbance torque, world z",
     [](const StepRecord& r) { return r.plant->disturbance_torque[2]; }},
};
static_assert(std::size(kColumns) == kLogColumns, "kLogColumns must count kColumns");

}  // namespace

const std::array<LogColumn, kLogColumns>& log_columns() {
  static const std::array<LogColumn, kLogColumns> columns = std::to_array(kColumns);
  return columns;
}

const std::string& log_header() {
  static const std::string header = [] {
    std::string text;
    for (const LogColumn& c : log_columns()) text.append(text.empty() ? "" : ",").append(c.name);
    return text;
  }();
  return header;
}

std::array<double, kLogColumns> log_row(const StepRecord& record) {
  std::array<double, kLogColumns> row;
  for (std::size_t c = 0; c < kLogColumns; ++c) row[c] = kColumns[c].value(record);
  return row;
}

std::string log_columns_markdown() {
  std::string md = "| column | unit | meaning |\n|---|---|---|\n";
  for (const LogColumn& c : log_columns()) {
    md += std::string("| `") + c.name + "` | " + c.unit + " | " + c.meaning + " |\n";
  }
  return md;
}

}  // namespace wmr
