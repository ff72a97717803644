#include "tools/report/sweep_report_html.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <vector>

#include "sim/io/number_text.h"
#include "sim/run/metrics.h"
#include "tools/report/check_report.h"
#include "tools/report/csv_fields.h"
#include "tools/report/heat_map_svg.h"
#include "tools/report/html_page.h"
#include "tools/report/html_text.h"

namespace wmr {
namespace {

constexpr std::size_t kMaxTableRows = 2000;
constexpr const char* kHeatMapMetric = "rms_position_error_m";

std::optional<double> as_number(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const double value = c_strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::size_t column_of(const std::vector<std::string>& header, const std::string& name) {
  return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
}

struct Axis {
  std::size_t column{0};
  std::vector<double> values;  // sorted, distinct
};

// A parameter column whose every value is a number and which takes at least 2 values.
std::optional<Axis> numeric_axis(const std::vector<std::vector<std::string>>& table,
                                 std::size_t column) {
  Axis axis{column, {}};
  for (const auto& row : table) {
    const std::optional<double> v = column < row.size() ? as_number(row[column]) : std::nullopt;
    if (!v) return std::nullopt;
    axis.values.push_back(*v);
  }
  std::sort(axis.values.begin(), axis.values.end());
  axis.values.erase(std::unique(axis.values.begin(), axis.values.end()), axis.values.end());
  if (axis.values.size() < 2) return std::nullopt;
  return axis;
}

std::string number_label(double value) { return report_number(value); }

}  // namespace

std::string sweep_report_html(const std::string& sweep_name, const std::string& header_line,
                              const std::map<std::uint64_t, std::string>& rows) {
  const std::vector<std::string> header = csv_fields(header_line);
  std::vector<std::vector<std::string>> table;
  for (const auto& [index, row] : rows) table.push_back(csv_fields(row));
  // Parameters lie between "seed" and the first metric.
  const std::size_t first_parameter = 2;
  std::size_t first_metric = header.size();
  for (std::size_t i = first_parameter; i < header.size(); ++i) {
    const auto& names = metric_names();
    if (std::find(names.begin(), names.end(), header[i]) != names.end()) {
      first_metric = i;
      break;
    }
  }
  const std::size_t status_column = column_of(header, "status");
  const std::size_t metric_column = column_of(header, kHeatMapMetric);

  std::string body = "<p>" + std::to_string(rows.size()) +
                     " runs. <a href=\"results.csv\">results.csv</a> holds every metric of "
                     "every run.</p>\n";
  std::vector<Axis> axes;
  for (std::size_t c = first_parameter; c < first_metric && axes.size() < 2; ++c) {
    if (std::optional<Axis> axis = numeric_axis(table, c)) axes.push_back(*axis);
  }
  if (axes.size() == 2 && metric_column < header.size() && status_column < header.size()) {
    const Axis& ax = axes[0];
    const Axis& ay = axes[1];
    struct Accumulator {
      double sum{0.0};
      int count{0};
      std::vector<std::string> bad;
    };
    std::vector<std::vector<Accumulator>> sums(ay.values.size(),
                                               std::vector<Accumulator>(ax.values.size()));
    for (const auto& row : table) {
      const auto at = [&](const Axis& a) {
        const double v = *as_number(row[a.column]);
        return static_cast<std::size_t>(std::lower_bound(a.values.begin(), a.values.end(), v) -
                                        a.values.begin());
      };
      Accumulator& cell = sums[at(ay)][at(ax)];
      const std::string status = status_column < row.size() ? row[status_column] : "";
      const std::optional<RunStatus> known = parse_run_status(status);
      const bool finished = known && facts_of(*known).finished;
      if (!finished) {
        if (std::find(cell.bad.begin(), cell.bad.end(), status) == cell.bad.end()) {
          cell.bad.push_back(status);
        }
      }
      const std::optional<double> v =
          metric_column < row.size() ? as_number(row[metric_column]) : std::nullopt;
      if (v && finished) {
        cell.sum += *v;
        ++cell.count;
      }
    }
    std::vector<std::vector<HeatMapCell>> cells(ay.values.size());
    for (std::size_t r = 0; r < ay.values.size(); ++r) {
      for (std::size_t c = 0; c < ax.values.size(); ++c) {
        const Accumulator& a = sums[r][c];
        HeatMapCell cell;
        cell.value = a.count > 0 ? a.sum / a.count : std::nan("");
        for (const std::string& s : a.bad) cell.note += (cell.note.empty() ? "" : ", ") + s;
        if (a.count == 0 && cell.note.empty()) cell.note = "no run";
        cells[r].push_back(cell);
      }
    }
    std::vector<std::string> x_labels, y_labels;
    for (const double v : ax.values) x_labels.push_back(number_label(v));
    for (const double v : ay.values) y_labels.push_back(number_label(v));
    body += "<h2>RMS position error [m]</h2>\n<figure>" +
            heat_map_svg(header[ax.column], x_labels, header[ay.column], y_labels, cells,
                         std::string(kHeatMapMetric) + ", mean per cell") +
            "<figcaption>Each cell is the mean over its runs that ended ok or threshold_missed; "
            "hatched cells had runs that did not.</figcaption></figure>\n";
  } else {
    body +=
        "<p class=\"muted\">No heat map: the sweep has fewer than two numeric parameters "
        "with several values.</p>\n";
  }

  std::vector<std::size_t> shown;
  for (std::size_t c = 0; c < first_metric; ++c) shown.push_back(c);
  if (status_column < header.size()) shown.push_back(status_column);
  for (const KeyMetric& k : key_metrics()) {
    const std::size_t c = column_of(header, k.metric);
    if (c < header.size()) shown.push_back(c);
  }
  body += "<h2>Runs</h2>\n<div class=\"scroll\"><table>\n<thead><tr>";
  for (const std::size_t c : shown) {
    body += "<th" + std::string(c == status_column ? "" : " class=\"num\"") + ">" +
            html_escape(header[c]) + "</th>";
  }
  body += "</tr></thead>\n<tbody>\n";
  for (std::size_t r = 0; r < table.size() && r < kMaxTableRows; ++r) {
    body += "<tr>";
    for (const std::size_t c : shown) {
      const std::string text = c < table[r].size() ? table[r][c] : "";
      if (c == status_column) {
        const bool ok = parse_run_status(text) == RunStatus::kOk;
        body +=
            "<td class=\"" + std::string(ok ? "ok" : "fail") + "\">" + html_escape(text) + "</td>";
      } else {
        const std::optional<double> v = as_number(text);
        body += "<td class=\"num\">" +
                html_escape(v && c >= first_metric ? report_number(v) : text) + "</td>";
      }
    }
    body += "</tr>\n";
  }
  body += "</tbody></table></div>\n";
  if (table.size() > kMaxTableRows) {
    body += "<p class=\"muted\">The first " + std::to_string(kMaxTableRows) + " of " +
            std::to_string(table.size()) + " runs; results.csv holds them all.</p>\n";
  }
  return html_page("Sweep: " + sweep_name, body);
}

}  // namespace wmr
