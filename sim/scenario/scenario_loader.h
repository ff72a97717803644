#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sim/robot/robot_model_cache.h"
#include "sim/scenario/scenario.h"
#include "sim/scenario/scenario_override.h"

namespace wmr {

struct ScenarioLoadOptions {
  std::optional<PlantMode> mode_override;  // --mode on the command line
  bool allow_huge_runs{false};            // accept more than kMaxPhysicsSteps steps or kMaxLogBytes
  RobotModelCache* robot_cache{nullptr};  // when set, URDFs are loaded through it
  // What an override's key is named as in messages: "overrides." (the Python module's
  // overrides) or "--set " (the command line's).
  std::string override_label{"overrides."};
};

/// Physics steps (or rendered frames) above which a scenario is refused unless
/// allow_huge_runs is set.
inline constexpr double kMaxPhysicsSteps = 1e9;

/// Estimated log.csv size (estimated_log_bytes) above which a scenario is refused unless
/// allow_huge_runs is set [bytes]: 8 GiB, about 3 h of a 1 kHz physics-rate log.
inline constexpr double kMaxLogBytes = 8.0 * (1ull << 30);

/// Loads, validates and resolves a scenario file (keys in scenarios/REFERENCE.md,
/// declared in sim/scenario/scenario_schema*.cc). Strict: an
/// unknown, duplicate or missing key, a wrong type or a bad value throws InputError
/// "FILE:LINE:COL: key.path: what is wrong (got X)". Paths resolve against the
/// scenario's folder. Loads the robot's URDF too.
Scenario load_scenario(const std::filesystem::path& file, const ScenarioLoadOptions& options = {});

/// The name a scenario file declares (its `name:`, checked as load_scenario checks it),
/// read without loading anything else (an override of `name` counts); nullopt when the file cannot
/// be read or holds no valid name, for which load_scenario gives the error. For naming output
/// folders before the scenarios run.
std::optional<std::string> declared_scenario_name(
    const std::filesystem::path& file, const std::vector<ScenarioOverride>& overrides = {});

/// Loads a scenario file with `overrides` applied first, in order (as a sweep's `set:`
/// does), and records them in Scenario::overrides. A key the declared schema does not
/// know, or a value the loader refuses, is an InputError "FILE: overrides.KEY: what is
/// wrong (got X)" (options.override_label names it).
Scenario load_scenario(const std::filesystem::path& file,
                       const std::vector<ScenarioOverride>& overrides,
                       const ScenarioLoadOptions& options = {});

/// A registered law's gains: `base` with `settings` (gain name -> YAML value text) put
/// over them, each read as a scenario's gain is (its bound; an unknown name is "unknown
/// key, expected one of ..."). Messages name the gain as `origin: LAW.GAIN` ("--gains:
/// kanayama.kx: must be >= 0 (got -1)"). REQUIRES: `law` is registered.
ParameterValues law_gains_with(const std::string& law, const ParameterValues& base,
                               const std::vector<ScenarioOverride>& settings,
                               const std::string& origin);

/// The same from text already read; `file` names it in messages and anchors paths.
Scenario parse_scenario(const std::string& text, const std::filesystem::path& file,
                        const ScenarioLoadOptions& options = {});

}  // namespace wmr
