#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sim/run/run_status.h"
#include "tools/report/log_trajectory.h"
#include "tools/report/metric_comparison.h"

namespace wmr {

/// One scenario of a `wmrsim check` as its output folder records it.
struct CheckedScenario {
  std::string name;    // the scenario's name (its file stem when it did not load)
  std::string folder;  // its output folder under the check's root, e.g. "paper_circle_2";
                       // the name when nothing was written (it did not load)
  std::string file;    // the scenario file, as given
  RunStatus status{RunStatus::kOk};  // summary.json's, or why it did not run (bad_input, ...)
  MetricTable metrics;               // summary.json's; empty when it did not run
  std::optional<LogTrajectory> trajectory;  // from log.csv; read for baselines only
};

/// Writes ROOT/check.json: {"scenarios": [{"name", "folder", "file", "status"}...]} in
/// the order checked, so that a later `check --baseline ROOT` finds exactly the
/// scenarios of this run (not stale folders of an earlier one). Throws OutputError.
void write_check_record(const std::filesystem::path& root,
                        const std::vector<CheckedScenario>& scenarios);

/// Reads an earlier check's output folder as a baseline: the scenarios its check.json
/// lists, or, for a folder without one (written before check.json existed), every
/// subfolder holding a summary.json, sorted; with each one's metrics and status from
/// its summary.json and its trajectory from log.csv (absent when unreadable). Throws
/// InputError naming the file, key and value when the folder or check.json is missing
/// or malformed, or a listed scenario's summary.json is.
std::vector<CheckedScenario> read_check_baseline(const std::filesystem::path& root);

}  // namespace wmr
