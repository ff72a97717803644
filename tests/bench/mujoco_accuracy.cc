// The MuJoCo side of tools/dev/bench's accuracy section (a benchmark program, not a test):
// runs a wmrsim scenario with its robot's MJCF twin in MuJoCo instead of Bullet
// (MujocoPlant), through wmrsim's own run loop, encoders, odometry, controller, metrics and
// log, and writes OUT/log.csv and OUT/summary.json ({"status": ..., "metrics": {...}}, the
// metric names of wmrsim's summary.json), so that both engines are measured by one code.
// Usage: mujoco_accuracy SCENARIO.yaml MODEL.xml OUT [KEY=VALUE...]
// (KEY=VALUE: as `wmrsim run --set`). Exit codes: 0 ok, 2 bad input, 3 diverged (wmrsim's
// divergence checks, or MuJoCo warned), 4 an internal error.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "sim/execution/plant_factory.h"
#include "sim/io/atomic_file.h"
#include "sim/io/input_error.h"
#include "sim/outputs/log_writer.h"
#include "sim/run/metrics.h"
#include "sim/run/metrics_observer.h"
#include "sim/run/run_status.h"
#include "sim/run/simulation.h"
#include "sim/scenario/scenario_loader.h"
#include "tests/bench/mujoco_plant.h"
#include "tests/validation/mujoco/mujoco_robot.h"

namespace {

constexpr int kBadInput = 2;
constexpr int kDiverged = 3;

std::vector<wmr::ScenarioOverride> overrides_of(int argc, char** argv, int first) {
  std::vector<wmr::ScenarioOverride> overrides;
  for (int i = first; i < argc; ++i) {
    const std::string setting = argv[i];
    const auto equals = setting.find('=');
    if (equals == std::string::npos || equals == 0) {
      throw wmr::InputError("override '" + setting + "': expected KEY=VALUE");
    }
    overrides.push_back({setting.substr(0, equals), setting.substr(equals + 1)});
  }
  return overrides;
}

int run(const std::filesystem::path& scenario_file, const std::string& model_file,
        const std::filesystem::path& out, const std::vector<wmr::ScenarioOverride>& overrides) {
  wmr::ScenarioLoadOptions options;
  options.override_label = "--set ";
  const wmr::Scenario scenario = wmr::load_scenario(scenario_file, overrides, options);
  if (scenario.mode != wmr::PlantMode::kPhysics || scenario.payload ||
      !scenario.disturbances.empty() || !scenario.physics.friction_patches.empty()) {
    throw wmr::InputError(scenario_file.string() +
                          ": the MuJoCo twin runs physics scenarios on a flat, uniform ground "
                          "without payload or disturbances");
  }
  wmr::MujocoPlantConfig plant;
  plant.model_file = model_file;
  plant.dt = scenario.physics.dt;
  plant.ground_friction = scenario.physics.ground_friction;
  plant.motors = wmr::motors_for(scenario);
  plant.initial_pose = scenario.initial_pose;
  plant.initial_velocity = scenario.initial_velocity;

  wmr::Simulation simulation(wmr::run_config(scenario), std::make_unique<wmr::MujocoPlant>(plant),
                             wmr::make_reference_trajectory(scenario.trajectory),
                             wmr::make_controller(scenario.controller));
  std::filesystem::create_directories(out);
  wmr::MetricsObserver metrics(scenario.metrics.settling_tolerance);
  wmr::LogWriter log(out / "log.csv", scenario.log.rate);
  std::vector<wmr::RunObserver*> observers{&metrics, &log};
  wmr::RunResult result;
  try {
    result = simulation.run(observers);
  } catch (const mujoco_twin::SimulationError& error) {
    result.status = wmr::RunStatus::kDiverged;
    result.reason = error.what();
  }
  log.commit();
  std::string summary = std::string("{\"status\": \"") + wmr::to_string(result.status) +
                        "\", \"steps\": " + std::to_string(result.steps) + ", \"metrics\": {";
  const char* separator = "";
  for (const auto& [name, value] : wmr::metric_values(metrics.finish())) {
    char number[64];
    std::snprintf(number, sizeof number, "%.17g", value);
    summary.append(separator).append("\"").append(name).append("\": ").append(number);
    separator = ", ";
  }
  summary += "}}\n";
  wmr::write_file_atomically(out / "summary.json", summary);
  if (result.status == wmr::RunStatus::kDiverged) {
    std::fprintf(stderr, "mujoco_accuracy: diverged: %s\n", result.reason.c_str());
    return kDiverged;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: mujoco_accuracy SCENARIO.yaml MODEL.xml OUT [KEY=VALUE...]\n");
    return kBadInput;
  }
  try {
    return run(argv[1], argv[2], argv[3], overrides_of(argc, argv, 4));
  } catch (const wmr::InputError& error) {
    std::fprintf(stderr, "mujoco_accuracy: error: %s\n", error.what());
    return kBadInput;
  } catch (const mujoco_twin::InputError& error) {
    std::fprintf(stderr, "mujoco_accuracy: error: %s\n", error.what());
    return kBadInput;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "mujoco_accuracy: internal error: %s\n", error.what());
    return 4;
  }
}
