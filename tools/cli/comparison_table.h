#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "sim/run/metrics.h"
#include "sim/run/run_status.h"

namespace wmr {

/// One controller's result on the shared scenario of `wmrsim compare`.
struct ComparisonRow {
  std::string controller;            // improved_smc, classic_smc or kanayama
  RunStatus status{RunStatus::kOk};  // the run's: ok, diverged, interrupted
  Metrics metrics;
};

/// The columns of the comparison, in order: the metric name (as in summary.json) and
/// its heading with unit for the markdown table.
struct ComparisonColumn {
  const char* metric;
  const char* heading;
};
const std::vector<ComparisonColumn>& comparison_columns();

/// The value of `metric` (a name of comparison_columns()) in `metrics`.
double comparison_value(const Metrics& metrics, std::string_view metric);

/// CSV: header "controller,status,<metric>..." then one row per controller in the
/// order given; numbers in shortest round-trip form.
std::string comparison_csv(const std::vector<ComparisonRow>& rows);

/// A markdown table of the same rows (4 significant digits), headings with units.
std::string comparison_markdown(const std::vector<ComparisonRow>& rows);

}  // namespace wmr
