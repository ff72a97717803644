#include "tools/report/check_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace wmr {

void compare_scenario_with_baseline(ScenarioReport& scenario,
                                    std::vector<CheckedScenario>& unmatched,
                                    const BaselineSettings& settings) {
  for (auto it = unmatched.begin(); it != unmatched.end(); ++it) {
    if (it->folder != scenario.run.folder) continue;
    scenario.baseline = std::move(*it);
    unmatched.erase(it);
    if (scenario.ran && !scenario.baseline->metrics.empty()) {
      scenario.changes =
          compare_metrics(scenario.baseline->metrics, scenario.run.metrics, settings.same_within);
    }
    return;
  }
}

void compare_with_baseline(CheckReport& report, std::vector<CheckedScenario> baseline,
                           const BaselineSettings& settings) {
  report.baseline = settings;
  for (ScenarioReport& scenario : report.scenarios) {
    compare_scenario_with_baseline(scenario, baseline, settings);
  }
  report.missing = std::move(baseline);
}

std::vector<MetricChange> regressions(const CheckReport& report, const ScenarioReport& scenario) {
  std::vector<MetricChange> found;
  if (!report.baseline || !report.baseline->fail_beyond) return found;
  for (const MetricChange& c : scenario.changes) {
    if (is_regression(c, *report.baseline->fail_beyond)) found.push_back(c);
  }
  return found;
}

std::string regression_text(const CheckReport& report, const ScenarioReport& scenario) {
  std::string text;
  for (const MetricChange& c : regressions(report, scenario)) {
    text += (text.empty() ? "" : "; ") + c.metric + " = " + report_number(c.current) +
            ", baseline " + report_number(c.baseline) + " (" + change_text(c) + ")";
  }
  if (text.empty()) return text;
  char beyond[64];
  std::snprintf(beyond, sizeof beyond,
                "regression beyond %g %%: ", 100.0 * *report.baseline->fail_beyond);
  return beyond + text;
}

VerdictCounts count_verdicts(const CheckReport& report) {
  VerdictCounts counts;
  for (const ScenarioReport& s : report.scenarios) {
    if (!s.baseline) ++counts.new_scenarios;
    for (const MetricChange& c : s.changes) {
      counts.worse += c.verdict == MetricVerdict::kWorse ? 1 : 0;
      counts.better += c.verdict == MetricVerdict::kBetter ? 1 : 0;
      counts.same += c.verdict == MetricVerdict::kSame ? 1 : 0;
      counts.changed += c.verdict == MetricVerdict::kChanged ? 1 : 0;
    }
    counts.regressions += static_cast<int>(regressions(report, s).size());
  }
  return counts;
}

namespace {

// Where a scenario's row goes: what needs a reviewer first.
int reading_rank(const CheckReport& report, const ScenarioReport& s) {
  if (s.run.status == RunStatus::kThresholdMissed) return 0;  // failed
  if (s.run.status != RunStatus::kOk) return 1;               // diverged or could not run
  return regressions(report, s).empty() ? 2 : 0;              // passed, or regressed
}

}  // namespace

std::vector<const ScenarioReport*> in_reading_order(const CheckReport& report) {
  std::vector<const ScenarioReport*> order;
  for (const ScenarioReport& s : report.scenarios) order.push_back(&s);
  std::stable_sort(order.begin(), order.end(), [&](const auto* a, const auto* b) {
    return reading_rank(report, *a) < reading_rank(report, *b);
  });
  return order;
}

std::string check_totals(const CheckReport& report) {
  int passed = 0, missed = 0, lost = 0, regressed = 0, diverged = 0, errors = 0;
  for (const ScenarioReport& s : report.scenarios) {
    switch (s.run.status) {
      case RunStatus::kOk:
        (regressions(report, s).empty() ? passed : regressed) += 1;
        break;
      case RunStatus::kThresholdMissed:
        ++missed;
        break;
      case RunStatus::kLostPath:
        ++lost;
        break;
      case RunStatus::kDiverged:
        ++diverged;
        break;
      default:
        ++errors;
    }
  }
  char text[200];
  std::snprintf(
      text, sizeof text,
      "%zu scenarios: %d passed, %d missed a threshold, %d lost their path, %d regressed, "
      "%d diverged, %d errors",
      report.scenarios.size(), passed, missed, lost, regressed, diverged, errors);
  return text;
}

std::string baseline_summary(const CheckReport& report) {
  if (!report.baseline) return "";
  const VerdictCounts n = count_verdicts(report);
  char text[200];
  std::snprintf(text, sizeof text, "%d worse", n.worse);
  std::string summary = text;
  if (report.baseline->fail_beyond) {
    std::snprintf(text, sizeof text, " (%d beyond %g %%)", n.regressions,
                  100.0 * *report.baseline->fail_beyond);
    summary += text;
  }
  std::snprintf(text, sizeof text, ", %d better, %d same (within %g %%), %d effort changed",
                n.better, n.same, 100.0 * report.baseline->same_within, n.changed);
  summary += text;
  std::string fresh, gone;
  for (const ScenarioReport& s : report.scenarios) {
    if (!s.baseline) fresh += (fresh.empty() ? "" : ", ") + s.run.name;
  }
  for (const CheckedScenario& s : report.missing) gone += (gone.empty() ? "" : ", ") + s.name;
  summary += "; new: " + (fresh.empty() ? std::string("none") : fresh);
  summary += "; missing: " + (gone.empty() ? std::string("none") : gone);
  return summary;
}

const std::vector<KeyMetric>& key_metrics() {
  static const std::vector<KeyMetric> metrics{
      {"rms_position_error_m", "RMS position error [m]"},
      {"max_position_error_m", "max position error [m]"},
      {"final_position_error_m", "final position error [m]"},
      {"rms_heading_error_rad", "RMS heading error [rad]"},
      {"settling_time_s", "settling time [s]"},
  };
  return metrics;
}

const MetricChange* find_change(const ScenarioReport& scenario, const std::string& metric) {
  for (const MetricChange& c : scenario.changes) {
    if (c.metric == metric) return &c;
  }
  return nullptr;
}

std::optional<double> find_metric(const MetricTable& table, const std::string& metric) {
  for (const auto& [name, value] : table) {
    if (name == metric) return value;
  }
  return std::nullopt;
}

std::string report_number(const std::optional<double>& value) {
  if (!value) return "n/a";
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", *value);
  return text;
}

}  // namespace wmr
