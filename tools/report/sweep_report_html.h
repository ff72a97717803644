#pragma once

#include <cstdint>
#include <map>
#include <string>

namespace wmr {

/// index.html of a finished sweep from its results table (`header`: results_header(),
/// `rows`: every run's row by index, as results.csv holds them): a heat map of the RMS
/// position error over the first two swept parameters that take several numeric values
/// (each cell the mean over its runs that ended ok or threshold_missed; cells with runs
/// that diverged, errored or crashed are hatched and say so), then the table of runs
/// (parameters, status, key metrics; the first 2000 rows, with a note when there are
/// more; results.csv holds them all). A sweep of fewer than two such parameters gets
/// the table only. Self-contained (html_page.h).
std::string sweep_report_html(const std::string& sweep_name, const std::string& header,
                              const std::map<std::uint64_t, std::string>& rows);

}  // namespace wmr
