#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>
#include <vector>

namespace wmr {

/// Adds `wmrsim check SCENARIO... [--junit FILE] [--out DIR] [--mode M] [--plots]`:
/// runs every scenario (a folder stands for its *.yaml files, sorted by name, not
/// recursive), applies each one's `expect:`, prints one line per scenario and a
/// total, optionally writes JUnit XML (tools/cli/junit_report.h) and sets `exit_code`:
/// 0 all passed; otherwise the most severe of 1 (a threshold missed), 3 (diverged),
/// 2 (bad input: a scenario that does not load or cannot be run), 4 (internal
/// error), 130 (interrupted), ranked as in worse_exit_code(). A bad scenario does not
/// stop the others; it becomes an <error> test case. Arguments that name nothing to
/// run (a folder with no *.yaml, a JUnit path in a missing folder) are bad input
/// reported before anything runs or is written.
void add_check_command(CLI::App& app, int& exit_code);

/// The scenario files that `inputs` stand for, in order: a file as given, a folder as
/// its *.yaml files sorted by name. Throws InputError for a folder without any.
std::vector<std::filesystem::path> expand_scenario_inputs(const std::vector<std::string>& inputs);

}  // namespace wmr
