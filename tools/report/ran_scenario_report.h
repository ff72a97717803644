#pragma once

#include <string>

#include "sim/execution/run_execution.h"
#include "sim/scenario/scenario.h"
#include "tools/report/check_report.h"

namespace wmr {

/// What the per-run page (check_report_html.h: scenario_report_html) shows of a scenario
/// that ran into the folder `folder` under a report's root: its name, file, status,
/// metrics, expect: verdicts, facts (robot, mode, controller, feedback, steps, time and
/// the reason it ended early) and the message saying what failed (each missed threshold,
/// the divergence or the interruption; empty when it passed). No baseline. `check` and
/// `compare` both build their pages from it.
ScenarioReport ran_scenario_report(const Scenario& scenario, const RunOutcome& outcome,
                                   const std::string& file, const std::string& folder);

}  // namespace wmr
