#pragma once

#include <CLI/CLI.hpp>

#include "sim/scenario.h"

namespace wmr {

/// Adds `wmrsim compare SCENARIO [--controllers A,B,...] [--out DIR] [--mode M]
/// [--no-plots]`: runs the scenario once per controller (same reference, start,
/// plant, period and limits) into DIR/<controller>/, then writes DIR/comparison.md,
/// DIR/comparison.csv (tools/comparison_table.h) and DIR/plots/compare_trajectory.png
/// and compare_error.png. `expect:` is not applied: its thresholds are for the
/// scenario's own controller, which `wmrsim check` judges. Exit code 0 when the
/// comparison is written, 2 bad input, 3 when some controller diverged (its row
/// says so; the rest is still written), 4 when the plots fail.
void add_compare_command(CLI::App& app, int& exit_code);

/// The controller configuration `type` runs with in a comparison on `scenario`: the
/// scenario's period and limits; its gains when `type` is the scenario's own
/// controller, else defaults:
/// - improved_smc, classic_smc: every gain 1 (the paper's choice for its circle,
///   section 3.2), classic_smc with pure sgn (boundary_layer 0) as the paper's
///   baseline chatters;
/// - kanayama: kx = 1 /s, ky = 1 /m^2, ktheta = 2 /m: about a reference moving at
///   v_r the lateral error obeys e_y'' + v_r ktheta e_y' + v_r^2 ky e_y = 0, so
///   ktheta = 2 sqrt(ky) damps it critically with natural frequency v_r sqrt(ky).
ControllerConfig comparison_controller(const Scenario& scenario, ControllerType type);

}  // namespace wmr
