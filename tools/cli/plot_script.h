#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace wmr {

/// tools/plots/plot_run.py could not make its plots (no interpreter, no matplotlib, a
/// malformed log); the message is the script's own one-line error or why it did
/// not start.
class PlotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The plot script wmrsim runs: WMRSIM_PLOT_SCRIPT when set; else the installed copy,
/// PREFIX/share/wmrsim/plots/plot_run.py beside the executable's PREFIX/bin/; else, for a
/// binary in its build tree, the source tree's tools/plots/plot_run.py. Throws PlotError
/// naming both places when neither holds it.
std::filesystem::path plot_script_path();

/// Writes RUN_DIR/plots/*.png from RUN_DIR/log.csv (and summary.json) by running
/// plot_script_path() under Debian's /usr/bin/python3, which sees python3-matplotlib
/// whatever python3 comes first on PATH. WMRSIM_PYTHON overrides the interpreter.
/// Blocks until the script ends; throws PlotError when it fails.
void write_run_plots(const std::filesystem::path& run_dir);

/// Writes OUT_DIR/plots/compare_trajectory.png and compare_error.png overlaying the
/// runs, each given as (label, run folder holding log.csv). Throws PlotError.
void write_comparison_plots(const std::filesystem::path& out_dir,
                            const std::vector<std::pair<std::string, std::filesystem::path>>& runs);

/// The file names write_run_plots makes, in the order a report shows them.
const std::vector<std::string>& run_plot_names();

}  // namespace wmr
