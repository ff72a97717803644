#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "tools/cli/comparison_table.h"

namespace wmr {

/// index.html of `wmrsim compare` in `out`: `intro` (plain text: scenario, mode, gains),
/// the comparison table (comparison_columns(), every controller's status; each controller
/// linking to its run's report.html), the overlaid trajectories drawn inline from each
/// run's log.csv (`runs`: label and folder, as given to write_comparison_plots), and the
/// comparison plots when `with_plots`. Self-contained (html_page.h).
std::string compare_report_html(
    const std::string& scenario_name, const std::string& intro,
    const std::vector<ComparisonRow>& rows,
    const std::vector<std::pair<std::string, std::filesystem::path>>& runs,
    const std::filesystem::path& out, bool with_plots);

}  // namespace wmr
