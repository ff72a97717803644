#pragma once

#include <string>
#include <vector>

namespace wmr {

/// One cell of a heat map: the value shown (NaN: none) and a note drawn instead of or
/// under it (e.g. "diverged"); a cell with a note is hatched.
struct HeatMapCell {
  double value{0.0};
  std::string note;  // plain text; empty: none
};

/// An inline <svg> heat map: columns are `x_values`, rows `y_values` (lowest at the
/// bottom), cells[row][column] coloured on a viridis scale from the smallest to the
/// largest finite value and labelled with it (3 significant digits). Axis titles and
/// tick labels are plain text, escaped here. It scales to its container's width.
/// REQUIRES: cells has y_values.size() rows of x_values.size() cells.
std::string heat_map_svg(const std::string& x_title, const std::vector<std::string>& x_values,
                         const std::string& y_title, const std::vector<std::string>& y_values,
                         const std::vector<std::vector<HeatMapCell>>& cells,
                         const std::string& value_title);

}  // namespace wmr
