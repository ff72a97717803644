#include "tools/cli/compare_command.h"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "sim/execution/run_execution.h"
#include "sim/io/atomic_file.h"
#include "sim/io/input_error.h"
#include "sim/io/message_text.h"
#include "sim/run/run_status.h"
#include "sim/scenario/controller_registry.h"
#include "sim/scenario/scenario_loader.h"
#include "tools/cli/command_guard.h"
#include "tools/cli/comparison_table.h"
#include "tools/cli/load_warnings.h"
#include "tools/cli/mode_option.h"
#include "tools/cli/plot_script.h"
#include "tools/cli/run_report.h"
#include "tools/cli/set_option.h"
#include "tools/cli/stop_on_signal.h"
#include "tools/report/check_report_html.h"
#include "tools/report/compare_report_html.h"
#include "tools/report/ran_scenario_report.h"

namespace wmr {
namespace {

namespace fs = std::filesystem;

struct CompareOptions {
  fs::path scenario;
  std::string controllers;  // comma-separated; empty: the scenario's own law, then the registry
  std::string out;          // empty: out/<scenario name>_compare
  std::optional<PlantMode> mode;  // unset: the scenario's
  bool no_plots{false};
  std::vector<std::string> settings;  // --set KEY=VALUE, in order
  std::vector<std::string> gains;     // --gains LAW.GAIN=VALUE, in order
};

std::string registered_controllers() {
  std::string names;
  for (const std::string& name : controller_registry().names()) {
    names += (names.empty() ? "" : ",") + name;
  }
  return names;
}

/// What --controllers may name for `scenario`: its own plugin or Python law first (as
/// `plugin` or `python`), when it has one, then every registered law.
std::vector<std::string> known_controllers(const Scenario& scenario) {
  std::vector<std::string> names;
  if (scenario.controller.plugin) names.push_back(scenario.controller.type);
  for (const std::string& name : controller_registry().names()) names.push_back(name);
  return names;
}

std::vector<std::string> parse_controllers(const std::string& list, const Scenario& scenario) {
  const std::vector<std::string> known = known_controllers(scenario);
  if (list.empty()) return known;
  std::vector<std::string> types;
  std::stringstream items(list);
  std::string item;
  while (std::getline(items, item, ',')) {
    if (std::find(known.begin(), known.end(), item) == known.end()) {
      std::string names;
      for (const std::string& name : known) names += (names.empty() ? "" : ", ") + name;
      throw InputError("--controllers: unknown controller, expected a comma-separated list of " +
                       names + " (got \"" + item + "\")");
    }
    if (std::find(types.begin(), types.end(), item) != types.end()) {
      throw InputError("--controllers: listed twice (got \"" + item + "\")");
    }
    types.push_back(item);
  }
  if (types.empty()) throw InputError("--controllers: expected at least one controller (got \"\")");
  return types;
}

// What was compared: scenario file, mode, feedback, period and whose gains. `code`
// wraps names in backticks (Markdown) or not (HTML, which escapes the text).
std::string comparison_intro(const Scenario& scenario,
                             const std::vector<std::pair<std::string, std::string>>& gains,
                             const char* code) {
  std::string given;
  for (const auto& [key, value] : gains) given += (given.empty() ? "" : ", ") + key + "=" + value;
  char period[32];
  std::snprintf(period, sizeof period, "%g", scenario.controller.period);
  return std::string("Scenario ") + code + scenario.source.string() + code + ", " +
         to_string(scenario.mode) + " mode, " + to_string(scenario.feedback) +
         " feedback, control period " + period + " s. Gains: the scenario's for " +
         controller_name(scenario.controller) +
         (scenario.controller.plugin ? " (" + scenario.controller.type + " " + code +
                                           scenario.controller.plugin->file.string() + code + ")"
                                     : std::string()) +
         ", each law's registered defaults for the others (" + code + "default_gains" + code +
         " in " + code + "sim/scenario/builtin_controllers.cc" + code + ")" +
         (given.empty() ? std::string() : std::string("; --gains ") + code + given + code) + ".";
}

std::string markdown_document(const Scenario& scenario,
                              const std::vector<std::pair<std::string, std::string>>& gains,
                              const std::vector<ComparisonRow>& rows, bool with_plots) {
  std::string md = "# Controller comparison: " + scenario.name + "\n\n";
  md += comparison_intro(scenario, gains, "`") + "\n\n";
  md += comparison_markdown(rows);
  if (with_plots) {
    md +=
        "\n![Trajectories](plots/compare_trajectory.png)\n\n"
        "![Tracking errors](plots/compare_error.png)\n";
  }
  return md;
}

int compare(const CompareOptions& options) {
  return guarded_exit_code([&]() -> int {
    ScenarioLoadOptions load_options;
    load_options.mode_override = options.mode;
    load_options.override_label = kSetOptionLabel;
    const Scenario base =
        load_scenario(options.scenario, overrides_of(options.settings), load_options);
    print_load_warnings(base);
    const std::vector<std::string> types = parse_controllers(options.controllers, base);
    const std::vector<std::pair<std::string, std::string>> gains =
        parse_gain_settings(options.gains);
    // Rows and folders are named by the law: a plugin or Python law by its own name().
    std::vector<std::string> names;
    for (const std::string& type : types) {
      Scenario scenario = base;
      scenario.controller = comparison_controller(base, type, gains);
      const std::string name = controller_name(scenario.controller);
      if (std::find(names.begin(), names.end(), name) != names.end()) {
        throw InputError(
            "--controllers: the scenario's " + base.controller.type + " law is named " + name +
            " like a registered law; list only one of them (got \"" + options.controllers + "\")");
      }
      names.push_back(name);
    }
    const fs::path out =
        options.out.empty() ? fs::path("out") / (base.name + "_compare") : fs::path(options.out);
    std::vector<ComparisonRow> rows;
    std::vector<std::pair<std::string, fs::path>> runs;
    CheckReport pages;  // each controller's run, for its report.html (no baseline)
    int code = kExitOk;
    {
      StopOnSignal stop;
      for (std::size_t i = 0; i < types.size(); ++i) {
        const std::string& name = names[i];
        Scenario scenario = base;
        scenario.controller = comparison_controller(base, types[i], gains);
        scenario.expect.clear();
        const fs::path dir = out / name;
        const RunOutcome outcome = execute_run(scenario, dir, {}, stop.flag());
        write_run_report(scenario, outcome, dir);
        // The page a browser opens, as check writes it; report.md stays for Markdown viewers.
        pages.scenarios.push_back(
            ran_scenario_report(scenario, outcome, options.scenario.string(), name));
        write_file_atomically(
            dir / "report.html",
            scenario_report_html(pages, pages.scenarios.back(), out, "the comparison"));
        rows.push_back({name, outcome.result.status, outcome.metrics});
        runs.emplace_back(name, dir);
        std::printf("  %-13s %-12s rms position error %.4f m, settling %.2f s\n", name.c_str(),
                    to_string(outcome.result.status), outcome.metrics.rms_position_error_m,
                    outcome.metrics.settling_time_s);
        if (outcome.result.status == RunStatus::kInterrupted) return kExitInterrupted;
        code = worse_exit_code(code, exit_code_for(outcome.result.status));
      }
    }
    bool plotted = false;
    if (!options.no_plots) {
      try {
        write_comparison_plots(out, runs);
        plotted = true;
      } catch (const PlotError& e) {
        print_error(e.what());
        code = worse_exit_code(code, kExitInternalError);
      }
    }
    write_file_atomically(out / "comparison.csv", comparison_csv(rows));
    write_file_atomically(out / "comparison.md", markdown_document(base, gains, rows, plotted));
    write_file_atomically(out / "index.html",
                          compare_report_html(base.name, comparison_intro(base, gains, ""), rows,
                                              runs, out, plotted));
    std::printf("wmrsim compare: %s, %zu controllers: wrote %s, %s and %s\n", base.name.c_str(),
                rows.size(), (out / "comparison.md").string().c_str(),
                (out / "comparison.csv").string().c_str(), (out / "index.html").string().c_str());
    return code;
  });
}

}  // namespace

ControllerConfig comparison_controller(
    const Scenario& scenario, const std::string& type,
    const std::vector<std::pair<std::string, std::string>>& gains) {
  ControllerConfig config = scenario.controller;
  if (type != scenario.controller.type) {
    config.type = type;
    config.gains = default_gains(*controller_registry().find(type));
    config.plugin.reset();
  }
  if (config.plugin) return config;  // its parameters are the scenario's (--set)
  std::vector<ScenarioOverride> own;
  for (const auto& [key, value] : gains) {
    if (key.substr(0, key.find('.')) == type) own.push_back({key.substr(key.find('.') + 1), value});
  }
  if (!own.empty()) config.gains = law_gains_with(type, config.gains, own, "--gains");
  return config;
}

std::vector<std::pair<std::string, std::string>> parse_gain_settings(
    const std::vector<std::string>& settings) {
  std::vector<std::pair<std::string, std::string>> gains;
  for (const std::string& setting : settings) {
    const std::size_t equals = setting.find('=');
    const std::size_t dot = setting.find('.');
    if (equals == std::string::npos || dot == std::string::npos || dot == 0 || dot + 1 >= equals) {
      throw InputError("--gains: expected LAW.GAIN=VALUE, e.g. kanayama.kx=2 (got " +
                       quoted_text(setting) + ")");
    }
    const std::string law = setting.substr(0, dot);
    if (controller_registry().find(law) == nullptr) {
      throw InputError("--gains: " + quoted_text(law) + " is no registered law, expected one of " +
                       registered_controllers() + " (got " + quoted_text(setting) +
                       "); a plugin's parameters are the scenario's: --set "
                       "controller.parameters.NAME=VALUE");
    }
    gains.emplace_back(setting.substr(0, equals), setting.substr(equals + 1));
  }
  return gains;
}

void add_compare_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<CompareOptions>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "Run one scenario with several controllers and tabulate and plot the results");
  cmd->add_option("scenario", options->scenario, "Scenario YAML file")->required();
  cmd->add_option("--controllers", options->controllers,
                  "Comma-separated laws: registered ones (" + registered_controllers() +
                      "), and plugin or python for the scenario's own plugin or Python law "
                      "(default: the scenario's own law, if any, then every registered law)");
  cmd->add_option("--out", options->out, "Output folder (default: out/<scenario name>_compare)");
  add_mode_option(*cmd, options->mode, "Override the scenario's mode");
  add_set_option(*cmd, options->settings);
  cmd->add_option("--gains", options->gains,
                  "LAW.GAIN=VALUE: a gain of a compared law (repeatable), e.g. kanayama.kx=2; "
                  "the others keep the scenario's (its own law) or the law's defaults")
      ->type_name("LAW.GAIN=VALUE")
      ->allow_extra_args(false);
  cmd->add_flag("--no-plots", options->no_plots, "Write the tables only");
  cmd->final_callback([options, &exit_code] { exit_code = compare(*options); });
}

}  // namespace wmr
