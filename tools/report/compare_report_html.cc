#include "tools/report/compare_report_html.h"

#include <array>
#include <cstdio>
#include <optional>

#include "tools/report/html_page.h"
#include "tools/report/html_text.h"
#include "tools/report/log_trajectory.h"
#include "tools/report/path_svg.h"

namespace wmr {

std::string compare_report_html(
    const std::string& scenario_name, const std::string& intro,
    const std::vector<ComparisonRow>& rows,
    const std::vector<std::pair<std::string, std::filesystem::path>>& runs,
    const std::filesystem::path& out, bool with_plots) {
  // Matplotlib's tab10, as the comparison plots use.
  static constexpr std::array<const char*, 6> kColours{"#1f77b4", "#ff7f0e", "#2ca02c",
                                                       "#d62728", "#9467bd", "#8c564b"};
  std::string body = "<p>" + html_escape(intro) +
                     " <a href=\"comparison.csv\">comparison.csv</a> · <a "
                     "href=\"comparison.md\">comparison.md</a></p>\n";
  body += "<div class=\"scroll\"><table>\n<thead><tr><th>controller</th><th>status</th>";
  for (const ComparisonColumn& c : comparison_columns()) {
    body += "<th class=\"num\">" + html_escape(c.heading) + "</th>";
  }
  body += "</tr></thead>\n<tbody>\n";
  for (const ComparisonRow& row : rows) {
    body += "<tr><td><a href=\"" + html_href(row.controller + "/report.html") + "\">" +
            html_escape(row.controller) + "</a></td><td class=\"" +
            (row.status == RunStatus::kOk ? "ok" : "fail") + "\">" + to_string(row.status) +
            "</td>";
    for (const ComparisonColumn& c : comparison_columns()) {
      char text[32];
      std::snprintf(text, sizeof text, "%.4g", comparison_value(row.metrics, c.metric));
      body += "<td class=\"num\">" + std::string(text) + "</td>";
    }
    body += "</tr>\n";
  }
  body += "</tbody></table></div>\n";

  std::vector<PathSeries> series;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::optional<LogTrajectory> t = read_log_trajectory(runs[i].second / "log.csv");
    if (!t) continue;
    if (series.empty()) series.push_back({"reference", "#8a96a3", true, t->x_ref, t->y_ref});
    series.push_back({runs[i].first, kColours[i % kColours.size()], false, t->x, t->y});
  }
  body += "<h2>Trajectories</h2>\n<figure class=\"wide\">" + path_svg(series) +
          "<figcaption>Ground truth of each controller's run over the reference (grey, dashed), "
          "from log.csv.</figcaption></figure>\n";
  if (with_plots) {
    body += "<h2>Plots</h2>\n<div class=\"plots\">\n";
    std::error_code ec;
    for (const char* file : {"compare_trajectory.png", "compare_error.png"}) {
      if (!std::filesystem::is_regular_file(out / "plots" / file, ec)) continue;
      body += "<figure><a href=\"plots/" + std::string(file) +
              "\"><img loading=\"lazy\" src=\"plots/" + file + "\" alt=\"" + file +
              "\"></a><figcaption>" + file + "</figcaption></figure>\n";
    }
    body += "</div>\n";
  }
  return html_page("Controller comparison: " + scenario_name, body);
}

}  // namespace wmr
