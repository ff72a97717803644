#include "tools/check_command.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <set>

#include "sim/execution/run_execution.h"
#include "sim/io/atomic_file.h"
#include "sim/io/input_error.h"
#include "sim/scenario/scenario_loader.h"
#include "tools/exit_codes.h"
#include "tools/junit_report.h"
#include "tools/mode_option.h"
#include "tools/plot_script.h"
#include "tools/run_folder.h"
#include "tools/run_report.h"
#include "tools/stop_on_signal.h"

namespace wmr {
namespace {

namespace fs = std::filesystem;
using Outcome = JunitTestCase::Outcome;

struct CheckOptions {
  std::vector<std::string> inputs;
  std::string junit;  // empty: no JUnit file
  std::string out{"out/check"};
  std::optional<PlantMode> mode;  // unset: each scenario's
  bool plots{false};
  bool allow_huge{false};
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// One output folder per scenario: its name, or for a name already given out the first
// free "<name>_N" (N = 2, 3, ...), never a folder that another scenario (say one named
// "x_2") already has.
fs::path output_folder(const fs::path& root, const std::string& name, std::set<std::string>& used) {
  std::string folder = name;
  for (int n = 2; !used.insert(folder).second; ++n) folder = name + "_" + std::to_string(n);
  return root / folder;
}

std::string check_lines(const std::vector<ExpectationResult>& checks) {
  std::string text;
  for (const ExpectationResult& c : checks) {
    char line[160];
    std::snprintf(line, sizeof line, "%s: value %.6g, limit %s: %s\n", c.metric.c_str(), c.value,
                  limit_text(c).c_str(), c.passed ? "pass" : "FAIL");
    text += line;
  }
  return text;
}

// Runs one scenario into `cases` and returns its exit code.
int check_one(const fs::path& file, const CheckOptions& options, const std::atomic<bool>* stop,
              std::set<std::string>& used_names, JunitTestCase& test_case) {
  const auto started = std::chrono::steady_clock::now();
  test_case.file = file.string();
  test_case.name = file.stem().string();
  test_case.classname = "wmrsim";
  int code = kExitOk;
  try {
    ScenarioLoadOptions load_options;
    load_options.mode_override = options.mode;
    load_options.allow_huge_runs = options.allow_huge;
    const Scenario scenario = load_scenario(file, load_options);
    test_case.name = scenario.name;
    test_case.classname = std::string("wmrsim.") + to_string(scenario.mode);
    const fs::path out = output_folder(options.out, scenario.name, used_names);
    const RunFolder folder(out);
    const RunOutcome outcome = execute_run(scenario, out, {}, stop);
    code = exit_code_for(outcome.result.status);
    test_case.details = check_lines(outcome.checks);
    switch (outcome.result.status) {
      case RunStatus::kOk:
        test_case.outcome = Outcome::kPassed;
        break;
      case RunStatus::kThresholdMissed: {
        test_case.outcome = Outcome::kFailure;
        test_case.type = "threshold_missed";
        for (const ExpectationResult& c : outcome.checks) {
          if (c.passed) continue;
          test_case.message += (test_case.message.empty() ? "" : "; ") + miss_text(c);
        }
        break;
      }
      case RunStatus::kDiverged:
        test_case.outcome = Outcome::kError;
        test_case.type = "diverged";
        test_case.message = "diverged: " + outcome.result.reason;
        break;
      case RunStatus::kInterrupted:
        test_case.outcome = Outcome::kError;
        test_case.type = "interrupted";
        test_case.message =
            "interrupted at t = " + std::to_string(outcome.result.simulated_time) + " s";
        break;
    }
    if (options.plots && outcome.result.status != RunStatus::kInterrupted) {
      try {
        write_run_plots(out);
      } catch (const PlotError& e) {
        // The verdict stands; the missing plots are this tool's failure.
        std::fprintf(stderr, "wmrsim: error: %s: %s\n", file.string().c_str(), e.what());
        code = worse_exit_code(code, kExitInternalError);
      }
    }
    write_run_report(scenario, outcome, out);
  } catch (const InputError& e) {
    test_case.outcome = Outcome::kError;
    test_case.type = "bad_input";
    test_case.message = e.what();
    code = kExitBadInput;
  } catch (const OutputError& e) {
    test_case.outcome = Outcome::kError;
    test_case.type = "output_error";
    test_case.message = e.what();
    code = kExitOutputFailed;
  } catch (const ControllerError& e) {
    test_case.outcome = Outcome::kError;
    test_case.type = "controller_error";
    test_case.message = e.what();
    code = kExitInternalError;
  } catch (const std::exception& e) {
    test_case.outcome = Outcome::kError;
    test_case.type = "internal_error";
    test_case.message = std::string("internal error: ") + e.what();
    code = kExitInternalError;
  }
  test_case.time = seconds_since(started);
  if (test_case.outcome == Outcome::kError && test_case.details.empty()) {
    test_case.details = test_case.message + "\n";
  }
  return code;
}

const char* verdict_word(const JunitTestCase& c) {
  if (c.outcome == Outcome::kPassed) return "pass";
  if (c.outcome == Outcome::kFailure) return "FAIL";
  if (c.type == "diverged") return "DIVERGED";
  return "ERROR";
}

int check(const CheckOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  std::vector<fs::path> files;
  try {
    files = expand_scenario_inputs(options.inputs);
    if (!options.junit.empty()) {
      const fs::path folder = fs::absolute(fs::path(options.junit)).parent_path();
      if (fs::is_directory(fs::path(options.junit)) || !fs::is_directory(folder)) {
        throw InputError(options.junit + ": --junit needs a file in an existing folder");
      }
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "wmrsim: error: %s\n", e.what());
    return kExitBadInput;
  }

  JunitReport report;
  int code = kExitOk;
  std::set<std::string> used_names;
  {
    StopOnSignal stop;
    for (const fs::path& file : files) {
      JunitTestCase test_case;
      const int one = check_one(file, options, stop.flag(), used_names, test_case);
      code = worse_exit_code(code, one);
      report.test_cases.push_back(test_case);
      const std::string detail =
          test_case.outcome == Outcome::kPassed ? file.string() : test_case.message;
      std::printf("  %-8s %-28s %7.2f s  %s\n", verdict_word(test_case), test_case.name.c_str(),
                  test_case.time, detail.c_str());
      if (test_case.type == "bad_input" || test_case.type == "internal_error" ||
          test_case.type == "output_error") {
        std::fprintf(stderr, "wmrsim: error: %s\n", test_case.message.c_str());
      }
      std::fflush(stdout);
      if (one == kExitInterrupted) break;
    }
  }

  int passed = 0, failed = 0, diverged = 0, errors = 0;
  for (const JunitTestCase& c : report.test_cases) {
    passed += c.outcome == Outcome::kPassed ? 1 : 0;
    failed += c.outcome == Outcome::kFailure ? 1 : 0;
    diverged += c.type == "diverged" ? 1 : 0;
    errors += c.outcome == Outcome::kError && c.type != "diverged" ? 1 : 0;
  }
  std::printf(
      "wmrsim check: %zu scenarios: %d passed, %d failed, %d diverged, %d errors in %.2f s\n",
      report.test_cases.size(), passed, failed, diverged, errors, seconds_since(started));
  if (!options.junit.empty()) {
    try {
      write_file_atomically(options.junit, junit_xml(report));
    } catch (const OutputError& e) {
      std::fprintf(stderr, "wmrsim: error: %s\n", e.what());
      code = worse_exit_code(code, kExitOutputFailed);
    }
  }
  return code;
}

}  // namespace

std::vector<fs::path> expand_scenario_inputs(const std::vector<std::string>& inputs) {
  std::vector<fs::path> files;
  for (const std::string& input : inputs) {
    const fs::path path(input);
    std::error_code ec;
    if (!fs::is_directory(path, ec)) {
      files.push_back(path);  // a missing file is the loader's error, reported per scenario
      continue;
    }
    std::vector<fs::path> found;
    for (const fs::directory_entry& entry : fs::directory_iterator(path, ec)) {
      if (entry.path().extension() == ".yaml" && entry.is_regular_file(ec)) {
        found.push_back(entry.path());
      }
    }
    if (ec) throw InputError(input + ": cannot list the folder (" + ec.message() + ")");
    if (found.empty()) throw InputError(input + ": no *.yaml scenario in this folder");
    std::sort(found.begin(), found.end());
    files.insert(files.end(), found.begin(), found.end());
  }
  return files;
}

void add_check_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<CheckOptions>();
  CLI::App* cmd = app.add_subcommand(
      "check",
      "Run scenarios and apply their expect: thresholds (exit 1 on a miss, 2 bad input, "
      "3 diverged; the most severe wins)");
  cmd->add_option("scenarios", options->inputs,
                  "Scenario YAML files or folders (a folder: its *.yaml, sorted)")
      ->required();
  cmd->add_option("--junit", options->junit, "Write a JUnit XML report to this file");
  cmd->add_option("--out", options->out, "Output root: one folder per scenario name")
      ->capture_default_str();
  add_mode_option(*cmd, options->mode, "Override every scenario's mode");
  cmd->add_flag("--plots", options->plots, "Also write plots/*.png for each run");
  cmd->add_flag("--allow-huge", options->allow_huge,
                "Run scenarios of more than 1e9 physics steps or frames, or logs over 8 GiB");
  cmd->final_callback([options, &exit_code] { exit_code = check(*options); });
}

}  // namespace wmr
