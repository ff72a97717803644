#include "tools/compare_command.h"

#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "sim/atomic_file.h"
#include "sim/input_error.h"
#include "sim/run_execution.h"
#include "sim/scenario_loader.h"
#include "sim/summary_writer.h"
#include "tools/command_guard.h"
#include "tools/comparison_table.h"
#include "tools/exit_codes.h"
#include "tools/plot_script.h"
#include "tools/run_report.h"
#include "tools/stop_on_signal.h"

namespace wmr {
namespace {

namespace fs = std::filesystem;

struct CompareOptions {
  fs::path scenario;
  std::string controllers{"improved_smc,classic_smc,kanayama"};
  std::string out;   // empty: out/<scenario name>_compare
  std::string mode;  // empty: the scenario's
  bool no_plots{false};
};

std::vector<ControllerType> parse_controllers(const std::string& list) {
  const std::vector<std::pair<std::string, ControllerType>> known{
      {"improved_smc", ControllerType::kImprovedSmc},
      {"classic_smc", ControllerType::kClassicSmc},
      {"kanayama", ControllerType::kKanayama}};
  std::vector<ControllerType> types;
  std::stringstream items(list);
  std::string item;
  while (std::getline(items, item, ',')) {
    ControllerType type{};
    bool found = false;
    for (const auto& [name, t] : known) {
      if (name == item) {
        type = t;
        found = true;
      }
    }
    if (!found) {
      throw InputError(
          "--controllers: unknown controller, expected a comma-separated list of "
          "improved_smc, classic_smc, kanayama (got \"" +
          item + "\")");
    }
    for (const ControllerType t : types) {
      if (t == type) throw InputError("--controllers: listed twice (got \"" + item + "\")");
    }
    types.push_back(type);
  }
  if (types.empty()) throw InputError("--controllers: expected at least one controller (got \"\")");
  return types;
}

std::string markdown_document(const Scenario& scenario, const std::vector<ComparisonRow>& rows,
                              bool with_plots) {
  char period[32];
  std::snprintf(period, sizeof period, "%g", scenario.controller.period);
  std::string md = "# Controller comparison: " + scenario.name + "\n\n";
  md += "Scenario `" + scenario.source.string() + "`, " + to_string(scenario.mode) + " mode, " +
        to_string(scenario.feedback) + " feedback, control period " + period +
        " s. Gains: the scenario's for " + to_string(scenario.controller.type) +
        ", `wmrsim compare` defaults for the others (tools/compare_command.h).\n\n";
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
    const std::vector<ControllerType> types = parse_controllers(options.controllers);
    ScenarioLoadOptions load_options;
    if (!options.mode.empty()) {
      load_options.mode_override =
          options.mode == "kinematic" ? PlantMode::kKinematic : PlantMode::kPhysics;
    }
    const Scenario base = load_scenario(options.scenario, load_options);
    const fs::path out =
        options.out.empty() ? fs::path("out") / (base.name + "_compare") : fs::path(options.out);
    std::vector<ComparisonRow> rows;
    std::vector<std::pair<std::string, fs::path>> runs;
    int code = kExitOk;
    {
      StopOnSignal stop;
      for (const ControllerType type : types) {
        Scenario scenario = base;
        scenario.controller = comparison_controller(base, type);
        scenario.expect.clear();
        const std::string name = to_string(type);
        const fs::path dir = out / name;
        const RunOutcome outcome = execute_run(scenario, dir, {}, stop.flag());
        write_run_report(scenario, outcome, dir);
        rows.push_back({name, to_string(outcome.result.status), outcome.result.metrics});
        runs.emplace_back(name, dir);
        std::printf("  %-13s %-12s rms position error %.4f m, settling %.2f s\n", name.c_str(),
                    to_string(outcome.result.status), outcome.result.metrics.rms_position_error_m,
                    outcome.result.metrics.settling_time_s);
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
        std::fprintf(stderr, "wmrsim: error: %s\n", e.what());
        code = worse_exit_code(code, kExitInternalError);
      }
    }
    write_file_atomically(out / "comparison.csv", comparison_csv(rows));
    write_file_atomically(out / "comparison.md", markdown_document(base, rows, plotted));
    std::printf("wmrsim compare: %s, %zu controllers: wrote %s and %s\n", base.name.c_str(),
                rows.size(), (out / "comparison.md").string().c_str(),
                (out / "comparison.csv").string().c_str());
    return code;
  });
}

}  // namespace

ControllerConfig comparison_controller(const Scenario& scenario, ControllerType type) {
  ControllerConfig config = scenario.controller;
  config.type = type;
  if (type == scenario.controller.type) return config;
  switch (type) {
    case ControllerType::kImprovedSmc:
      config.improved_smc = ImprovedSlidingModeGains{};  // all 1, a = 0
      break;
    case ControllerType::kClassicSmc:
      config.classic_smc = ClassicSlidingModeGains{};  // all 1, pure sgn
      break;
    case ControllerType::kKanayama:
      config.kanayama = KanayamaGains{.kx = 1.0, .ky = 1.0, .ktheta = 2.0};
      break;
  }
  return config;
}

void add_compare_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<CompareOptions>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "Run one scenario with several controllers and tabulate and plot the results");
  cmd->add_option("scenario", options->scenario, "Scenario YAML file")->required();
  cmd->add_option("--controllers", options->controllers,
                  "Comma-separated: improved_smc, classic_smc, kanayama")
      ->capture_default_str();
  cmd->add_option("--out", options->out, "Output folder (default: out/<scenario name>_compare)");
  cmd->add_option("--mode", options->mode, "Override the scenario's mode")
      ->check(CLI::IsMember({"kinematic", "physics"}));
  cmd->add_flag("--no-plots", options->no_plots, "Write the tables only");
  cmd->final_callback([options, &exit_code] { exit_code = compare(*options); });
}

}  // namespace wmr
