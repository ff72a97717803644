#pragma once

#include <CLI/CLI.hpp>

namespace wmr {

/// Adds `wmrsim merge DIR... [--out DIR]`: joins the run rows of shard output folders
/// (one shared folder or one per shard) into one results.csv, byte for byte the table
/// an unsharded sweep writes. Exit 2 when the folders hold different sweeps, when rows
/// for one run disagree, or when a run has no row (naming the first missing indices).
void add_merge_command(CLI::App& app, int& exit_code);

}  // namespace wmr
