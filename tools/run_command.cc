#include "tools/run_command.h"

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "sim/atomic_file.h"
#include "sim/expectations.h"
#include "sim/input_error.h"
#include "sim/log_writer.h"
#include "sim/plant_factory.h"
#include "sim/run_loop.h"
#include "sim/scenario_loader.h"
#include "sim/summary_writer.h"

namespace wmr {
namespace {

std::atomic<bool> g_stop_requested{false};

extern "C" void request_stop(int /*signal*/) { g_stop_requested.store(true); }

/// Routes SIGINT and SIGTERM to a flag the loop polls, for the lifetime of a run.
class StopOnSignal {
 public:
  StopOnSignal() {
    g_stop_requested.store(false);
    previous_int_ = std::signal(SIGINT, request_stop);
    previous_term_ = std::signal(SIGTERM, request_stop);
  }
  ~StopOnSignal() {
    std::signal(SIGINT, previous_int_);
    std::signal(SIGTERM, previous_term_);
  }
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

 private:
  void (*previous_int_)(int);
  void (*previous_term_)(int);
};

void print_report(const Scenario& scenario, const RunResult& result,
                  const std::vector<ExpectationResult>& checks, const std::filesystem::path& out,
                  double wall) {
  std::printf("wmrsim: %s (%s mode, %s, %s feedback): %s\n", scenario.name.c_str(),
              to_string(scenario.mode), to_string(scenario.controller.type),
              to_string(scenario.feedback), to_string(result.status));
  if (!result.reason.empty()) std::printf("  %s\n", result.reason.c_str());
  std::printf("  %ld steps, %.3f s simulated in %.3f s\n", result.steps, result.simulated_time,
              wall);
  const Metrics& m = result.metrics;
  std::printf("  rms position error %.4f m, final %.4f m, rms heading error %.4f rad\n",
              m.rms_position_error_m, m.final_position_error_m, m.rms_heading_error_rad);
  if (!checks.empty()) {
    std::printf("  %-28s %12s %22s  %s\n", "expect", "value", "limit", "verdict");
    for (const ExpectationResult& c : checks) {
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
  std::printf("  wrote %s and %s\n", (out / "log.csv").string().c_str(),
              (out / "summary.json").string().c_str());
}

int exit_code_for(RunStatus status) {
  switch (status) {
    case RunStatus::kOk:
      return kExitOk;
    case RunStatus::kThresholdMissed:
      return kExitThresholdMissed;
    case RunStatus::kDiverged:
      return kExitDiverged;
    case RunStatus::kInterrupted:
      return kExitInterrupted;
  }
  return kExitInternalError;
}

}  // namespace

int run_command(const RunOptions& options) {
  try {
    ScenarioLoadOptions load_options;
    load_options.mode_override = options.mode;
    load_options.allow_huge_runs = options.allow_huge;
    const Scenario scenario = load_scenario(options.scenario, load_options);
    std::unique_ptr<Plant> plant = make_plant(scenario);

    const std::filesystem::path out =
        options.out.value_or(std::filesystem::path("out") / scenario.name);
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    if (ec || !std::filesystem::is_directory(out)) {
      throw OutputError(out.string() + ": cannot create the output folder" +
                        (ec ? " (" + ec.message() + ")" : std::string()));
    }

    const auto started = std::chrono::steady_clock::now();
    LogWriter log(out / "log.csv", scenario.log.rate);
    Simulation simulation(scenario, std::move(plant));
    RunObserver* observers[] = {&log};
    RunResult result;
    {
      StopOnSignal stop_on_signal;
      result = simulation.run(observers, &g_stop_requested);
    }
    const std::vector<ExpectationResult> checks =
        evaluate_expectations(scenario.expect, result.metrics);
    if (result.status == RunStatus::kOk && !all_passed(checks)) {
      result.status = RunStatus::kThresholdMissed;
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    log.commit();
    write_file_atomically(out / "summary.json", summary_json(scenario, result, checks, wall));
    if (!options.quiet) print_report(scenario, result, checks, out, wall);
    if (result.status == RunStatus::kDiverged) {
      std::fprintf(stderr, "wmrsim: error: %s: diverged at %s\n", options.scenario.string().c_str(),
                   result.reason.c_str());
    }
    return exit_code_for(result.status);
  } catch (const InputError& e) {
    std::fprintf(stderr, "wmrsim: error: %s\n", e.what());
    return kExitBadInput;
  } catch (const OutputError& e) {
    std::fprintf(stderr, "wmrsim: error: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wmrsim: internal error: %s\n", e.what());
    return kExitInternalError;
  }
}

}  // namespace wmr
