#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace wmr {

/// Metric names and values in display order (summary.json's order).
using MetricTable = std::vector<std::pair<std::string, double>>;

/// How a metric of a run compares with the same metric of its baseline run.
enum class MetricVerdict {
  kBetter,   // moved the good way by more than the "same" tolerance
  kSame,     // within the tolerance (metric_comparison.h: is_same)
  kWorse,    // moved the bad way by more than the tolerance
  kChanged,  // a neutral metric (metric_direction.h) moved by more than the tolerance
  kNew,      // the baseline run does not have this metric
  kMissing,  // only the baseline run has this metric
};
const char* to_string(MetricVerdict verdict);

/// One metric side by side with its baseline.
struct MetricChange {
  std::string metric;
  std::optional<double> baseline;
  std::optional<double> current;
  // (current - baseline) / |baseline|: +0.25 is 25 % larger. +-inf when the baseline is
  // 0 (or not finite and the current value is) and the values differ beyond the floor;
  // 0 when they are the same; NaN when a side is absent.
  double relative_change{0.0};
  MetricVerdict verdict{MetricVerdict::kSame};
};

/// Each metric of `current` against the same name in `baseline` (current's order, then
/// the names only the baseline has). Two values are the same when |current - baseline|
/// <= max(same_within * |baseline|, the metric's absolute floor), or both are not finite;
/// a value turning non-finite is worse (for a neutral metric, changed).
/// REQUIRES: same_within >= 0 (a fraction: 0.01 is 1 %).
std::vector<MetricChange> compare_metrics(const MetricTable& baseline, const MetricTable& current,
                                          double same_within);

/// Whether `change` is a regression beyond `fail_beyond` (a fraction): worse, by a
/// relative change larger than fail_beyond and by at least the metric's regression floor
/// (metric_direction.h) in its own unit; a value turning non-finite always is.
bool is_regression(const MetricChange& change, double fail_beyond);

/// The relative change as text: "+26.6 %", "-3.1 %", "0 %", "from 0", "n/a".
std::string change_text(const MetricChange& change);

}  // namespace wmr
