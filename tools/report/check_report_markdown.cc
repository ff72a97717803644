#include "tools/report/check_report_markdown.h"

#include <cstdio>

#include "tools/report/html_text.h"
#include "tools/report/metric_direction.h"

namespace wmr {
namespace {

// Text safe in a Markdown table cell: no column break, no raw HTML, one line.
std::string cell(const std::string& text) {
  std::string out;
  for (const char c : html_escape(text)) {
    if (c == '|') {
      out += "\\|";
    } else if (c == '\n' || c == '\r') {
      out += ' ';
    } else if (c == '*' || c == '_' || c == '`' || c == '[' || c == ']' || c == '\\') {
      out += '\\';
      out += c;
    } else {
      out += c;
    }
  }
  return out;
}

std::string status_cell(const CheckReport& report, const ScenarioReport& s) {
  const std::string regressed = regressions(report, s).empty() ? "" : ", **regression**";
  const std::string status = to_string(s.run.status);
  return (s.run.status == RunStatus::kOk ? status : "**" + status + "**") + regressed;
}

std::string change_rows(const CheckReport& report, bool worse) {
  std::string rows;
  for (const ScenarioReport& s : report.scenarios) {
    const bool failing = report.baseline && report.baseline->fail_beyond.has_value();
    for (const MetricChange& c : s.changes) {
      const bool pick = worse ? (failing ? is_regression(c, *report.baseline->fail_beyond)
                                         : c.verdict == MetricVerdict::kWorse)
                              : c.verdict == MetricVerdict::kBetter;
      if (!pick) continue;
      rows += "| " + cell(s.run.name) + " | `" + c.metric + "` | " + report_number(c.baseline) +
              " | " + report_number(c.current) + " | " + change_text(c) + " |\n";
    }
  }
  return rows;
}

}  // namespace

std::string check_report_markdown(const CheckReport& report) {
  std::string md = "## wmrsim check: " + cell(check_totals(report)) + "\n\n";
  const bool compared = report.baseline.has_value();
  if (compared) {
    md += "Against the baseline `" + cell(report.baseline->folder) +
          "`: " + cell(baseline_summary(report)) + ".\n\n";
  }
  md += "| scenario | status |";
  std::string rule = "| --- | --- |";
  for (const KeyMetric& k : key_metrics()) {
    md += std::string(" ") + k.heading + " |";
    rule += " ---: |";
    if (compared) {
      md += " change |";
      rule += " ---: |";
    }
  }
  if (compared) {
    md += " worse | better |";
    rule += " ---: | ---: |";
  }
  md += "\n" + rule + "\n";
  for (const ScenarioReport* listed : in_reading_order(report)) {
    const ScenarioReport& s = *listed;
    // Appended piece by piece: `" " + std::string` trips GCC 12's -Wrestrict false positive.
    md += "| ";
    if (s.ran) {
      md += '[';
      md += cell(s.run.name);
      md += "](";
      md += html_href(s.run.folder + "/report.md");
      md += ')';
    } else {
      md += cell(s.run.name);
    }
    md += " | " + status_cell(report, s) + " |";
    int worse = 0, better = 0;
    for (const MetricChange& c : s.changes) {
      worse += c.verdict == MetricVerdict::kWorse ? 1 : 0;
      better += c.verdict == MetricVerdict::kBetter ? 1 : 0;
    }
    for (const KeyMetric& k : key_metrics()) {
      md += ' ';
      md += s.ran ? report_number(find_metric(s.run.metrics, k.metric)) : "";
      md += " |";
      if (!compared) continue;
      const MetricChange* c = find_change(s, k.metric);
      const std::string text = c == nullptr ? (s.baseline ? "" : "new") : change_text(*c);
      md += ' ';
      md += c != nullptr && c->verdict == MetricVerdict::kWorse ? "**" + text + "**" : text;
      md += " |";
    }
    if (compared) {
      md += ' ';
      md += std::to_string(worse) + " | " + std::to_string(better) + " |";
    }
    md += "\n";
  }
  if (!compared) return md;

  const bool failing = report.baseline->fail_beyond.has_value();
  const std::string header =
      "| scenario | metric | baseline | now | change |\n"
      "| --- | --- | ---: | ---: | ---: |\n";
  char heading[96];
  if (failing) {
    std::snprintf(heading, sizeof heading, "\n### Regressions beyond %g %%\n\n",
                  100.0 * *report.baseline->fail_beyond);
  } else {
    std::snprintf(heading, sizeof heading, "\n### Worse\n\n");
  }
  md += heading;
  if (failing) {
    // The floors keep run-to-run noise (one clipped step more) from failing the check.
    md += std::string("A regression is worse by more than the percentage and by at least ") +
          regression_floors_text() + ".\n\n";
  }
  const std::string worse = change_rows(report, true);
  md += worse.empty() ? std::string("None.\n") : header + worse;
  const std::string better = change_rows(report, false);
  md += "\n### Better\n\n" + (better.empty() ? std::string("None.\n") : header + better);
  if (!report.missing.empty()) {
    md += "\n### Missing (in the baseline, not checked now)\n\n";
    for (const CheckedScenario& s : report.missing) {
      md += "- " + cell(s.name) + " (`" + cell(s.file) + "`, was " + to_string(s.status) + ")\n";
    }
  }
  md += "\n<details><summary>Every metric against the baseline</summary>\n\n";
  for (const ScenarioReport& s : report.scenarios) {
    md += "#### " + cell(s.run.name) + "\n\n";
    if (!s.baseline) {
      md += "New: not in the baseline.\n\n";
      continue;
    }
    if (s.changes.empty()) {
      md += "Not compared: " + cell(s.ran ? "the baseline's run" : "this run") +
            " has no metrics (" + to_string(s.ran ? s.baseline->status : s.run.status) + ").\n\n";
      continue;
    }
    md += "| metric | baseline | now | change | verdict |\n| --- | ---: | ---: | ---: | --- |\n";
    for (const MetricChange& c : s.changes) {
      md += "| `" + c.metric + "` | " + report_number(c.baseline) + " | " +
            report_number(c.current) + " | " + change_text(c) + " | " +
            (c.verdict == MetricVerdict::kWorse ? "**worse**" : to_string(c.verdict)) + " |\n";
    }
    md += "\n";
  }
  md += "</details>\n";
  return md;
}

}  // namespace wmr
