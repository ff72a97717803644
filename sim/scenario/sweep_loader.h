#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "sim/scenario/scenario_override.h"
#include "sim/scenario/sweep.h"

namespace wmr {

/// How much of a sweep parse_sweep validates.
struct SweepLoadOptions {
  // true: every run's scenario is built and validated (what `wmrsim sweep` needs).
  // false: only runs that bring a grid value not validated before (each Monte Carlo
  // axis counts as one value), so that validation costs the distinct overrides, not
  // the runs; the other runs are built only by run_scenario(). For fuzzing the loader at
  // depth.
  bool validate_every_run{true};
  // The robots' cache (the sweep keeps it for run_scenario); null: a fresh one, so that
  // the robot's files are read as they are now. A fuzzer shares one across inputs.
  std::shared_ptr<RobotModelCache> robot_cache;
  // Values put over the base scenario's before the sweep's own set:, grid and Monte Carlo
  // (the command line's --set), checked first as the base alone would be, their messages
  // naming them with override_label; part of the fingerprint.
  std::vector<ScenarioOverride> base_overrides;
  std::string override_label{"--set "};
};

/// Loads a sweep file (keys in scenarios/sweeps/README.md), expands it into runs and
/// validates every run's scenario before returning, so that a bad override stops the
/// sweep before anything runs. Strict like scenarios: an unknown, duplicate or missing
/// key, a wrong type or a bad value throws InputError
/// "SWEEP_FILE:LINE:COL: key.path: what is wrong (got X)"; an override the scenario
/// loader refuses is reported at the override's place in the sweep file.
///
/// Run order: grid points in row-major order of the grid's keys as written (the last
/// key varies fastest), and for each grid point `monte_carlo.samples` draws, so
/// index = grid_point * samples + sample. Each run's Monte Carlo values are drawn from
/// a stream seeded by its run seed alone. Overrides are applied in the order set,
/// grid, monte_carlo, then `seed` is set to the run seed.
Sweep load_sweep(const std::filesystem::path& file, const SweepLoadOptions& options);

/// The scenario of one run of `sweep`, built from the base document and the run's
/// overrides (robots from the sweep's cache) when the run runs: a sweep of many runs of a
/// large base holds the base once and each run's values, never a scenario per run.
Scenario run_scenario(const Sweep& sweep, const SweepRun& run);

/// The same from text already read; `file` names it in messages and anchors `base`.
Sweep parse_sweep(const std::string& text, const std::filesystem::path& file,
                  const SweepLoadOptions& options = {});

}  // namespace wmr
