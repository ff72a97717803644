#pragma once

#include <string>

#include "tools/report/check_report.h"

namespace wmr {

/// check.md: the check's totals, a row per scenario (status, key metrics and, with a
/// baseline, their changes), the regressions (or, without --fail-on-regression, the
/// metrics that got worse) and improvements, new and missing scenarios, and every metric
/// of every scenario against its baseline in a collapsed <details> block: ready to paste
/// into a pull-request comment (GitHub and GitLab Markdown). Scenario text is escaped for
/// table cells. Links point at each scenario's report.md, relative to the check folder.
std::string check_report_markdown(const CheckReport& report);

}  // namespace wmr
