#include "tools/cli/run_command.h"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "sim/execution/run_execution.h"
#include "sim/io/atomic_file.h"
#include "sim/io/input_error.h"
#include "sim/run/run_status.h"
#include "sim/scenario/scenario_loader.h"
#include "tools/cli/command_guard.h"
#include "tools/cli/load_warnings.h"
#include "tools/cli/mode_option.h"
#include "tools/cli/plot_script.h"
#include "tools/cli/run_files_written.h"
#include "tools/cli/run_output_folder.h"
#include "tools/cli/run_report.h"
#include "tools/cli/run_with_frames.h"
#include "tools/cli/set_option.h"
#include "tools/cli/stop_on_signal.h"

namespace wmr {
namespace {

struct RunOptions {
  std::filesystem::path scenario;
  std::string out;                // empty: out/<scenario name>
  std::optional<PlantMode> mode;  // unset: the scenario's
  bool allow_huge{false};
  bool quiet{false};
  bool frames{false};                 // frames/000000.png ... (render/)
  bool video{false};                  // video.mp4 (render/)
  bool plots{false};                  // plots/*.png via tools/plots/plot_run.py
  std::vector<std::string> settings;  // --set KEY=VALUE, in order
};

void print_report(const Scenario& scenario, const RunOutcome& outcome) {
  const RunResult& result = outcome.result;
  std::printf("wmrsim: %s (%s mode, %s, %s feedback): %s\n", scenario.name.c_str(),
              to_string(scenario.mode), controller_name(scenario.controller).c_str(),
              to_string(scenario.feedback), to_string(result.status));
  if (!result.reason.empty()) std::printf("  %s\n", result.reason.c_str());
  std::printf("  %ld steps, %.3f s simulated in %.3f s\n", result.steps, result.simulated_time,
              outcome.wall_time);
  const Metrics& m = outcome.metrics;
  std::printf("  rms position error %.4f m, final %.4f m, rms heading error %.4f rad\n",
              m.rms_position_error_m, m.final_position_error_m, m.rms_heading_error_rad);
  if (!outcome.checks.empty()) {
    std::printf("  %-28s %12s %22s  %s\n", "expect", "value", "limit", "verdict");
    for (const ExpectationResult& c : outcome.checks) {
      char limit[64] = "";
      if (c.min && c.max) {
        std::snprintf(limit, sizeof limit, "%g <= x <= %g", *c.min, *c.max);
      } else if (c.max) {
        std::snprintf(limit, sizeof limit, "<= %g", *c.max);
      } else if (c.min) {
        std::snprintf(limit, sizeof limit, ">= %g", *c.min);
      }
      std::printf("  %-28s %12.6g %22s  %s\n", c.metric.c_str(), c.value, limit,
                  c.passed ? "pass" : "FAIL");
    }
  }
}

int run(const RunOptions& options) {
  return guarded_exit_code([&]() -> int {
    ScenarioLoadOptions load_options;
    load_options.mode_override = options.mode;
    load_options.allow_huge_runs = options.allow_huge;
    load_options.override_label = kSetOptionLabel;
    const Scenario scenario =
        load_scenario(options.scenario, overrides_of(options.settings), load_options);
    print_load_warnings(scenario);
    const std::filesystem::path out = options.out.empty()
                                          ? std::filesystem::path("out") / scenario.name
                                          : std::filesystem::path(options.out);
    const RunOutputFolder folder(out);
    RunOutcome outcome;
    {
      StopOnSignal stop;
      outcome = execute_run_with_frames(scenario, out, FrameOutputs{options.frames, options.video},
                                        stop.flag());
    }
    if (!options.quiet) print_report(scenario, outcome);
    if (outcome.result.status == RunStatus::kDiverged ||
        outcome.result.status == RunStatus::kLostPath) {
      // "diverged at step N (t = ...): why", or a reason of the whole run as it stands.
      const std::string& reason = outcome.result.reason;
      std::fprintf(stderr, "wmrsim: error: %s: %s%s\n", options.scenario.string().c_str(),
                   reason.starts_with("step ") ? "diverged at " : "", reason.c_str());
    }
    int code = exit_code_for(outcome.result.status);
    if (options.plots && outcome.result.status != RunStatus::kInterrupted) {
      try {
        write_run_plots(out);
      } catch (const PlotError& e) {
        // The tracking verdict stands; missing plots only turn success into failure.
        print_error(e.what());
        if (code == kExitOk) code = kExitInternalError;
      }
    }
    write_run_report(scenario, outcome, out);  // last: it links the plots and video present
    if (!options.quiet) {
      std::printf("  wrote %s: %s\n", out.string().c_str(), run_files_written(out).c_str());
    }
    return code;
  });
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Run one scenario and write log.csv and summary.json");
  cmd->add_option("scenario", options->scenario, "Scenario YAML file")->required();
  cmd->add_option("--out", options->out, "Output folder (default: out/<scenario name>)");
  add_mode_option(*cmd, options->mode, "Override the scenario's mode");
  add_set_option(*cmd, options->settings);
  cmd->add_flag("--allow-huge", options->allow_huge,
                "Run a scenario of more than 1e9 physics steps or frames, or a log over 8 GiB");
  cmd->add_flag("--quiet", options->quiet, "Print nothing but errors");
  cmd->add_flag("--frames", options->frames,
                "Also write frames/000000.png ... at render.fps of simulated time");
  cmd->add_flag("--video", options->video, "Also write video.mp4 (H.264) at render.fps");
  cmd->add_flag("--plots", options->plots, "Also write plots/*.png (the paper's figures)");
  cmd->final_callback([options, &exit_code] { exit_code = run(*options); });
}

}  // namespace wmr
