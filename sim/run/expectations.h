#pragma once

#include <optional>
#include <string>
#include <vector>

namespace wmr {

struct Metrics;

/// One `expect:` entry: bounds on a summary metric (either or both set).
struct MetricExpectation {
  std::string metric;
  std::optional<double> max;
  std::optional<double> min;
};

/// The verdict on one `expect:` entry.
struct ExpectationResult {
  std::string metric;
  std::optional<double> max;
  std::optional<double> min;
  double value{0.0};
  bool passed{false};  // min <= value <= max for the bounds given; false for NaN
};

/// Evaluates every expectation against the metrics.
/// REQUIRES: each expectation names a metric in metric_names() (the loader checks).
std::vector<ExpectationResult> evaluate_expectations(
    const std::vector<MetricExpectation>& expectations, const Metrics& metrics);

bool all_passed(const std::vector<ExpectationResult>& results);

/// Whether the expectations declare a large tracking error: a `min` on
/// rms_position_error_m, max_position_error_m or final_position_error_m (a skid scenario
/// whose robot is meant to leave its path).
bool declares_large_position_error(const std::vector<MetricExpectation>& expectations);

}  // namespace wmr
