#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "sim/scenario/scenario.h"

namespace wmr {

/// Adds `--mode kinematic|physics` to a subcommand, parsed into `mode` (unset: each
/// scenario's own). Every command that runs scenarios takes it the same way.
void add_mode_option(CLI::App& command, std::optional<PlantMode>& mode, const std::string& help);

}  // namespace wmr
