#pragma once

#include <filesystem>
#include <string>

#include "tools/report/check_report.h"

namespace wmr {

/// ROOT/index.html of a check: its totals and baseline summary, a row per scenario
/// (thumbnail, status, name linking to its page, key metrics with their change against
/// the baseline, counts of worse and better metrics, what failed) and the baseline's
/// scenarios missing now. Rows list failures and regressions first, then divergences
/// and errors, then passes, each group in the order checked. At phone width (600 px and
/// less) a row keeps status, name and the first key metric. The thumbnail is the last rendered
/// frame when the run wrote frames, else plots/trajectory.png, else an inline plan-view drawing
/// from log.csv. Every page is self-contained (html_page.h): assets are the run folders' own files,
/// linked relatively, so ROOT can be published or moved as it is.
std::string check_index_html(const CheckReport& report, const std::filesystem::path& root);

/// ROOT/FOLDER/report.html of one scenario that ran: its facts, every metric with its
/// expect: limit and verdict and its baseline value, change and verdict, the trajectory
/// over the reference and the baseline's trajectory (inline SVG from both log.csv), the
/// plots present, and video.mp4 inline when present.
/// Its navigation links back to ROOT/index.html as "← `index_name`".
std::string scenario_report_html(const CheckReport& report, const ScenarioReport& scenario,
                                 const std::filesystem::path& root,
                                 const std::string& index_name = "all scenarios");

/// Writes ROOT/index.html and each run scenario's report.html, atomically. Throws
/// OutputError.
void write_check_html(const CheckReport& report, const std::filesystem::path& root);

}  // namespace wmr
