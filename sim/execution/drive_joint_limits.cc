#include "sim/execution/drive_joint_limits.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "sim/execution/plant_factory.h"
#include "sim/plant/plant.h"

namespace wmr {
namespace {

/// Three significant digits: a judgement, not a measurement.
std::string short_number(double value) {
  std::ostringstream text;
  text << std::setprecision(3) << value;
  return text.str();
}

/// The drive joint whose limit in `limits` is least (what the sizing took), or "".
std::string least_joint(const RobotModel& robot, const std::map<std::string, double>& limits) {
  std::string least;
  for (const std::string& joint : robot.all_drive_joints()) {
    const auto found = limits.find(joint);
    if (found == limits.end()) continue;
    if (least.empty() || found->second < limits.at(least)) least = joint;
  }
  return least;
}

/// The sized motors with and without the URDF's limits, when the scenario sizes them.
struct SizedMotors {
  MotorConfig limited;
  MotorConfig unlimited;
};

std::optional<SizedMotors> sized_motors(const Scenario& scenario) {
  if (scenario.motors || scenario.mode == PlantMode::kKinematic) return std::nullopt;
  MotorSizingInput input = motor_sizing_input(scenario);
  try {
    SizedMotors motors{size_motors(input), {}};
    input.effort_limit.reset();
    input.velocity_limit.reset();
    motors.unlimited = size_motors(input);
    return motors;
  } catch (const std::invalid_argument&) {
    return std::nullopt;  // the run's own sizing reports it
  }
}

double peak_torque(const MotorConfig& motors) {
  return motors.gear_ratio * motors.torque_constant * motors.current_limit;
}

}  // namespace

DriveWheelNeeds drive_wheel_needs(const Scenario& scenario) {
  const RobotModel& robot = scenario.robot;
  const double r = robot.wheel_radius;
  const double half_track = 0.5 * robot.track_width;
  const MotorSizingInput input = motor_sizing_input(scenario);
  DriveWheelNeeds needs;
  needs.command_speed = input.max_wheel_speed;
  MotorSizingInput unlimited = input;
  unlimited.effort_limit.reset();
  unlimited.velocity_limit.reset();
  try {
    needs.peak_torque = peak_torque(size_motors(unlimited));
  } catch (const std::invalid_argument&) {
    needs.peak_torque = 0.0;  // the run's own sizing reports it
  }
  const std::unique_ptr<ReferenceTrajectory> path = make_reference_trajectory(scenario.trajectory);
  const double step = std::min(scenario.controller.period, 0.01);
  const long samples = std::min(1'000'000L, std::lround(scenario.duration / step));
  const double torque_per_acceleration =
      input.mass * r / static_cast<double>(input.drive_wheels) + robot.wheel_inertia / r;
  double previous_w = 0.0;
  for (long i = 0; i <= samples; ++i) {
    const ReferenceSample sample = path->sample(static_cast<double>(i) * step);
    needs.path_speed =
        std::max(needs.path_speed, (std::abs(sample.u_r) + std::abs(sample.w_r) * half_track) / r);
    const double w_dot = i == 0 ? 0.0 : (sample.w_r - previous_w) / step;
    previous_w = sample.w_r;
    needs.path_torque =
        std::max(needs.path_torque, torque_per_acceleration *
                                        (std::abs(sample.u_r_dot) + std::abs(w_dot) * half_track));
  }
  return needs;
}

std::vector<std::string> drive_limit_warnings(const Scenario& scenario) {
  std::vector<std::string> warnings;
  if (scenario.motors || scenario.mode == PlantMode::kKinematic) return warnings;
  const RobotModel& robot = scenario.robot;
  if (robot.joint_velocity_limit.empty() && robot.joint_effort_limit.empty()) return warnings;
  const DriveWheelNeeds needs = drive_wheel_needs(scenario);
  const std::string file = robot.source.string();
  for (const std::string& joint : robot.all_drive_joints()) {
    if (const auto limit = robot.joint_velocity_limit.find(joint);
        limit != robot.joint_velocity_limit.end() &&
        limit->second < std::max(needs.path_speed, needs.command_speed)) {
      warnings.push_back(file + ": joint '" + joint + "': <limit velocity=\"" +
                         short_number(limit->second) + "\"> caps the wheel at " +
                         short_number(limit->second) + " rad/s, below the " +
                         short_number(needs.path_speed) + " rad/s the reference path needs and " +
                         short_number(needs.command_speed) +
                         " rad/s the command limits allow (the motors are sized to the limit)");
    }
    if (const auto limit = robot.joint_effort_limit.find(joint);
        limit != robot.joint_effort_limit.end() &&
        limit->second < std::max(needs.path_torque, needs.peak_torque)) {
      warnings.push_back(
          file + ": joint '" + joint + "': <limit effort=\"" + short_number(limit->second) +
          "\"> caps the wheel at " + short_number(limit->second) + " N m, below the " +
          short_number(needs.path_torque) + " N m the reference path's accelerations need and " +
          short_number(needs.peak_torque) +
          " N m the motors would be sized to for a step command (the motors are "
          "sized to the limit)");
    }
  }
  return warnings;
}

UrdfLimitObserver::UrdfLimitObserver(const Scenario& scenario) : dt_(scenario.physics.dt) {
  const std::optional<SizedMotors> motors = sized_motors(scenario);
  if (!motors) return;
  const RobotModel& robot = scenario.robot;
  if (no_load_wheel_speed(motors->limited) < no_load_wheel_speed(motors->unlimited)) {
    const std::string joint = least_joint(robot, robot.joint_velocity_limit);
    watched_.push_back({"<limit velocity=\"" + short_number(robot.joint_velocity_limit.at(joint)) +
                            "\"> of joint '" + joint + "' (the motors at full voltage)",
                        true, motors->limited.supply_voltage, 0});
  }
  if (peak_torque(motors->limited) < peak_torque(motors->unlimited)) {
    const std::string joint = least_joint(robot, robot.joint_effort_limit);
    watched_.push_back({"<limit effort=\"" + short_number(robot.joint_effort_limit.at(joint)) +
                            "\"> of joint '" + joint + "' (the motors at their current limit)",
                        false, motors->limited.current_limit, 0});
  }
}

void UrdfLimitObserver::on_step(const StepRecord& record) {
  if (watched_.empty() || record.step == 0) return;  // t = 0 is the state before any step
  ++steps_;
  bool any = false;
  for (Watched& limit : watched_) {
    const PlantState& plant = *record.plant;
    const double left = limit.voltage ? plant.motor_voltage_l : plant.motor_current_l;
    const double right = limit.voltage ? plant.motor_voltage_r : plant.motor_current_r;
    // The motor clamps to the ceiling exactly; the margin absorbs a side's mean.
    const double at = (1.0 - 1e-6) * limit.ceiling;
    if (std::abs(left) >= at || std::abs(right) >= at) {
      ++limit.steps;
      any = true;
    }
  }
  if (any) ++any_steps_;
}

std::optional<std::string> UrdfLimitObserver::report() const {
  if (watched_.empty()) return std::nullopt;
  const auto share = [this](long steps) {
    return short_number(100.0 * static_cast<double>(steps) /
                        static_cast<double>(std::max(1L, steps_))) +
           " %";
  };
  std::string text = "the wheels sat at a URDF limit for " +
                     short_number(static_cast<double>(any_steps_) * dt_) + " s of the " +
                     short_number(static_cast<double>(steps_) * dt_) + " s run (" +
                     share(any_steps_) + ")";
  for (std::size_t i = 0; i < watched_.size(); ++i) {
    text += (i == 0 ? ": " : ", ") + watched_[i].what + " " + share(watched_[i].steps);
  }
  return text;
}

}  // namespace wmr
