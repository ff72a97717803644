#include "tools/report/log_trajectory.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <string>

#include "tools/report/csv_fields.h"

namespace wmr {

std::optional<LogTrajectory> read_log_trajectory(const std::filesystem::path& log_csv,
                                                 std::size_t max_points) {
  // Only a regular file: a FIFO would block, a device (/dev/zero) never end.
  std::error_code ec;
  if (!std::filesystem::is_regular_file(log_csv, ec)) return std::nullopt;
  std::ifstream in(log_csv);
  std::string line;
  if (!in || !std::getline(in, line)) return std::nullopt;
  const std::vector<std::string> header = csv_fields(line);
  const std::array<const char*, 4> wanted{"x", "y", "x_ref", "y_ref"};
  std::array<std::size_t, 4> column{};
  for (std::size_t k = 0; k < wanted.size(); ++k) {
    std::size_t i = 0;
    while (i < header.size() && header[i] != wanted[k]) ++i;
    if (i == header.size()) return std::nullopt;
    column[k] = i;
  }
  std::vector<std::array<double, 4>> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> fields = csv_fields(line);
    std::array<double, 4> row{};
    bool usable = true;
    for (std::size_t k = 0; k < column.size() && usable; ++k) {
      if (column[k] >= fields.size()) {
        usable = false;
        break;
      }
      // from_chars: the C locale's numbers whatever the process's locale is.
      const std::string& text = fields[column[k]];
      const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), row[k]);
      usable = error == std::errc() && end == text.data() + text.size() && std::isfinite(row[k]);
    }
    if (usable) rows.push_back(row);
  }
  if (rows.empty()) return std::nullopt;
  LogTrajectory trajectory;
  const std::size_t kept = std::min(rows.size(), std::max<std::size_t>(max_points, 2));
  for (std::size_t j = 0; j < kept; ++j) {
    const std::size_t i = kept == 1 ? 0 : j * (rows.size() - 1) / (kept - 1);
    trajectory.x.push_back(rows[i][0]);
    trajectory.y.push_back(rows[i][1]);
    trajectory.x_ref.push_back(rows[i][2]);
    trajectory.y_ref.push_back(rows[i][3]);
  }
  return trajectory;
}

}  // namespace wmr
