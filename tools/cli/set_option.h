#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "sim/scenario/scenario_override.h"

namespace wmr {

/// Adds `--set KEY=VALUE` (repeatable) to a subcommand: a scenario value put over the
/// file's before it loads, through the same schema (`--set physics.dt=0.002`,
/// `--set controller.gains.c=2`, `--set initial_pose=[0,0,0]`). Every command that runs
/// scenarios takes it the same way.
void add_set_option(CLI::App& command, std::vector<std::string>& settings);

/// The --set values as overrides, in order. Throws InputError for one without `=` or
/// without a key.
std::vector<ScenarioOverride> overrides_of(const std::vector<std::string>& settings);

/// How messages name a --set key ("--set physics.dt: ..."): ScenarioLoadOptions's
/// override_label for a command's loads.
inline constexpr const char* kSetOptionLabel = "--set ";

}  // namespace wmr
