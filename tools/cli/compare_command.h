#pragma once

#include <CLI/CLI.hpp>

#include "sim/scenario/scenario.h"

namespace wmr {

/// Adds `wmrsim compare SCENARIO [--controllers A,B,...] [--out DIR] [--mode M]
/// [--no-plots]`: runs the scenario once per controller (same reference, start,
/// plant, period and limits) into DIR/<controller>/, then writes DIR/comparison.md,
/// DIR/comparison.csv (tools/cli/comparison_table.h) and DIR/plots/compare_trajectory.png
/// and compare_error.png. `expect:` is not applied: its thresholds are for the
/// scenario's own controller, which `wmrsim check` judges. Exit code 0 when the
/// comparison is written, 2 bad input, 3 when some controller diverged (its row
/// says so; the rest is still written), 4 when the plots fail. The laws are the
/// registered ones and, for a scenario whose controller is a plugin, that plugin law
/// (`plugin` in --controllers, listed first by default), which runs with the scenario's
/// parameters and is named by its name().
void add_compare_command(CLI::App& app, int& exit_code);

/// The controller configuration the law `type` (registered, or `plugin`) runs with in a comparison
/// on `scenario`: the scenario's period and limits; its gains when `type` is the scenario's own
/// controller, else the law's registered comparison gains (sim/scenario/builtin_controllers.cc says
/// why each is chosen).
ControllerConfig comparison_controller(const Scenario& scenario, const std::string& type);

}  // namespace wmr
