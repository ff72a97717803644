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
/// registered ones and, for a scenario whose controller is a plugin or a Python class,
/// that law (`plugin` or `python` in --controllers, listed first by default), which runs
/// with the scenario's parameters and is named by its name().
void add_compare_command(CLI::App& app, int& exit_code);

/// The controller configuration the law `type` (registered, `plugin` or `python`) runs with in a
/// comparison on `scenario`: the scenario's period and limits; its gains when `type` is the
/// scenario's own controller, else the law's registered defaults (default_gains in
/// sim/scenario/builtin_controllers.cc, which says why each is chosen); then `gains`
/// (--gains LAW.GAIN=VALUE, each "LAW.GAIN" -> value text) for that law put over them.
/// Throws InputError for a --gains value the law's schema refuses.
ControllerConfig comparison_controller(
    const Scenario& scenario, const std::string& type,
    const std::vector<std::pair<std::string, std::string>>& gains = {});

/// The --gains settings as (LAW.GAIN, value) pairs; throws InputError naming the setting
/// for one that is not LAW.GAIN=VALUE with LAW a registered law.
std::vector<std::pair<std::string, std::string>> parse_gain_settings(
    const std::vector<std::string>& settings);

}  // namespace wmr
