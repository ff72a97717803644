#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/run/expectations.h"
#include "tools/report/check_record.h"
#include "tools/report/metric_comparison.h"

namespace wmr {

/// How a check compares with its baseline (`wmrsim check --baseline DIR`).
struct BaselineSettings {
  std::string folder;                 // DIR as given
  double same_within{0.01};           // relative change that still counts as the same (1 %)
  std::optional<double> fail_beyond;  // --fail-on-regression as a fraction; unset: report only
};

/// One scenario of a check, what its reports show.
struct ScenarioReport {
  CheckedScenario run;  // name, folder, file, status and metrics of this run
  bool ran{false};      // it ran and wrote log.csv and summary.json into its folder
  std::string message;  // what failed or went wrong; empty when it passed
  std::vector<ExpectationResult> checks;                   // its expect: verdicts
  std::vector<std::pair<std::string, std::string>> facts;  // mode, controller, ... as text
  std::optional<CheckedScenario> baseline;  // its counterpart in the baseline, if any
  std::vector<MetricChange> changes;        // every metric against the baseline
};

/// A whole check and, with --baseline, its comparison.
struct CheckReport {
  std::vector<ScenarioReport> scenarios;
  std::optional<BaselineSettings> baseline;
  std::vector<CheckedScenario> missing;  // in the baseline but not checked this time
};

/// Pairs `scenario` with the first scenario of `unmatched` that has its folder name (taken
/// out of `unmatched`) and fills its changes (compare_metrics with settings.same_within);
/// without one it is new. A scenario that did not run (or whose baseline did not) gets no
/// changes.
void compare_scenario_with_baseline(ScenarioReport& scenario,
                                    std::vector<CheckedScenario>& unmatched,
                                    const BaselineSettings& settings);

/// Pairs each scenario with the baseline's scenario of the same folder name and fills
/// its changes (compare_metrics with settings.same_within); a scenario without one is
/// new; baseline scenarios nobody matched go to report.missing. A scenario that did not
/// run (or a baseline one that did not) gets no changes.
void compare_with_baseline(CheckReport& report, std::vector<CheckedScenario> baseline,
                           const BaselineSettings& settings);

/// The changes of `scenario` that are regressions beyond the report's --fail-on-regression
/// (none when it is unset).
std::vector<MetricChange> regressions(const CheckReport& report, const ScenarioReport& scenario);

/// "regression beyond 5 %: rms_position_error_m = 0.2, baseline 0.1 (+100 %); ..." naming
/// each regression of `scenario`; empty when it has none.
std::string regression_text(const CheckReport& report, const ScenarioReport& scenario);

/// Counts of the metric verdicts over every scenario.
struct VerdictCounts {
  int worse{0}, better{0}, same{0}, changed{0}, regressions{0};
  int new_scenarios{0};  // checked now, not in the baseline
};
VerdictCounts count_verdicts(const CheckReport& report);

/// The scenarios as the reports list them: failures and regressions, then divergences and
/// errors, then passes; each group in the order checked.
std::vector<const ScenarioReport*> in_reading_order(const CheckReport& report);

/// "3 scenarios: 1 passed, 1 missed a threshold, 0 lost their path, 1 regressed, 0 diverged,
/// 0 errors" (a scenario that passed its thresholds but regressed beyond
/// --fail-on-regression counts as regressed, not passed).
std::string check_totals(const CheckReport& report);

/// "3 worse (1 beyond 5 %), 2 better, 120 same; new: a, b; missing: c" for summaries.
std::string baseline_summary(const CheckReport& report);

/// The metrics an overview row shows (name, heading with unit), in order.
struct KeyMetric {
  const char* metric;
  const char* heading;
};
const std::vector<KeyMetric>& key_metrics();

/// The change of `metric` in `scenario`, or nullptr when there is none.
const MetricChange* find_change(const ScenarioReport& scenario, const std::string& metric);

/// The value of `metric` in `table`, or nullopt.
std::optional<double> find_metric(const MetricTable& table, const std::string& metric);

/// The text a number gets in every report table (6 significant digits, "n/a" when unset,
/// "NaN"/"inf" as such).
std::string report_number(const std::optional<double>& value);

}  // namespace wmr
