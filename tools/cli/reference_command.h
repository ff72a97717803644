#pragma once

#include <CLI/CLI.hpp>

namespace wmr {

/// Adds `wmrsim reference [--out FILE]`: prints the scenario reference generated from
/// the declared schema (scenarios/REFERENCE.md is its committed copy), or writes it to
/// FILE atomically.
void add_reference_command(CLI::App& app, int& exit_code);

}  // namespace wmr
