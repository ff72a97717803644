#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <vector>

namespace wmr {

/// The paths of a run as its log.csv records them, thinned for drawing: ground truth
/// (x, y) and reference (x_ref, y_ref) [m] at the same rows.
struct LogTrajectory {
  std::vector<double> x, y;
  std::vector<double> x_ref, y_ref;
};

/// Reads the columns x, y, x_ref, y_ref of `log_csv` and keeps at most `max_points`
/// rows, evenly spaced, always the first and last. Rows with a non-finite value are
/// skipped. nullopt when the file is missing, cannot be read, lacks a column or has no
/// row: a report then says the trajectory is not available rather than failing.
/// REQUIRES: max_points >= 2.
std::optional<LogTrajectory> read_log_trajectory(const std::filesystem::path& log_csv,
                                                 std::size_t max_points = 600);

}  // namespace wmr
