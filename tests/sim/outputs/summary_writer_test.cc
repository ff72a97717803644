// Tests summary.json: parsed back, its keys come in the documented order with the
// run's names, status name, every metric, each expect: check with its bounds and
// verdict, and the times.
#include "sim/outputs/summary_writer.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace wmr {
namespace {

RunDescription description() {
  RunDescription run;
  run.scenario = "paper_circle";
  run.scenario_file = "scenarios/paper_circle.yaml";
  run.robot = "paper_wmr";
  run.mode = "physics";
  run.controller = "improved_smc";
  run.feedback = "odometry";
  run.seed = (std::uint64_t{1} << 63) + 1;  // above int64: must stay exact and unsigned
  run.physics_dt = 0.001;
  run.control_period = 0.1;
  return run;
}

nlohmann::ordered_json parse(const std::string& text) {
  return nlohmann::ordered_json::parse(text);
}

TEST(SummaryWriter, KeysComeInTheDocumentedOrder) {
  RunResult result;
  result.status = RunStatus::kDiverged;
  result.reason = "step 7 (t = 0.007 s): v_lat is not finite";
  result.steps = 7;
  result.simulated_time = 0.007;
  const std::string text = summary_json(description(), result, Metrics{}, {}, 1.25);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  const nlohmann::ordered_json doc = parse(text);

  const std::vector<std::string> expected = {"scenario",     "scenario_file",    "robot",
                                             "mode",         "controller",       "feedback",
                                             "seed",         "status",           "reason",
                                             "metrics",      "expect",           "steps",
                                             "physics_dt_s", "control_period_s", "simulated_time_s",
                                             "wall_time_s"};
  std::vector<std::string> keys;
  for (const auto& [key, value] : doc.items()) keys.push_back(key);
  EXPECT_EQ(keys, expected);

  EXPECT_EQ(doc["scenario"], "paper_circle");
  EXPECT_EQ(doc["scenario_file"], "scenarios/paper_circle.yaml");
  EXPECT_EQ(doc["robot"], "paper_wmr");
  EXPECT_EQ(doc["mode"], "physics");
  EXPECT_EQ(doc["controller"], "improved_smc");
  EXPECT_EQ(doc["feedback"], "odometry");
  ASSERT_TRUE(doc["seed"].is_number_unsigned());
  EXPECT_EQ(doc["seed"].get<std::uint64_t>(), (std::uint64_t{1} << 63) + 1);
  EXPECT_EQ(doc["status"], "diverged");
  EXPECT_EQ(doc["reason"], "step 7 (t = 0.007 s): v_lat is not finite");
  EXPECT_TRUE(doc["expect"].is_array());
  EXPECT_TRUE(doc["expect"].empty());
  EXPECT_EQ(doc["steps"], 7);
  // Doubles are written so they read back exactly: equality, not a tolerance.
  EXPECT_EQ(doc["physics_dt_s"].get<double>(), 0.001);
  EXPECT_EQ(doc["control_period_s"].get<double>(), 0.1);
  EXPECT_EQ(doc["simulated_time_s"].get<double>(), 0.007);
  EXPECT_EQ(doc["wall_time_s"].get<double>(), 1.25);
}

TEST(SummaryWriter, StatusIsNamed) {
  const std::vector<std::pair<RunStatus, std::string>> cases = {
      {RunStatus::kOk, "ok"},
      {RunStatus::kThresholdMissed, "threshold_missed"},
      {RunStatus::kDiverged, "diverged"},
      {RunStatus::kInterrupted, "interrupted"}};
  for (const auto& [status, name] : cases) {
    RunResult result;
    result.status = status;
    const nlohmann::ordered_json doc = parse(summary_json(description(), result, {}, {}, 0.0));
    EXPECT_EQ(doc["status"], name);
    EXPECT_EQ(doc["reason"], "");
  }
}

TEST(SummaryWriter, EveryMetricInOrderWithItsValue) {
  Metrics metrics;
  metrics.rms_position_error_m = 0.125;
  metrics.settling_time_s = 10.8;
  metrics.saturated_steps = 3.0;
  metrics.max_wheel_torque_nm = 1e-300;  // tiny values survive
  const nlohmann::ordered_json doc =
      parse(summary_json(description(), RunResult{}, metrics, {}, 0.0));
  const nlohmann::ordered_json& values = doc["metrics"];
  std::vector<std::string> names;
  for (const auto& [key, value] : values.items()) names.push_back(key);
  EXPECT_EQ(names, metric_names());
  for (const auto& [name, value] : metric_values(metrics)) {
    EXPECT_EQ(values[std::string(name)].get<double>(), value) << name;
  }
  EXPECT_EQ(values["settling_time_s"].get<double>(), 10.8);
  EXPECT_EQ(values["max_wheel_torque_nm"].get<double>(), 1e-300);
}

TEST(SummaryWriter, ExpectEntriesCarryOnlyTheirBounds) {
  // Three checks: both bounds and passed, max only and failed, min only and passed.
  std::vector<ExpectationResult> checks(3);
  checks[0] = {"rms_position_error_m", 0.25, 0.0, 0.152, true};
  checks[1] = {"final_position_error_m", 0.01, std::nullopt, 0.02, false};
  checks[2] = {"settling_time_s", std::nullopt, 1.0, 10.8, true};
  const nlohmann::ordered_json doc =
      parse(summary_json(description(), RunResult{}, Metrics{}, checks, 0.0));
  const nlohmann::ordered_json& expect = doc["expect"];
  ASSERT_EQ(expect.size(), 3u);

  const auto keys_of = [](const nlohmann::ordered_json& entry) {
    std::vector<std::string> keys;
    for (const auto& [key, value] : entry.items()) keys.push_back(key);
    return keys;
  };
  EXPECT_EQ(keys_of(expect[0]),
            (std::vector<std::string>{"metric", "min", "max", "value", "verdict"}));
  EXPECT_EQ(expect[0]["metric"], "rms_position_error_m");
  EXPECT_EQ(expect[0]["min"].get<double>(), 0.0);
  EXPECT_EQ(expect[0]["max"].get<double>(), 0.25);
  EXPECT_EQ(expect[0]["value"].get<double>(), 0.152);
  EXPECT_EQ(expect[0]["verdict"], "pass");

  EXPECT_EQ(keys_of(expect[1]), (std::vector<std::string>{"metric", "max", "value", "verdict"}));
  EXPECT_EQ(expect[1]["max"].get<double>(), 0.01);
  EXPECT_EQ(expect[1]["value"].get<double>(), 0.02);
  EXPECT_EQ(expect[1]["verdict"], "fail");

  EXPECT_EQ(keys_of(expect[2]), (std::vector<std::string>{"metric", "min", "value", "verdict"}));
  EXPECT_EQ(expect[2]["min"].get<double>(), 1.0);
  EXPECT_EQ(expect[2]["verdict"], "pass");
}

TEST(SummaryWriter, ReplacesBytesThatAreNotUtf8) {
  // A byte 0xFF in a name becomes U+FFFD (EF BF BD) instead of an exception.
  RunDescription run = description();
  run.scenario = "bad\xFFname";
  const nlohmann::ordered_json doc = parse(summary_json(run, RunResult{}, {}, {}, 0.0));
  EXPECT_EQ(doc["scenario"], "bad\xEF\xBF\xBDname");
}

TEST(SummaryWriter, NonFiniteMetricsBecomeNull) {
  // JSON has no NaN: nlohmann writes null, and the file still parses.
  Metrics metrics;
  metrics.max_slip_ratio = std::numeric_limits<double>::quiet_NaN();
  const nlohmann::ordered_json doc =
      parse(summary_json(description(), RunResult{}, metrics, {}, 0.0));
  EXPECT_TRUE(doc["metrics"]["max_slip_ratio"].is_null());
}

}  // namespace
}  // namespace wmr
