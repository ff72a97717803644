#pragma once

#include <filesystem>
#include <string>

#include "sim/execution/run_execution.h"
#include "sim/run/expectations.h"
#include "sim/scenario/scenario.h"

namespace wmr {

/// An expectation's bounds as text: "<= 0.5", ">= 0.1" or "0.1 <= x <= 0.5".
std::string limit_text(const ExpectationResult& check);

/// One line naming a missed expectation: "rms_position_error_m = 0.104 > max 0.001".
std::string miss_text(const ExpectationResult& check);

/// report.md of a run in `out`: the scenario and run facts, every metric with its
/// `expect:` limit and verdict, then the plots found under out/plots (in the order of
/// run_plot_names()) and a link to out/video.mp4 when that file exists. Links are
/// relative to `out`, so the folder can be moved or published as it is.
std::string run_report_markdown(const Scenario& scenario, const RunOutcome& outcome,
                                const std::filesystem::path& out);

/// Writes out/report.md atomically. Call it last, after plots and video, since it
/// only links what exists. Throws OutputError.
void write_run_report(const Scenario& scenario, const RunOutcome& outcome,
                      const std::filesystem::path& out);

}  // namespace wmr
