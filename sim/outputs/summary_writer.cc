#include "sim/outputs/summary_writer.h"

#include <nlohmann/json.hpp>

namespace wmr {

std::string summary_json(const RunDescription& run, const RunResult& result, const Metrics& metrics,
                         const std::vector<ExpectationResult>& expectations,
                         double wall_time_seconds) {
  nlohmann::ordered_json doc;
  doc["scenario"] = run.scenario;
  doc["scenario_file"] = run.scenario_file;
  doc["robot"] = run.robot;
  doc["mode"] = run.mode;
  doc["controller"] = run.controller;
  doc["feedback"] = run.feedback;
  doc["seed"] = run.seed;
  if (!run.overrides.empty()) {  // absent otherwise: a run of the file as it is
    nlohmann::ordered_json overrides = nlohmann::ordered_json::object();
    for (const auto& [key, value] : run.overrides) overrides[key] = value;
    doc["overrides"] = overrides;
  }
  doc["status"] = to_string(result.status);
  doc["reason"] = result.reason;
  nlohmann::ordered_json values = nlohmann::ordered_json::object();
  for (const auto& [name, value] : metric_values(metrics)) values[std::string(name)] = value;
  doc["metrics"] = values;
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
  doc["physics_dt_s"] = run.physics_dt;
  doc["control_period_s"] = run.control_period;
  doc["simulated_time_s"] = result.simulated_time;
  doc["wall_time_s"] = wall_time_seconds;
  // Replace rather than throw on a byte that is not UTF-8 (inputs are checked at load).
  return doc.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace wmr
