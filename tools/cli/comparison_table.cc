#include "tools/cli/comparison_table.h"

#include <cstdio>
#include <string_view>

#include "sim/io/number_text.h"

namespace wmr {

double comparison_value(const Metrics& metrics, std::string_view metric) {
  for (const auto& [n, value] : metric_values(metrics)) {
    if (n == metric) return value;
  }
  return 0.0;  // unreachable for the metrics of comparison_columns()
}

const std::vector<ComparisonColumn>& comparison_columns() {
  static const std::vector<ComparisonColumn> columns{
      {"rms_position_error_m", "RMS position error [m]"},
      {"max_position_error_m", "max position error [m]"},
      {"rms_heading_error_rad", "RMS heading error [rad]"},
      {"max_heading_error_rad", "max heading error [rad]"},
      {"settling_time_s", "settling time [s]"},
      {"control_total_variation", "control total variation [m/s + rad/s]"},
      {"max_lateral_velocity_mps", "max lateral velocity [m/s]"},
  };
  return columns;
}

std::string comparison_csv(const std::vector<ComparisonRow>& rows) {
  std::string csv = "controller,status";
  for (const ComparisonColumn& c : comparison_columns()) csv += std::string(",") + c.metric;
  csv += '\n';
  for (const ComparisonRow& row : rows) {
    csv += row.controller + "," + to_string(row.status);
    for (const ComparisonColumn& c : comparison_columns()) {
      csv += ',';  // not "," + text: GCC 12 -Wrestrict false positive
      csv += shortest_text(comparison_value(row.metrics, c.metric));
    }
    csv += '\n';
  }
  return csv;
}

std::string comparison_markdown(const std::vector<ComparisonRow>& rows) {
  std::string md = "| controller | status |";
  std::string rule = "| --- | --- |";
  for (const ComparisonColumn& c : comparison_columns()) {
    md += std::string(" ") + c.heading + " |";
    rule += " ---: |";
  }
  md += "\n" + rule + "\n";
  for (const ComparisonRow& row : rows) {
    md += "| " + row.controller + " | " + to_string(row.status) + " |";
    for (const ComparisonColumn& c : comparison_columns()) {
      char text[32];
      std::snprintf(text, sizeof text, " %.4g |", comparison_value(row.metrics, c.metric));
      md += text;
    }
    md += '\n';
  }
  return md;
}

}  // namespace wmr
