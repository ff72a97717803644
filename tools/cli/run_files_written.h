#pragma once

#include <filesystem>
#include <string>

namespace wmr {

/// What a run left in its folder `out`, as the run summary names it: "log.csv,
/// summary.json, frames/ (600 PNG), video.mp4, plots/ (7 PNG) and report.md", each
/// listed only when present, in the order the run writes them. RunOutputFolder removed
/// an earlier run's files, so what is present is this run's.
std::string run_files_written(const std::filesystem::path& out);

}  // namespace wmr
