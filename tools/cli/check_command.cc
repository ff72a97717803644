#include "tools/cli/check_command.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <set>

#include "sim/execution/run_execution.h"
#include "sim/io/atomic_file.h"
#include "sim/io/input_error.h"
#include "sim/io/message_text.h"
#include "sim/io/output_folder.h"
#include "sim/run/run_status.h"
#include "sim/scenario/scenario_loader.h"
#include "tools/cli/available_cpus.h"
#include "tools/cli/check_result_wire.h"
#include "tools/cli/command_guard.h"
#include "tools/cli/junit_report.h"
#include "tools/cli/load_warnings.h"
#include "tools/cli/mode_option.h"
#include "tools/cli/plot_script.h"
#include "tools/cli/process_per_task.h"
#include "tools/cli/run_output_folder.h"
#include "tools/cli/run_report.h"
#include "tools/cli/run_with_frames.h"
#include "tools/cli/set_option.h"
#include "tools/cli/stop_on_signal.h"
#include "tools/report/check_record.h"
#include "tools/report/check_report.h"
#include "tools/report/check_report_html.h"
#include "tools/report/check_report_markdown.h"
#include "tools/report/comparison_text.h"
#include "tools/report/ran_scenario_report.h"

namespace wmr {
namespace {

namespace fs = std::filesystem;
// The largest --fail-on-regression or --same-within: a stated range (CLI11 would print
// the largest double, 309 digits), far past any change a metric can show.
constexpr double kMaxPercent = 1e6;

using Outcome = JunitTestCase::Outcome;

struct CheckOptions {
  std::vector<std::string> inputs;
  std::string junit;  // empty: no JUnit file
  std::string out{"out/check"};
  std::optional<PlantMode> mode;  // unset: each scenario's
  bool plots{false};
  bool frames{false};  // frames/*.png per run (render/)
  bool video{false};   // video.mp4 per run (render/)
  bool allow_huge{false};
  std::string baseline;                      // empty: no comparison
  std::optional<double> fail_on_regression;  // [%]; unset: regressions are reported only
  double same_within{1.0};                   // [%]
  int jobs{0};                               // scenarios at once; 0: one per CPU
  std::vector<std::string> settings;         // --set KEY=VALUE, for every scenario
  std::vector<ScenarioOverride> overrides;   // the same, parsed before anything runs
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// One output folder per scenario: its name, or for a name already given out the first
// free "<name>_N" (N = 2, 3, ...), never a folder that another scenario (say one named
// "x_2") already has.
std::string output_folder(const std::string& name, std::set<std::string>& used) {
  std::string folder = name;
  for (int n = 2; !used.insert(folder).second; ++n) folder = name + "_" + std::to_string(n);
  return folder;
}

// Every scenario's output folder under the check's root, named before any runs (each runs
// in a process of its own): from the names the files declare, in the order given, never
// the name of a file the check itself writes there (a scenario named index.html gets
// index.html_2). Empty for a file that declares no valid name: it will not load.
std::vector<std::string> output_folders(const std::vector<fs::path>& files,
                                        const CheckOptions& options) {
  std::set<std::string> used{"index.html", "check.md", "check.json"};
  if (!options.junit.empty() &&
      fs::absolute(fs::path(options.junit)).lexically_normal().parent_path() ==
          fs::absolute(fs::path(options.out) / "").lexically_normal().parent_path()) {
    used.insert(fs::path(options.junit).filename().string());
  }
  std::vector<std::string> folders;
  for (const fs::path& file : files) {
    const std::optional<std::string> name = declared_scenario_name(file, options.overrides);
    folders.push_back(name ? output_folder(*name, used) : std::string());
  }
  return folders;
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

// The JUnit outcome and type a status gives (a regression is added later).
void set_status(RunStatus status, JunitTestCase& test_case, ScenarioReport& scenario_report) {
  scenario_report.run.status = status;
  switch (facts_of(status).junit) {
    case JunitKind::kPassed:
      test_case.outcome = Outcome::kPassed;
      break;
    case JunitKind::kFailure:
      test_case.outcome = Outcome::kFailure;
      break;
    case JunitKind::kError:
      test_case.outcome = Outcome::kError;
      break;
  }
  test_case.type = status == RunStatus::kOk ? "" : to_string(status);
}

// Runs one scenario into its output folder `folder` under the check's root.
CheckedScenarioResult check_one(const fs::path& file, const std::string& folder_name,
                                const CheckOptions& options, const std::atomic<bool>* stop) {
  CheckedScenarioResult result;
  JunitTestCase& test_case = result.test_case;
  ScenarioReport& scenario_report = result.report;
  const auto started = std::chrono::steady_clock::now();
  test_case.file = file.string();
  test_case.name = file.stem().string();
  test_case.classname = "wmrsim";
  scenario_report.run.file = file.string();
  scenario_report.run.folder = file.stem().string();
  int code = kExitOk;
  try {
    ScenarioLoadOptions load_options;
    load_options.mode_override = options.mode;
    load_options.allow_huge_runs = options.allow_huge;
    load_options.override_label = kSetOptionLabel;
    const Scenario scenario = load_scenario(file, options.overrides, load_options);
    print_load_warnings(scenario);
    test_case.name = scenario.name;
    test_case.classname = std::string("wmrsim.") + to_string(scenario.mode);
    if (folder_name.empty()) throw std::runtime_error(file.string() + " changed while checked");
    const fs::path out = fs::path(options.out) / folder_name;
    scenario_report.run.folder = folder_name;
    const RunOutputFolder folder(out);
    const RunOutcome outcome =
        execute_run_with_frames(scenario, out, FrameOutputs{options.frames, options.video}, stop);
    code = exit_code_for(outcome.result.status);
    scenario_report = ran_scenario_report(scenario, outcome, file.string(), folder_name);
    set_status(outcome.result.status, test_case, scenario_report);
    test_case.details = check_lines(outcome.checks);
    test_case.message = scenario_report.message;
    if (options.plots && outcome.result.status != RunStatus::kInterrupted) {
      try {
        write_run_plots(out);
      } catch (const PlotError& e) {
        // The verdict stands; the missing plots are this tool's failure.
        print_error(file.string() + ": " + e.what());
        code = worse_exit_code(code, kExitInternalError);
      }
    }
    write_run_report(scenario, outcome, out);
  } catch (const InputError& e) {
    set_status(RunStatus::kBadInput, test_case, scenario_report);
    for (const std::string& message : e.messages()) {
      test_case.message += (test_case.message.empty() ? "" : "; ") + message;
    }
  } catch (const OutputError& e) {
    set_status(RunStatus::kOutputError, test_case, scenario_report);
    test_case.message = e.what();
  } catch (const ControllerError& e) {
    set_status(RunStatus::kControllerError, test_case, scenario_report);
    test_case.message = e.what();
  } catch (const std::exception& e) {
    set_status(RunStatus::kInternalError, test_case, scenario_report);
    test_case.message = std::string("internal error: ") + e.what();
  }
  if (!scenario_report.ran) code = exit_code_for(scenario_report.run.status);
  test_case.time = seconds_since(started);
  if (test_case.outcome == Outcome::kError && test_case.details.empty()) {
    test_case.details = test_case.message + "\n";
  }
  scenario_report.run.name = test_case.name;
  scenario_report.message = test_case.message;
  result.exit_code = code;
  return result;
}

// The result of a scenario whose process ended without reporting one: a plugin that
// crashed or called exit(), or a process killed from outside.
CheckedScenarioResult crashed_result(const fs::path& file, const std::string& folder_name,
                                     const CheckOptions& options,
                                     const TaskProcessResult& process) {
  CheckedScenarioResult result;
  JunitTestCase& test_case = result.test_case;
  ScenarioReport& scenario_report = result.report;
  const std::optional<std::string> name = declared_scenario_name(file, options.overrides);
  test_case.file = file.string();
  test_case.name = name ? *name : file.stem().string();
  test_case.classname = "wmrsim";
  test_case.time = process.wall_time;
  set_status(RunStatus::kCrashed, test_case, scenario_report);
  test_case.message = "crashed: the scenario's process " + process.ending;
  test_case.details = test_case.message + "\n";
  scenario_report.run.file = file.string();
  scenario_report.run.folder = folder_name.empty() ? test_case.name : folder_name;
  scenario_report.run.name = test_case.name;
  scenario_report.message = test_case.message;
  result.exit_code = exit_code_for(RunStatus::kCrashed);
  return result;
}

const char* verdict_word(const JunitTestCase& c, RunStatus status) {
  return c.outcome == Outcome::kFailure ? "FAIL" : facts_of(status).verdict;
}

// With --fail-on-regression, a scenario whose metrics regressed beyond it fails its
// JUnit test case (type "regression" when its thresholds passed); every scenario compared
// gets its metrics against the baseline as properties and the table as system-out.
// Returns the exit code the regressions add (1 or 0).
int apply_baseline_to_test_case(const CheckReport& report, const ScenarioReport& s,
                                JunitTestCase& test_case) {
  for (const MetricChange& c : s.changes) {
    test_case.properties.emplace_back(c.metric, "now " + report_number(c.current) + ", baseline " +
                                                    report_number(c.baseline) + ", " +
                                                    change_text(c) + ", " + to_string(c.verdict));
  }
  if (!s.changes.empty()) {
    test_case.system_out = "against the baseline " + report.baseline->folder + "/" +
                           s.baseline->folder + ":\n" + comparison_text(report, s, false, "");
  }
  const std::string message = regression_text(report, s);
  if (message.empty()) return kExitOk;
  if (test_case.outcome == Outcome::kPassed) {
    test_case.outcome = Outcome::kFailure;
    test_case.type = "regression";
    test_case.message = message;
  } else {
    test_case.message += "; " + message;
  }
  return kExitThresholdMissed;
}

// Prints, after the totals, the baseline summary and each scenario's changed metrics.
void print_baseline_summary(const CheckReport& report) {
  std::printf("against the baseline %s: %s\n", report.baseline->folder.c_str(),
              baseline_summary(report).c_str());
  for (const ScenarioReport& s : report.scenarios) {
    const std::string table = comparison_text(report, s, true);
    if (table.empty()) continue;
    std::printf("  %s (baseline %s):\n%s", s.run.name.c_str(), s.baseline->folder.c_str(),
                table.c_str());
  }
}

int check(CheckOptions options) {
  const auto started = std::chrono::steady_clock::now();
  std::vector<fs::path> files;
  std::vector<CheckedScenario> baseline;
  try {
    files = expand_scenario_inputs(options.inputs);
    options.overrides = overrides_of(options.settings);
    if (!options.junit.empty()) {
      // Its folder is made when missing, as --out's is (a CI recipe's `--junit
      // out/check/junit.xml` on a fresh clone); a folder in its place is bad input.
      std::error_code ec;
      if (fs::is_directory(fs::path(options.junit), ec)) {
        throw InputError(options.junit + ": --junit needs a file, not a folder");
      }
    }
    for (const double pct : {options.same_within, options.fail_on_regression.value_or(0.0)}) {
      if (!std::isfinite(pct)) {
        throw InputError("--same-within/--fail-on-regression: expected a finite percentage (got " +
                         std::to_string(pct) + ")");
      }
    }
    if (options.fail_on_regression && options.baseline.empty()) {
      throw InputError(
          "--fail-on-regression: needs --baseline DIR to compare with (got no "
          "--baseline)");
    }
    // Read before anything runs: --baseline may name the folder this check overwrites.
    if (!options.baseline.empty()) baseline = read_check_baseline(options.baseline);
  } catch (const InputError& e) {
    print_error(e.what());
    return kExitBadInput;
  }

  JunitReport junit;
  CheckReport report;
  if (!options.baseline.empty()) {
    BaselineSettings settings;
    settings.folder = options.baseline;
    settings.same_within = options.same_within / 100.0;
    if (options.fail_on_regression) settings.fail_beyond = *options.fail_on_regression / 100.0;
    report.baseline = settings;
  }
  int code = kExitOk;
  const std::vector<std::string> folders = output_folders(files, options);
  bool interrupted = false;
  std::size_t handed = 0;
  {
    StopOnSignal stop;
    const auto run_one = [&](std::size_t i) {
      return encode_check_result(check_one(files[i], folders[i], options, stop.flag()));
    };
    const auto take_result = [&](std::size_t i, TaskProcessResult&& process) {
      const fs::path& file = files[i];
      std::fputs(process.err.c_str(), stderr);
      std::fputs(process.out.c_str(), stdout);
      CheckedScenarioResult result;
      try {
        result = process.reported ? decode_check_result(process.bytes)
                                  : crashed_result(file, folders[i], options, process);
      } catch (const std::runtime_error& e) {
        TaskProcessResult garbled = process;
        garbled.ending = std::string("reported a result that could not be read (") + e.what() + ")";
        result = crashed_result(file, folders[i], options, garbled);
      }
      if (interrupted) return;  // as a check run in one process stops at the first
      JunitTestCase& test_case = result.test_case;
      ScenarioReport& scenario_report = result.report;
      int one = result.exit_code;
      // Compared before its line is printed: a regressed scenario's line says so.
      if (report.baseline) {
        compare_scenario_with_baseline(scenario_report, baseline, *report.baseline);
        one = worse_exit_code(one, apply_baseline_to_test_case(report, scenario_report, test_case));
      }
      code = worse_exit_code(code, one);
      const RunStatus status = scenario_report.run.status;
      const std::string detail =
          test_case.outcome == Outcome::kPassed ? file.string() : test_case.message;
      std::printf("  %-8s %-28s %7.2f s  %s\n", verdict_word(test_case, status),
                  test_case.name.c_str(), test_case.time, message_line(detail).c_str());
      if (!scenario_report.ran && status != RunStatus::kInterrupted) {
        print_error(test_case.message);
      }
      std::fflush(stdout);
      junit.test_cases.push_back(std::move(test_case));
      report.scenarios.push_back(std::move(scenario_report));
      if (status == RunStatus::kInterrupted) interrupted = true;
    };
    const int jobs = options.jobs == 0 ? available_cpus() : options.jobs;
    handed = run_each_in_own_process(files.size(), jobs, stop.flag(), run_one, take_result);
    interrupted = interrupted || stop.flag()->load();
  }
  if (handed < files.size() && !interrupted) {
    std::fprintf(stderr, "wmrsim: error: %zu of %zu scenarios could not be started\n",
                 files.size() - handed, files.size());
    code = worse_exit_code(code, kExitInternalError);
  }
  if (report.baseline) report.missing = std::move(baseline);

  int passed = 0, failed = 0, diverged = 0, errors = 0;
  for (std::size_t i = 0; i < junit.test_cases.size(); ++i) {
    const JunitTestCase& c = junit.test_cases[i];
    const bool is_diverged = report.scenarios[i].run.status == RunStatus::kDiverged;
    passed += c.outcome == Outcome::kPassed ? 1 : 0;
    failed += c.outcome == Outcome::kFailure ? 1 : 0;
    diverged += is_diverged ? 1 : 0;
    errors += c.outcome == Outcome::kError && !is_diverged ? 1 : 0;
  }
  std::printf(
      "wmrsim check: %zu scenarios: %d passed, %d failed, %d diverged, %d errors in %.2f s\n",
      junit.test_cases.size(), passed, failed, diverged, errors, seconds_since(started));
  if (report.baseline) print_baseline_summary(report);
  try {
    write_check_record(options.out, [&] {
      std::vector<CheckedScenario> runs;
      for (const ScenarioReport& s : report.scenarios) runs.push_back(s.run);
      return runs;
    }());
    write_file_atomically(fs::path(options.out) / "check.md", check_report_markdown(report));
    write_check_html(report, options.out);
    std::printf("wrote %s and %s\n", (fs::path(options.out) / "index.html").string().c_str(),
                (fs::path(options.out) / "check.md").string().c_str());
  } catch (const OutputError& e) {
    print_error(e.what());
    code = worse_exit_code(code, kExitOutputFailed);
  } catch (const fs::filesystem_error& e) {
    print_error(e.what());
    code = worse_exit_code(code, kExitOutputFailed);
  }
  if (!options.junit.empty()) {
    try {
      create_output_folder(fs::absolute(fs::path(options.junit)).parent_path());
      write_file_atomically(options.junit, junit_xml(junit));
    } catch (const OutputError& e) {
      print_error(e.what());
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
      "Run scenarios and apply their expect: thresholds (exit 1 on a miss or, with "
      "--fail-on-regression, a regression; 2 bad input, 3 diverged; the most severe wins). "
      "Writes OUT/index.html (a page per scenario), OUT/check.md and OUT/check.json");
  cmd->add_option("scenarios", options->inputs,
                  "Scenario YAML files or folders (a folder: its *.yaml, sorted)")
      ->required();
  cmd->add_option("--junit", options->junit, "Write a JUnit XML report to this file");
  cmd->add_option("--out", options->out, "Output root: one folder per scenario name")
      ->capture_default_str();
  add_mode_option(*cmd, options->mode, "Override every scenario's mode");
  add_set_option(*cmd, options->settings);
  cmd->add_flag("--plots", options->plots, "Also write plots/*.png for each run");
  cmd->add_flag("--frames", options->frames,
                "Also write frames/000000.png ... for each run (index.html shows the last)");
  cmd->add_flag("--video", options->video,
                "Also write video.mp4 for each run (its report.html plays it inline)");
  cmd->add_flag("--allow-huge", options->allow_huge,
                "Run scenarios of more than 1e9 physics steps or frames, or logs over 8 GiB");
  cmd->add_option("--baseline", options->baseline,
                  "An earlier check's --out folder: compare every metric with it (better, same, "
                  "worse; new and missing scenarios) in the summary, JUnit, check.md and "
                  "index.html");
  cmd->add_option("--fail-on-regression", options->fail_on_regression,
                  "Exit 1 when a metric is worse than the baseline's by more than PCT percent, "
                  "even when every threshold passes (needs --baseline)")
      ->type_name("PCT")
      ->check(CLI::Range(0.0, kMaxPercent));
  cmd->add_option("--same-within", options->same_within,
                  "Relative change in percent that still counts as the same (changes within "
                  "each metric's absolute floor always do)")
      ->type_name("PCT")
      ->check(CLI::Range(0.0, kMaxPercent))
      ->capture_default_str();
  cmd->add_option("--jobs,-j", options->jobs,
                  "Scenarios checked at once, each in a process of its own (default: the CPUs "
                  "this process may use); the outputs are the same for any number")
      ->check(CLI::PositiveNumber);
  cmd->final_callback([options, &exit_code] { exit_code = check(*options); });
}

}  // namespace wmr
