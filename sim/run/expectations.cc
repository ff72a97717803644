#include "sim/run/expectations.h"

#include <algorithm>
#include <cmath>

#include "sim/run/metrics.h"

namespace wmr {

std::vector<ExpectationResult> evaluate_expectations(
    const std::vector<MetricExpectation>& expectations, const Metrics& metrics) {
  const auto values = metric_values(metrics);
  std::vector<ExpectationResult> results;
  for (const MetricExpectation& e : expectations) {
    ExpectationResult r{e.metric, e.max, e.min, 0.0, false};
    const auto found = std::find_if(values.begin(), values.end(),
                                    [&](const auto& entry) { return entry.first == e.metric; });
    if (found != values.end()) {
      r.value = found->second;
      r.passed =
          std::isfinite(r.value) && (!e.max || r.value <= *e.max) && (!e.min || r.value >= *e.min);
    }
    results.push_back(r);
  }
  return results;
}

bool all_passed(const std::vector<ExpectationResult>& results) {
  return std::all_of(results.begin(), results.end(), [](const auto& r) { return r.passed; });
}

bool declares_large_position_error(const std::vector<MetricExpectation>& expectations) {
  return std::any_of(expectations.begin(), expectations.end(), [](const MetricExpectation& e) {
    return e.min.has_value() &&
           (e.metric == "rms_position_error_m" || e.metric == "max_position_error_m" ||
            e.metric == "final_position_error_m");
  });
}

}  // namespace wmr
