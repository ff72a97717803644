#pragma once

#include <CLI/CLI.hpp>

namespace wmr {

/// Adds `wmrsim sweep SWEEP [--shard I/N] [--jobs J] [--out DIR]`: expands and
/// validates a sweep file, runs this shard's unfinished runs on J forked workers,
/// writes each run's row as it ends and, once every run of the shard has one, the
/// table (results.csv, or results-shard-I-of-N.csv for a shard of N > 1). Exit 0 when
/// the table is written, 2 on bad input, 4 when a run errored or crashed (the table
/// still has its row), 130 when interrupted (finished rows stay; rerun to resume).
void add_sweep_command(CLI::App& app, int& exit_code);

}  // namespace wmr
