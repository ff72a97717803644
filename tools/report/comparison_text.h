#pragma once

#include <string>

#include "tools/report/check_report.h"

namespace wmr {

/// A plain-text table of `scenario`'s metrics against its baseline, one line per metric
/// (metric, baseline, now, change, verdict, "REGRESSION" past --fail-on-regression),
/// each line indented by `indent`. With `changed_only` the metrics judged the same are
/// left out. Empty when the scenario has no changes (no baseline, or it did not run).
/// The terminal summary of `wmrsim check` and the JUnit <system-out> print it.
std::string comparison_text(const CheckReport& report, const ScenarioReport& scenario,
                            bool changed_only, const std::string& indent = "    ");

}  // namespace wmr
