#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "sim/bullet/robot_model_cache.h"
#include "sim/scenario/scenario.h"

namespace wmr {

/// A parameter sweep, as loaded and expanded from a sweep file (keys in README.md,
/// "Sweeps"): a base scenario, fixed overrides, a grid and Monte Carlo draws, unrolled
/// into one validated scenario per run. Plain data.

/// One run of a sweep. Its index and seed depend only on the sweep file, never on how
/// the sweep is split over workers or shards.
struct SweepRun {
  std::uint64_t index{0};           // position in the sweep, 0-based
  std::uint64_t seed{0};            // run_seed(sweep seed, index): the scenario's `seed`
  std::vector<std::string> values;  // one per Sweep::parameters, as written to results.csv
  std::string scenario_text;        // the base with every override applied (YAML), validated
                                    // at load; run_scenario() builds it when the run runs
};

struct Sweep {
  std::filesystem::path source;             // the sweep file
  std::string name;                         // plain name; names the default output folder
  std::filesystem::path base;               // the base scenario file, resolved
  std::uint64_t seed{0};                    // the sweep's seed
  std::vector<std::string> parameters;      // key paths: grid keys, then Monte Carlo keys
  std::vector<SweepRun> runs;               // every run, ordered by index
  std::shared_ptr<RobotModelCache> robots;  // the robots the runs use, loaded at validation
  std::uint64_t fingerprint{0};             // hash of every run's scenario text, values, the
                                            // samples its path reads from a file, and its
                                            // robot's URDF and mesh files
};

}  // namespace wmr
