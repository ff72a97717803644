#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "sim/expectations.h"
#include "sim/run_loop.h"
#include "sim/scenario.h"

namespace wmr {

/// Names used in outputs.
const char* to_string(RunStatus status);
const char* to_string(PlantMode mode);
const char* to_string(ControllerType type);
const char* to_string(FeedbackSource feedback);

/// The summary.json document of a run (README "What a run writes").
std::string summary_json(const Scenario& scenario, const RunResult& result,
                         const std::vector<ExpectationResult>& expectations,
                         double wall_time_seconds);

}  // namespace wmr
