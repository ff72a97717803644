#include "sim/run/path_progress.h"

#include <algorithm>
#include <cmath>

#include "sim/io/number_text.h"
#include "sim/plant/plant.h"

namespace wmr {

PathProgressObserver::PathProgressObserver(double tolerance, bool expects_large_error)
    : tolerance_(tolerance), expects_large_error_(expects_large_error) {}

void PathProgressObserver::on_step(const StepRecord& record) {
  if (!record.control_tick && !record.final && started_) return;
  const Pose2& reference = record.reference().pose;
  const Pose2& robot = record.plant->pose;
  const double error = std::hypot(reference.x - robot.x, reference.y - robot.y);
  if (!started_) {
    started_ = true;
    initial_error_ = closest_error_ = error;
    min_x_ = max_x_ = reference.x;
    min_y_ = max_y_ = reference.y;
  } else {
    reference_travel_ += std::hypot(reference.x - reference_x_, reference.y - reference_y_);
    robot_travel_ += std::hypot(robot.x - robot_x_, robot.y - robot_y_);
    closest_error_ = std::min(closest_error_, error);
    min_x_ = std::min(min_x_, reference.x);
    max_x_ = std::max(max_x_, reference.x);
    min_y_ = std::min(min_y_, reference.y);
    max_y_ = std::max(max_y_, reference.y);
  }
  add_error(record.t, error);
  reference_x_ = reference.x;
  reference_y_ = reference.y;
  robot_x_ = robot.x;
  robot_y_ = robot.y;
}

void PathProgressObserver::add_error(double t, double error) {
  final_error_ = error;
  if (!errors_.empty() && samples_in_last_ < samples_per_bucket_) {
    ErrorBucket& last = errors_.back();
    last.smallest = std::min(last.smallest, error);
    last.largest = std::max(last.largest, error);
    ++samples_in_last_;
    return;
  }
  if (errors_.size() == kMaxBuckets) {  // merge neighbours: half the buckets, twice the samples
    for (std::size_t i = 0; i < kMaxBuckets / 2; ++i) {
      const ErrorBucket a = errors_[2 * i];
      const ErrorBucket b = errors_[2 * i + 1];
      errors_[i] = {a.t, std::min(a.smallest, b.smallest), std::max(a.largest, b.largest)};
    }
    errors_.resize(kMaxBuckets / 2);
    samples_per_bucket_ *= 2;
  }
  errors_.push_back({t, error, error});
  samples_in_last_ = 1;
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
  if (expects_large_error_ || errors_.empty()) return std::nullopt;
  const double extent = std::hypot(max_x_ - min_x_, max_y_ - min_y_);
  const double far = std::max(kFarShareOfPath * std::min(extent, kFarPathScale),
                              kFarStartMultiple * initial_error_ + tolerance_);
  // Millimetres are enough here: the bound is a judgement, not a measurement.
  const auto metres = [](double value) { return readable_text(std::round(value * 1e3) / 1e3); };
  const std::string bound = metres(far) + " m (the larger of half the path's extent " +
                            metres(extent) + " m, capped at " +
                            metres(kFarShareOfPath * kFarPathScale) +
                            " m, and twice the start error " + metres(initial_error_) + " m plus " +
                            metres(tolerance_) + " m)";
  if (final_error_ > far) {
    return "the robot ended far from its path: its final position error " + metres(final_error_) +
           " m is above " + bound;
  }
  // The longest stretch of samples above `far`, from its first sample to the first below.
  double longest = 0.0, peak = 0.0;
  std::optional<double> left_at;
  for (const ErrorBucket& bucket : errors_) {
    if (bucket.smallest > far) {
      if (!left_at) left_at = bucket.t;
      longest = std::max(longest, bucket.t - *left_at);
      peak = std::max(peak, bucket.largest);
    } else if (left_at) {
      longest = std::max(longest, bucket.t - *left_at);
      left_at.reset();
    }
  }
  if (longest > kFarHoldTime) {
    return "the robot left its path for " + readable_text(longest) +
           " s: its position error stayed above " + bound + ", peak " + metres(peak) + " m";
  }
  return std::nullopt;
}

}  // namespace wmr
