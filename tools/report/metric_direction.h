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
  // A worse change smaller than this is no regression under --fail-on-regression, however
  // large relative to the baseline: run-to-run noise (17 -> 18 clipped steps, 0.9 -> 1.4 mm
  // of final error) is not what a gate should fail on. Unit: the metric's own.
  double regression_floor{0.0};
};

/// The regression floors in words, for reports: "2 steps for counts, 1 mm for lengths, ...".
const char* regression_floors_text();

/// The judgement of a metric by name. Every metric of sim/run/metrics.h is listed;
/// an unknown name (a baseline from another version) is lower-is-better with a floor of 0.
MetricJudgement metric_judgement(std::string_view metric);

}  // namespace wmr
