#include "tools/report/path_svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "tools/report/html_text.h"
#include "tools/report/svg_number.h"

namespace wmr {
std::string path_svg(const std::vector<PathSeries>& series, bool thumbnail) {
  double x_min = std::numeric_limits<double>::infinity(), x_max = -x_min;
  double y_min = x_min, y_max = -x_min;
  for (const PathSeries& s : series) {
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      x_min = std::min(x_min, s.x[i]);
      x_max = std::max(x_max, s.x[i]);
      y_min = std::min(y_min, s.y[i]);
      y_max = std::max(y_max, s.y[i]);
    }
  }
  if (!(x_min <= x_max)) x_min = x_max = y_min = y_max = 0.0;
  // Equal scales: the larger span sets metres per pixel; a point-like path gets 1 m.
  const double span = std::max({x_max - x_min, y_max - y_min, 1e-3});
  const double width = thumbnail ? 120.0 : 640.0;
  const double margin = thumbnail ? 6.0 : 34.0;
  // A full-size picture takes the paths' aspect (within limits), so that a straight line
  // does not sit in a tall empty frame.
  const double aspect = std::max(y_max - y_min, span * 1e-3) / std::max(x_max - x_min, span * 1e-3);
  const double height =
      thumbnail ? 80.0 : std::clamp((width - 2 * margin) * aspect + 2 * margin, 200.0, 520.0);
  const double scale = std::min((width - 2 * margin) / std::max(x_max - x_min, span * 1e-3),
                                (height - 2 * margin) / std::max(y_max - y_min, span * 1e-3));
  const double x_mid = 0.5 * (x_min + x_max), y_mid = 0.5 * (y_min + y_max);
  const auto px = [&](double x) { return width / 2 + (x - x_mid) * scale; };
  const auto py = [&](double y) { return height / 2 - (y - y_mid) * scale; };

  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " +
                    svg_number(width, "%.0f") + " " + svg_number(height, "%.0f") + "\"" +
                    (thumbnail ? " class=\"thumb\"" : "") + " role=\"img\">";
  svg += "<rect x=\"0.5\" y=\"0.5\" width=\"" + svg_number(width - 1) + "\" height=\"" +
         svg_number(height - 1) + "\" fill=\"#fff\" stroke=\"#d5dbe1\"/>";
  for (const PathSeries& s : series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    if (n == 0) continue;
    svg += "<polyline fill=\"none\" stroke=\"" + html_escape(s.color) + "\" stroke-width=\"" +
           (thumbnail ? "1.2" : "1.8") + "\"" + (s.dashed ? " stroke-dasharray=\"6 4\"" : "") +
           " points=\"";
    for (std::size_t i = 0; i < n; ++i) {
      if (i > 0) svg += ' ';
      svg += svg_number(px(s.x[i]));
      svg += ',';
      svg += svg_number(py(s.y[i]));
    }
    svg += "\"><title>" + html_escape(s.label) + "</title></polyline>";
  }
  if (!thumbnail) {
    const std::string text_style = "font-size=\"15\" fill=\"#5b6570\" font-family=\"sans-serif\"";
    svg += "<text x=\"" + svg_number(margin) + "\" y=\"" + svg_number(height - 10) + "\" " +
           text_style + ">x " + svg_number(x_min, "%.2f") + " … " + svg_number(x_max, "%.2f") +
           " m</text>";
    svg += "<text x=\"" + svg_number(width - margin) + "\" y=\"" + svg_number(height - 10) + "\" " +
           text_style + " text-anchor=\"end\">y " + svg_number(y_min, "%.2f") + " … " +
           svg_number(y_max, "%.2f") + " m (equal scales)</text>";
    double legend_x = margin;
    for (const PathSeries& s : series) {
      if (std::min(s.x.size(), s.y.size()) == 0) continue;
      svg += "<line x1=\"" + svg_number(legend_x) + "\" y1=\"16\" x2=\"" +
             svg_number(legend_x + 22) + "\" y2=\"16\" stroke=\"" + html_escape(s.color) +
             "\" stroke-width=\"2.5\"" + (s.dashed ? " stroke-dasharray=\"6 4\"" : "") + "/>";
      svg += "<text x=\"" + svg_number(legend_x + 27) + "\" y=\"20\" " + text_style + ">" +
             html_escape(s.label) + "</text>";
      legend_x += 44.0 + 8.5 * static_cast<double>(s.label.size());
    }
  }
  return svg + "</svg>";
}

}  // namespace wmr
