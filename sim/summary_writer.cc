#include "sim/summary_writer.h"

#include <nlohmann/json.hpp>

namespace wmr {

const char* to_string(RunStatus status) {
  switch (status) {
    case RunStatus::kOk:
      return "ok";
    case RunStatus::kThresholdMissed:
      return "threshold_missed";
    case RunStatus::kDiverged:
      return "diverged";
    case RunStatus::kInterrupted:
      return "interrupted";
  }
  return "unknown";
}

const char* to_string(PlantMode mode) {
  return mode == PlantMode::kKinematic ? "kinematic" : "physics";
}

const char* to_string(ControllerType type) {
  switch (type) {
    case ControllerType::kImprovedSmc:
      return "improved_smc";
    case ControllerType::kClassicSmc:
      return "classic_smc";
    case ControllerType::kKanayama:
      return "kanayama";
  }
  return "unknown";
}

const char* to_string(FeedbackSource feedback) {
  return feedback == FeedbackSource::kOdometry ? "odometry" : "ground_truth";
}

std::string summary_json(const Scenario& scenario, const RunResult& result,
                         const std::vector<ExpectationResult>& expectations,
                         double wall_time_seconds) {
  nlohmann::ordered_json doc;
  doc["scenario"] = scenario.name;
  doc["scenario_file"] = scenario.source.string();
  doc["robot"] = scenario.robot.name;
  doc["mode"] = to_string(scenario.mode);
  doc["controller"] = to_string(scenario.controller.type);
  doc["feedback"] = to_string(scenario.feedback);
  doc["seed"] = scenario.seed;
  doc["status"] = to_string(result.status);
  doc["reason"] = result.reason;
  nlohmann::ordered_json metrics = nlohmann::ordered_json::object();
  for (const auto& [name, value] : metric_values(result.metrics))
    metrics[std::string(name)] = value;
  doc["metrics"] = metrics;
  nlohmann::ordered_json checks = nlohmann::ordered_json::array();
  for (const ExpectationResult& e : expectations) {
    nlohmann::ordered_json check;
    check["metric"] = e.metric;
    if (e.min) check["min"] = *e.min;
    if (e.max) check["max"] = *e.max;
    check["value"] = e.value;
    check["verdict"] = e.passed ? "pass" : "fail";
    checks.push_back(check);
  }
  doc["expect"] = checks;
  doc["steps"] = result.steps;
  doc["physics_dt_s"] = scenario.physics.dt;
  doc["control_period_s"] = scenario.controller.period;
  doc["simulated_time_s"] = result.simulated_time;
  doc["wall_time_s"] = wall_time_seconds;
  // Replace rather than throw on a byte that is not UTF-8 (inputs are checked at load).
  return doc.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace wmr
