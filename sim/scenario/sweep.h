#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "sim/robot/robot_model_cache.h"
#include "sim/scenario/scenario.h"

namespace wmr {

/// A parameter sweep, as loaded and expanded from a sweep file (keys in
/// scenarios/sweeps/README.md): a base scenario, fixed overrides, a grid and Monte Carlo
/// draws, unrolled into one run per combination, each validated at load and built again
/// when it runs.

/// The base document and every override a run can take (sweep_loader.cc): what
/// run_scenario() builds a run's scenario from.
struct SweepDefinition;

/// One run of a sweep. Its index and seed depend only on the sweep file, never on how
/// the sweep is split over workers or shards.
struct SweepRun {
  std::uint64_t index{0};                 // position in the sweep, 0-based
  std::uint64_t seed{0};                  // run_seed(sweep seed, index): the scenario's `seed`
  std::vector<std::string> values;        // one per Sweep::parameters, as written to results.csv
  std::vector<std::uint32_t> grid_point;  // per grid axis, the index of its value
};

struct Sweep {
  std::filesystem::path source;                       // the sweep file
  std::string name;                                   // plain name; names the default output folder
  std::filesystem::path base;                         // the base scenario file, resolved
  std::uint64_t seed{0};                              // the sweep's seed
  std::vector<std::string> parameters;                // key paths: grid keys, then Monte Carlo keys
  std::vector<SweepRun> runs;                         // every run, ordered by index
  std::shared_ptr<const SweepDefinition> definition;  // what each run is built from
  std::shared_ptr<RobotModelCache> robots;  // the robots the runs use, loaded at validation
  std::uint64_t fingerprint{0};             // hash of the base scenario's text, the fixed
                                            // overrides, every run's seed and values, the
                                            // samples a path reads from a file, and each
                                            // robot's URDF and mesh files
};

}  // namespace wmr
