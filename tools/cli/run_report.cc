#include "tools/cli/run_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/io/atomic_file.h"
#include "tools/cli/plot_script.h"

namespace wmr {
namespace {

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

// "pose_error.png" -> "Pose error".
std::string caption(std::string file) {
  file = file.substr(0, file.rfind('.'));
  std::replace(file.begin(), file.end(), '_', ' ');
  if (!file.empty()) file[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(file[0])));
  return file;
}

}  // namespace

std::string limit_text(const ExpectationResult& check) {
  if (check.min && check.max) return number(*check.min) + " <= x <= " + number(*check.max);
  if (check.max) return "<= " + number(*check.max);
  if (check.min) return ">= " + number(*check.min);
  return "";
}

std::string miss_text(const ExpectationResult& check) {
  std::string text = check.metric + " = " + number(check.value);
  if (!std::isfinite(check.value)) return text + " (not finite), limit " + limit_text(check);
  if (check.max && check.value > *check.max) return text + " > max " + number(*check.max);
  if (check.min && check.value < *check.min) return text + " < min " + number(*check.min);
  return text + ", limit " + limit_text(check);
}

std::string run_report_markdown(const Scenario& scenario, const RunOutcome& outcome,
                                const std::filesystem::path& out) {
  const RunResult& result = outcome.result;
  std::string md = "# " + scenario.name + "\n\n";
  md += "| | |\n| --- | --- |\n";
  md += "| scenario file | `" + scenario.source.string() + "` |\n";
  md += "| robot | " + scenario.robot.name + " |\n";
  md += std::string("| mode | ") + to_string(scenario.mode) + " |\n";
  md += "| controller | " + controller_name(scenario.controller) +
        (scenario.controller.plugin ? " (" + scenario.controller.type + " `" +
                                          scenario.controller.plugin->file.string() + "`)"
                                    : std::string()) +
        " |\n";
  md += std::string("| feedback | ") + to_string(scenario.feedback) + " |\n";
  md += std::string("| status | **") + to_string(result.status) + "**" +
        (result.reason.empty() ? "" : ": " + result.reason) + " |\n";
  md += "| steps | " + std::to_string(result.steps) + " |\n";
  md += "| simulated time | " + number(result.simulated_time) + " s |\n";
  md += "| wall time | " + number(outcome.wall_time) + " s |\n\n";

  md += "## Metrics\n\n| metric | value | expect | verdict |\n| --- | ---: | --- | --- |\n";
  for (const auto& [name, value] : metric_values(outcome.metrics)) {
    const auto check = std::find_if(outcome.checks.begin(), outcome.checks.end(),
                                    [&, n = name](const auto& c) { return c.metric == n; });
    md += "| `" + std::string(name) + "` | " + number(value) + " | ";
    if (check != outcome.checks.end()) {
      md += limit_text(*check) + " | " + (check->passed ? "pass" : "**FAIL**");
    } else {
      md += " | ";
    }
    md += " |\n";
  }

  std::string plots;
  std::error_code ec;
  for (const std::string& file : run_plot_names()) {
    if (std::filesystem::is_regular_file(out / "plots" / file, ec)) {
      plots += "![" + caption(file) + "](plots/" + file + ")\n\n";
    }
  }
  if (!plots.empty()) md += "\n## Plots\n\n" + plots;
  if (std::filesystem::is_regular_file(out / "video.mp4", ec)) {
    md += "\n## Video\n\n[video.mp4](video.mp4)\n";
  }
  return md;
}

void write_run_report(const Scenario& scenario, const RunOutcome& outcome,
                      const std::filesystem::path& out) {
  write_file_atomically(out / "report.md", run_report_markdown(scenario, outcome, out));
}

}  // namespace wmr
