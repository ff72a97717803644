#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "sim/run/expectations.h"
#include "sim/run/metrics.h"
#include "sim/run/simulation.h"

namespace wmr {

/// What summary.json says a run was, as names (filled from a scenario).
struct RunDescription {
  std::string scenario;       // its name
  std::string scenario_file;  // the YAML file, as given
  std::string robot;          // the URDF's robot name
  std::string mode;           // "kinematic" or "physics"
  std::string controller;     // the registered law's name, or a plugin law's name()
  std::string feedback;       // "odometry" or "ground_truth"
  std::uint64_t seed{0};
  double physics_dt{0.0};      // [s]
  double control_period{0.0};  // [s]
  // Values put over the scenario file's at load (--set KEY=VALUE), in order; none: the
  // file as it is.
  std::vector<std::pair<std::string, std::string>> overrides;
};

/// The summary.json document of a run (tools/cli/README.md, "run").
std::string summary_json(const RunDescription& run, const RunResult& result, const Metrics& metrics,
                         const std::vector<ExpectationResult>& expectations,
                         double wall_time_seconds);

}  // namespace wmr
