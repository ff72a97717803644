#pragma once

#include <CLI/CLI.hpp>

namespace wmr {

/// Adds `wmrsim run SCENARIO [--out DIR] [--mode kinematic|physics]`: runs one
/// scenario, writes its outputs, prints a report and sets `exit_code`.
void add_run_command(CLI::App& app, int& exit_code);

}  // namespace wmr
