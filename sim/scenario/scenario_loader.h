#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "sim/bullet/robot_model_cache.h"
#include "sim/scenario/scenario.h"

namespace wmr {

struct ScenarioLoadOptions {
  std::optional<PlantMode> mode_override;  // --mode on the command line
  bool allow_huge_runs{false};             // accept more than kMaxPhysicsSteps steps
  RobotModelCache* robot_cache{nullptr};   // when set, URDFs are loaded through it
};

/// Physics steps (or rendered frames) above which a scenario is refused unless
/// allow_huge_runs is set.
inline constexpr double kMaxPhysicsSteps = 1e9;

/// Loads, validates and resolves a scenario file (keys in scenarios/REFERENCE.md,
/// declared in sim/scenario/scenario_schema.cc). Strict: an
/// unknown, duplicate or missing key, a wrong type or a bad value throws InputError
/// "FILE:LINE:COL: key.path: what is wrong (got X)". Paths resolve against the
/// scenario's folder. Loads the robot's URDF too.
Scenario load_scenario(const std::filesystem::path& file, const ScenarioLoadOptions& options = {});

/// The same from text already read; `file` names it in messages and anchors paths.
Scenario parse_scenario(const std::string& text, const std::filesystem::path& file,
                        const ScenarioLoadOptions& options = {});

}  // namespace wmr
