#include "tools/report/check_report_html.h"

#include <algorithm>
#include <cstdio>
#include <optional>

#include "sim/io/atomic_file.h"
#include "tools/cli/plot_script.h"
#include "tools/cli/run_report.h"
#include "tools/report/html_page.h"
#include "tools/report/html_text.h"
#include "tools/report/metric_direction.h"
#include "tools/report/path_svg.h"

namespace wmr {
namespace {

namespace fs = std::filesystem;

constexpr const char* kReferenceColour = "#8a96a3";
constexpr const char* kRunColour = "#1f6fd1";
constexpr const char* kBaselineColour = "#e8710a";

std::string status_badge(RunStatus status, bool regressed = false) {
  const std::string regression =
      regressed ? " <span class=\"badge regression\">regression</span>" : "";
  return std::string("<span class=\"badge ") + facts_of(status).badge + "\">" + to_string(status) +
         "</span>" + regression;
}

std::string verdict_class(MetricVerdict verdict) {
  switch (verdict) {
    case MetricVerdict::kWorse:
      return "worse";
    case MetricVerdict::kBetter:
      return "better";
    case MetricVerdict::kChanged:
      return "neutral";
    case MetricVerdict::kNew:
    case MetricVerdict::kMissing:
      return "missing";
    case MetricVerdict::kSame:
      break;
  }
  return "same";
}

std::vector<PathSeries> trajectory_series(const ScenarioReport& s, const fs::path& root) {
  std::vector<PathSeries> series;
  const std::optional<LogTrajectory> now = read_log_trajectory(root / s.run.folder / "log.csv");
  if (now) series.push_back({"reference", kReferenceColour, true, now->x_ref, now->y_ref});
  if (now) series.push_back({"this run", kRunColour, false, now->x, now->y});
  // Dashed on top, so that a path the same as this run's still shows.
  if (s.baseline && s.baseline->trajectory) {
    series.push_back(
        {"baseline", kBaselineColour, true, s.baseline->trajectory->x, s.baseline->trajectory->y});
  }
  return series;
}

// The last frame PNG under FOLDER/frames, relative to ROOT; nullopt when none.
std::optional<std::string> last_frame(const fs::path& root, const std::string& folder) {
  std::error_code ec;
  std::optional<fs::path> last;
  for (const fs::directory_entry& e : fs::directory_iterator(root / folder / "frames", ec)) {
    if (e.path().extension() == ".png" && e.path().filename().string()[0] != '.' &&
        (!last || e.path().filename() > *last)) {
      last = e.path().filename();
    }
  }
  if (!last) return std::nullopt;
  return folder + "/frames/" + last->string();
}

std::string thumbnail(const ScenarioReport& s, const fs::path& root) {
  if (!s.ran) return "";
  const std::string alt = " alt=\"" + html_escape(s.run.name) + "\"";
  // The inline drawing reads better at thumbnail size than plots/trajectory.png, whose
  // labels shrink to nothing, and it shows the baseline's path too.
  const std::optional<std::string> image = last_frame(root, s.run.folder);
  std::error_code ec;
  const std::string link = "<a href=\"" + html_href(s.run.folder + "/report.html") + "\">";
  if (image) {
    return link + "<img class=\"thumb\" loading=\"lazy\" src=\"" + html_href(*image) + "\"" + alt +
           "></a>";
  }
  return link + path_svg(trajectory_series(s, root), true) + "</a>";
}

// What failed: the check's message, then the regressions against the baseline.
std::string details(const CheckReport& report, const ScenarioReport& s) {
  const std::string regressed = regression_text(report, s);
  if (s.message.empty() || regressed.empty()) return s.message + regressed;
  return s.message + "; " + regressed;
}

std::string change_cell(const ScenarioReport& s, const std::string& metric, bool compared) {
  if (!compared) return "";
  const MetricChange* c = find_change(s, metric);
  if (c == nullptr) {
    return s.baseline ? "" : "<br><small class=\"new\">new</small>";
  }
  return "<br><small class=\"" + verdict_class(c->verdict) + "\">" + html_escape(change_text(*c)) +
         "</small>";
}

}  // namespace

std::string check_index_html(const CheckReport& report, const fs::path& root) {
  const bool compared = report.baseline.has_value();
  std::string body = "<p>" + html_escape(check_totals(report)) + ". ";
  if (compared) {
    body += "Against the baseline <code>" + html_escape(report.baseline->folder) +
            "</code>: " + html_escape(baseline_summary(report)) + ".";
  } else {
    body +=
        "No baseline (<code>wmrsim check --baseline DIR</code> compares with an earlier check).";
  }
  body += " <a href=\"check.md\">check.md</a></p>\n";
  // At phone width only status, scenario and the first key metric stay (class "more" is
  // hidden, html_page.cc); the rest is one tap away on the scenario's page.
  const std::vector<KeyMetric>& metrics = key_metrics();
  body +=
      "<div class=\"scroll\"><table>\n<thead><tr><th class=\"more\"></th><th>status</th>"
      "<th>scenario</th>";
  for (std::size_t i = 0; i < metrics.size(); ++i) {
    body += std::string("<th class=\"num") + (i > 0 ? " more" : "") + "\">" +
            html_escape(metrics[i].heading) + "</th>";
  }
  if (compared) body += "<th class=\"num more\">worse</th><th class=\"num more\">better</th>";
  body += "<th class=\"more\">details</th></tr></thead>\n<tbody>\n";
  for (const ScenarioReport* listed : in_reading_order(report)) {
    const ScenarioReport& s = *listed;
    const bool regressed = !regressions(report, s).empty();
    body += "<tr><td class=\"more\">" + thumbnail(s, root) + "</td><td>" +
            status_badge(s.run.status, regressed) + "</td><td class=\"name\">";
    body += s.ran ? "<a href=\"" + html_href(s.run.folder + "/report.html") + "\">" +
                        html_escape(s.run.name) + "</a>"
                  : html_escape(s.run.name);
    body += "<br><small class=\"muted\">" + html_escape(s.run.file) + "</small></td>";
    for (std::size_t i = 0; i < metrics.size(); ++i) {
      body +=
          std::string("<td class=\"num") + (i > 0 ? " more" : "") + "\">" +
          (s.ran ? html_escape(report_number(find_metric(s.run.metrics, metrics[i].metric))) : "") +
          change_cell(s, metrics[i].metric, compared) + "</td>";
    }
    if (compared) {
      int worse = 0, better = 0;
      for (const MetricChange& c : s.changes) {
        worse += c.verdict == MetricVerdict::kWorse ? 1 : 0;
        better += c.verdict == MetricVerdict::kBetter ? 1 : 0;
      }
      body += "<td class=\"num more" + std::string(worse > 0 ? " worse" : "") + "\">" +
              std::to_string(worse) + (regressed ? " ▲" : "") + "</td><td class=\"num more" +
              (better > 0 ? " better" : "") + "\">" + std::to_string(better) + "</td>";
    }
    body += "<td class=\"wrap more\">" + html_escape(details(report, s)) + "</td></tr>\n";
  }
  body += "</tbody></table></div>\n";
  if (compared && report.baseline->fail_beyond) {
    char percent[32];
    std::snprintf(percent, sizeof percent, "%g", 100.0 * *report.baseline->fail_beyond);
    body += std::string("<p class=\"muted\">▲: a metric worse by more than ") + percent +
            " % (--fail-on-regression) and by at least " + html_escape(regression_floors_text()) +
            ".</p>\n";
  }
  if (!report.missing.empty()) {
    body += "<h2>Missing: in the baseline, not checked now</h2>\n<ul>\n";
    for (const CheckedScenario& s : report.missing) {
      body += "<li>" + html_escape(s.name) + " <small class=\"muted\">" + html_escape(s.file) +
              ", was " + std::string(to_string(s.status)) + "</small></li>\n";
    }
    body += "</ul>\n";
  }
  return html_page("wmrsim check", body);
}

std::string scenario_report_html(const CheckReport& report, const ScenarioReport& s,
                                 const fs::path& root, const std::string& index_name) {
  const fs::path dir = root / s.run.folder;
  std::string body = "<p>" + status_badge(s.run.status, !regressions(report, s).empty()) + " " +
                     html_escape(details(report, s)) + "</p>\n";
  body += "<dl class=\"facts\"><dt>scenario file</dt><dd><code>" + html_escape(s.run.file) +
          "</code></dd>";
  for (const auto& [name, value] : s.facts) {
    body += "<dt>" + html_escape(name) + "</dt><dd>" + html_escape(value) + "</dd>";
  }
  if (report.baseline) {
    body += "<dt>baseline</dt><dd>" +
            (s.baseline ? "<code>" + html_escape(report.baseline->folder) + "/" +
                              html_escape(s.baseline->folder) + "</code>, " +
                              std::string(to_string(s.baseline->status))
                        : std::string("none: new scenario")) +
            "</dd>";
  }
  body += "</dl>\n";

  const bool compared = s.baseline.has_value() && !s.changes.empty();
  body +=
      "<h2>Metrics</h2>\n<div class=\"scroll\"><table>\n<thead><tr><th>metric</th>"
      "<th class=\"num\">value</th><th>expect</th><th>verdict</th>";
  if (compared)
    body += "<th class=\"num\">baseline</th><th class=\"num\">change</th><th>vs baseline</th>";
  body += "</tr></thead>\n<tbody>\n";
  for (const auto& [name, value] : s.run.metrics) {
    const auto check = std::find_if(s.checks.begin(), s.checks.end(),
                                    [&, n = name](const auto& c) { return c.metric == n; });
    body += "<tr><td><code>" + html_escape(name) + "</code></td><td class=\"num\">" +
            html_escape(report_number(value)) + "</td><td>";
    if (check != s.checks.end()) {
      body += html_escape(limit_text(*check)) + "</td><td class=\"" +
              (check->passed ? "ok\">pass" : "fail\">FAIL");
    } else {
      body += "</td><td>";
    }
    body += "</td>";
    if (compared) {
      const MetricChange* c = find_change(s, name);
      if (c != nullptr) {
        const bool regression =
            report.baseline->fail_beyond && is_regression(*c, *report.baseline->fail_beyond);
        body += "<td class=\"num\">" + html_escape(report_number(c->baseline)) +
                "</td><td class=\"num " + verdict_class(c->verdict) + "\">" +
                html_escape(change_text(*c)) + "</td><td class=\"" + verdict_class(c->verdict) +
                "\">" + to_string(c->verdict) + (regression ? " (regression)" : "") + "</td>";
      } else {
        body += "<td></td><td></td><td></td>";
      }
    }
    body += "</tr>\n";
  }
  if (compared) {
    for (const MetricChange& c : s.changes) {
      if (c.verdict != MetricVerdict::kMissing) continue;
      body += "<tr><td><code>" + html_escape(c.metric) +
              "</code></td><td></td><td></td><td></td>"
              "<td class=\"num\">" +
              html_escape(report_number(c.baseline)) +
              "</td><td></td><td class=\"missing\">only in the baseline</td></tr>\n";
    }
  }
  body += "</tbody></table></div>\n";

  body += "<h2>Trajectory</h2>\n<figure class=\"wide\">" + path_svg(trajectory_series(s, root)) +
          "<figcaption>Ground truth of this run (blue) over the reference (grey, dashed)" +
          (s.baseline && s.baseline->trajectory
               ? std::string(" and the baseline's run (orange, dashed)")
           : s.baseline ? std::string("; the baseline's log.csv is not readable")
                        : std::string("")) +
          ", from log.csv.</figcaption></figure>\n";

  std::string plots;
  std::error_code ec;
  for (const std::string& file : run_plot_names()) {
    if (!fs::is_regular_file(dir / "plots" / file, ec)) continue;
    plots += "<figure><a href=\"" + html_href("plots/" + file) + "\"><img loading=\"lazy\" src=\"" +
             html_href("plots/" + file) + "\" alt=\"" + html_escape(file) + "\"></a><figcaption>" +
             html_escape(file) + "</figcaption></figure>\n";
  }
  if (!plots.empty()) body += "<h2>Plots</h2>\n<div class=\"plots\">\n" + plots + "</div>\n";
  if (fs::is_regular_file(dir / "video.mp4", ec)) {
    // The last frame as the poster: the page shows the run before the video loads.
    const std::optional<std::string> frame = last_frame(root, s.run.folder);
    const std::string poster =
        frame ? " poster=\"" + html_href(frame->substr(s.run.folder.size() + 1)) + "\"" : "";
    body += "<h2>Video</h2>\n<video controls muted playsinline preload=\"metadata\"" + poster +
            " src=\"video.mp4\"></video>\n<p><a href=\"video.mp4\">video.mp4</a></p>\n";
  }
  body +=
      "<h2>Files</h2>\n<p><a href=\"summary.json\">summary.json</a> · <a href=\"log.csv\">"
      "log.csv</a> · <a href=\"report.md\">report.md</a></p>\n";
  return html_page(s.run.name, body,
                   "<a href=\"../index.html\">← " + html_escape(index_name) + "</a>");
}

void write_check_html(const CheckReport& report, const fs::path& root) {
  for (const ScenarioReport& s : report.scenarios) {
    if (s.ran)
      write_file_atomically(root / s.run.folder / "report.html",
                            scenario_report_html(report, s, root));
  }
  write_file_atomically(root / "index.html", check_index_html(report, root));
}

}  // namespace wmr
