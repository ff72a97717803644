#include "tools/report/heat_map_svg.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

#include "tools/report/html_text.h"
#include "tools/report/svg_number.h"

namespace wmr {
namespace {

// Viridis at five stops, interpolated linearly: perceptually even and readable in grey.
std::string viridis(double t) {
  static constexpr std::array<std::array<double, 3>, 5> stops{
      {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}}};
  t = std::clamp(t, 0.0, 1.0) * static_cast<double>(stops.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(t), stops.size() - 2);
  const double f = t - static_cast<double>(i);
  char text[16];
  std::snprintf(text, sizeof text, "#%02x%02x%02x",
                static_cast<int>(std::lround(stops[i][0] + f * (stops[i + 1][0] - stops[i][0]))),
                static_cast<int>(std::lround(stops[i][1] + f * (stops[i + 1][1] - stops[i][1]))),
                static_cast<int>(std::lround(stops[i][2] + f * (stops[i + 1][2] - stops[i][2]))));
  return text;
}

}  // namespace

std::string heat_map_svg(const std::string& x_title, const std::vector<std::string>& x_values,
                         const std::string& y_title, const std::vector<std::string>& y_values,
                         const std::vector<std::vector<HeatMapCell>>& cells,
                         const std::string& value_title) {
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (const auto& row : cells) {
    for (const HeatMapCell& c : row) {
      if (std::isfinite(c.value)) {
        low = std::min(low, c.value);
        high = std::max(high, c.value);
      }
    }
  }
  const double cell_w = 64.0, cell_h = 34.0, left = 110.0, top = 30.0, bottom = 60.0;
  const double grid_w = cell_w * static_cast<double>(x_values.size());
  const double grid_h = cell_h * static_cast<double>(y_values.size());
  const double width =
      std::max(left + grid_w + 20.0, left + 7.5 * static_cast<double>(value_title.size()));
  const double height = top + grid_h + bottom;
  const std::string text_style = " font-family=\"sans-serif\" font-size=\"12\"";
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " +
                    svg_number(width, "%.0f") + " " + svg_number(height, "%.0f") +
                    "\" role=\"img\" style=\"max-width:" + svg_number(width * 1.4, "%.0f") +
                    "px\">";
  svg +=
      "<defs><pattern id=\"hatch\" width=\"6\" height=\"6\" patternUnits=\"userSpaceOnUse\" "
      "patternTransform=\"rotate(45)\"><rect width=\"6\" height=\"6\" fill=\"#eee\"/>"
      "<line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"6\" stroke=\"#999\" stroke-width=\"2\"/></pattern>"
      "</defs>";
  svg += "<text x=\"" + svg_number(left) + "\" y=\"18\"" + text_style + " font-weight=\"bold\">" +
         html_escape(value_title) + "</text>";
  for (std::size_t r = 0; r < y_values.size(); ++r) {
    // Row 0 (the smallest y) at the bottom, as on a plot.
    const double y = top + grid_h - cell_h * static_cast<double>(r + 1);
    svg += "<text x=\"" + svg_number(left - 6) + "\" y=\"" + svg_number(y + cell_h / 2 + 4) + "\"" +
           text_style + " text-anchor=\"end\">" + html_escape(y_values[r]) + "</text>";
    for (std::size_t c = 0; c < x_values.size(); ++c) {
      const HeatMapCell& cell = cells[r][c];
      const double x = left + cell_w * static_cast<double>(c);
      const bool has_value = std::isfinite(cell.value);
      const double t = high > low ? (cell.value - low) / (high - low) : 0.5;
      const std::string fill = !cell.note.empty() || !has_value ? "url(#hatch)" : viridis(t);
      svg += "<rect x=\"" + svg_number(x) + "\" y=\"" + svg_number(y) + "\" width=\"" +
             svg_number(cell_w) + "\" height=\"" + svg_number(cell_h) + "\" fill=\"" + fill +
             "\" stroke=\"#fff\"><title>" + html_escape(x_values[c]) + ", " +
             html_escape(y_values[r]) + ": " +
             (has_value ? svg_number(cell.value, "%.6g") : std::string("no value")) +
             (cell.note.empty() ? "" : " (" + html_escape(cell.note) + ")") + "</title></rect>";
      const std::string label = has_value ? svg_number(cell.value, "%.3g") : cell.note;
      const bool dark = has_value && cell.note.empty() && t < 0.6;
      svg += "<text x=\"" + svg_number(x + cell_w / 2) + "\" y=\"" +
             svg_number(y + cell_h / 2 + 4) + "\"" + text_style +
             " font-size=\"11\" text-anchor=\"middle\" fill=\"" + (dark ? "#fff" : "#111") + "\">" +
             html_escape(label) + "</text>";
    }
  }
  for (std::size_t c = 0; c < x_values.size(); ++c) {
    svg += "<text x=\"" + svg_number(left + cell_w * (static_cast<double>(c) + 0.5)) + "\" y=\"" +
           svg_number(top + grid_h + 16) + "\"" + text_style + " text-anchor=\"middle\">" +
           html_escape(x_values[c]) + "</text>";
  }
  svg += "<text x=\"" + svg_number(left + grid_w / 2) + "\" y=\"" + svg_number(top + grid_h + 40) +
         "\"" + text_style + " text-anchor=\"middle\">" + html_escape(x_title) + "</text>";
  svg += "<text x=\"14\" y=\"" + svg_number(top + grid_h / 2) + "\"" + text_style +
         " text-anchor=\"middle\" transform=\"rotate(-90 14 " + svg_number(top + grid_h / 2) +
         ")\">" + html_escape(y_title) + "</text>";
  return svg + "</svg>";
}

}  // namespace wmr
