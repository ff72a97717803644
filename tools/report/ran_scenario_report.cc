#include "tools/report/ran_scenario_report.h"

#include <cstdio>

#include "sim/run/metrics.h"
#include "tools/cli/run_report.h"

namespace wmr {
namespace {

std::vector<std::pair<std::string, std::string>> run_facts(const Scenario& scenario,
                                                           const RunOutcome& outcome) {
  char times[96];
  std::snprintf(times, sizeof times, "%.6g s simulated in %.3g s", outcome.result.simulated_time,
                outcome.wall_time);
  std::vector<std::pair<std::string, std::string>> facts{
      {"robot", scenario.robot.name},
      {"mode", to_string(scenario.mode)},
      {"controller", controller_name(scenario.controller)},
      {"feedback", to_string(scenario.feedback)},
      {"steps", std::to_string(outcome.result.steps)},
      {"time", times}};
  if (!outcome.result.reason.empty()) facts.emplace_back("reason", outcome.result.reason);
  return facts;
}

std::string run_message(const RunOutcome& outcome) {
  std::string message;
  switch (outcome.result.status) {
    case RunStatus::kThresholdMissed:
      for (const ExpectationResult& c : outcome.checks) {
        if (!c.passed) message += (message.empty() ? "" : "; ") + miss_text(c);
      }
      break;
    case RunStatus::kDiverged:
      message = "diverged: " + outcome.result.reason;
      break;
    case RunStatus::kLostPath:
      message = "lost its path: " + outcome.result.reason;
      break;
    case RunStatus::kInterrupted:
      message = "interrupted at t = " + std::to_string(outcome.result.simulated_time) + " s";
      break;
    default:
      break;
  }
  return message;
}

}  // namespace

ScenarioReport ran_scenario_report(const Scenario& scenario, const RunOutcome& outcome,
                                   const std::string& file, const std::string& folder) {
  ScenarioReport report;
  report.run.name = scenario.name;
  report.run.folder = folder;
  report.run.file = file;
  report.run.status = outcome.result.status;
  for (const auto& [name, value] : metric_values(outcome.metrics)) {
    report.run.metrics.emplace_back(std::string(name), value);
  }
  report.ran = true;
  report.message = run_message(outcome);
  report.checks = outcome.checks;
  report.facts = run_facts(scenario, outcome);
  return report;
}

}  // namespace wmr
