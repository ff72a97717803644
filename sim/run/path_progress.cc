#include "sim/run/path_progress.h"

#include <algorithm>
#include <cmath>

#include "sim/io/number_text.h"

namespace wmr {

PathProgressObserver::PathProgressObserver(double tolerance) : tolerance_(tolerance) {}

void PathProgressObserver::on_step(const StepRecord& record) {
  if (!record.control_tick && !record.final && started_) return;
  const Pose2& reference = record.reference().pose;
  const Pose2& robot = record.plant->pose;
  const double error = std::hypot(reference.x - robot.x, reference.y - robot.y);
  if (!started_) {
    started_ = true;
    initial_error_ = closest_error_ = error;
  } else {
    reference_travel_ += std::hypot(reference.x - reference_x_, reference.y - reference_y_);
    robot_travel_ += std::hypot(robot.x - robot_x_, robot.y - robot_y_);
    closest_error_ = std::min(closest_error_, error);
  }
  reference_x_ = reference.x;
  reference_y_ = reference.y;
  robot_x_ = robot.x;
  robot_y_ = robot.y;
}

std::optional<std::string> PathProgressObserver::problem() const {
  if (!(reference_travel_ >= kMinReferenceTravel)) return std::nullopt;
  if (robot_travel_ < kMinTravelShare * reference_travel_) {
    return "the robot never followed its path: it moved " + readable_text(robot_travel_) +
           " m while the reference moved " + readable_text(reference_travel_) + " m";
  }
  // Only once the reference has gone kReachTravel times the start's error: a run too
  // short to close the gap says nothing of whether the robot would.
  const double near = std::max(0.5 * initial_error_, tolerance_);
  if (reference_travel_ >= kReachTravel * initial_error_ && closest_error_ > near) {
    return "the robot never reached its path: its position error stayed above " +
           readable_text(near) + " m (closest " + readable_text(closest_error_) +
           " m, at the start " + readable_text(initial_error_) + " m)";
  }
  return std::nullopt;
}

}  // namespace wmr
