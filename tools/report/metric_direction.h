#pragma once

#include <string_view>

namespace wmr {

/// Which way a summary metric should move for a change to count as an improvement.
enum class MetricDirection {
  kLowerIsBetter,  // tracking errors, settling time, slip, drift, chatter, clipped steps
  kNeutral,        // effort (motor current, wheel torque): a change is shown, never judged
};

/// How `metric` (a summary.json metric name) is judged against a baseline.
struct MetricJudgement {
  MetricDirection direction{MetricDirection::kLowerIsBetter};
  // Changes at most this large count as the same whatever the relative change, so that
  // a metric near zero (the kinematic plant's 0 lateral velocity) does not flip between
  // better and worse on rounding. Unit: the metric's own.
  double absolute_floor{0.0};
};

/// The judgement of a metric by name. Every metric of sim/run/metrics.h is listed;
/// an unknown name (a baseline from another version) is lower-is-better with a floor of 0.
MetricJudgement metric_judgement(std::string_view metric);

}  // namespace wmr
