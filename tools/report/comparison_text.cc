#include "tools/report/comparison_text.h"

#include <cstdio>

namespace wmr {

std::string comparison_text(const CheckReport& report, const ScenarioReport& scenario,
                            bool changed_only, const std::string& indent) {
  std::string text;
  for (const MetricChange& c : scenario.changes) {
    if (changed_only && c.verdict == MetricVerdict::kSame) continue;
    const bool regression = report.baseline && report.baseline->fail_beyond &&
                            is_regression(c, *report.baseline->fail_beyond);
    char line[256];
    std::snprintf(line, sizeof line, "%s%-26s %12s -> %-12s %10s  %s%s\n", indent.c_str(),
                  c.metric.c_str(), report_number(c.baseline).c_str(),
                  report_number(c.current).c_str(), change_text(c).c_str(), to_string(c.verdict),
                  regression ? "  REGRESSION" : "");
    text += line;
  }
  return text;
}

}  // namespace wmr
