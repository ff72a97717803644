#include "sim/scenario/sweep_loader.h"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <functional>
#include <optional>
#include <set>
#include <system_error>

#include "sim/io/fnv1a.h"
#include "sim/io/input_error.h"
#include "sim/io/number_text.h"
#include "sim/io/text_file.h"
#include "sim/robot/robot_model_cache.h"
#include "sim/scenario/key_path.h"
#include "sim/scenario/scenario_loader.h"
#include "sim/scenario/schema.h"
#include "sim/scenario/sweep_seed.h"
#include "sim/scenario/yaml_reader.h"

namespace wmr {
namespace {

// Past this a sweep is almost surely a typo (and would hold every scenario in memory).
constexpr std::uint64_t kMaxRuns = 100000;  // each run is validated at load
// A truncated normal redraws at most this often before the sweep is refused.
constexpr int kMaxRedraws = 1000;

/// An error at `node` of the sweep file.
InputError error_at(const std::filesystem::path& file, const YAML::Node& node, std::string key_path,
                    std::string message, std::optional<std::string> value = std::nullopt) {
  InputLocation where{file, 0, 0, std::move(key_path), std::move(message), std::move(value)};
  const YAML::Mark mark = node.Mark();
  if (!mark.is_null()) {
    where.line = mark.line + 1;
    where.column = mark.column + 1;
  }
  return InputError(where);
}

std::string flow_text(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter out;
  out.SetMapFormat(YAML::Flow);
  out.SetSeqFormat(YAML::Flow);
  out << node;
  return out.c_str();
}

KeyPath parse_key_path(const std::filesystem::path& file, const YAML::Node& key,
                       const std::string& where) {
  const std::optional<KeyPath> parsed = split_key_path(key.Scalar());
  if (!parsed) throw_at(file, key, where, "expected a scenario key path such as physics.dt");
  const KeyPath& path = *parsed;
  if (path.components.front() == "seed") {
    throw_at(file, key, where, "the sweep sets each run's seed; set the sweep's own seed instead");
  }
  if (const std::optional<KeyPathProblem> problem = scenario_key_problem(path.components)) {
    throw error_at(file, key, where, problem->message, problem->component);
  }
  return path;
}

/// One value put at a key path of the base scenario, and where the sweep file says so.
struct Override {
  const KeyPath* key{nullptr};
  YAML::Node value;
  YAML::Node origin;  // the node in the sweep file, for messages
  std::string where;  // its key path in the sweep file
  std::string shown;  // the value as results.csv shows it
};

void apply(const std::filesystem::path& file, YAML::Node root, const Override& o) {
  const std::string problem = set_at_key_path(root, *o.key, o.value);
  if (!problem.empty()) throw_at(file, o.origin, o.where, problem);
}

struct Distribution {
  enum class Kind { kUniform, kNormal } kind{Kind::kUniform};
  double a{0.0};              // uniform: min; normal: mean
  double b{0.0};              // uniform: max; normal: standard deviation
  std::optional<double> min;  // normal: truncation bounds, by redrawing
  std::optional<double> max;
};

Distribution read_distribution(const YAML::Node& node, const std::string& path,
                               const std::filesystem::path& file) {
  YamlMap map(node, path, file);
  Distribution d;
  const YAML::Node kind = map.required("distribution");
  d.kind = static_cast<Distribution::Kind>(
      as_choice(file, kind, map.path_of("distribution"), {"uniform", "normal"}));
  if (d.kind == Distribution::Kind::kUniform) {
    d.a = as_finite_number(file, map.required("min"), map.path_of("min"));
    const YAML::Node max = map.required("max");
    d.b = as_finite_number(file, max, map.path_of("max"));
    if (!(d.b > d.a)) throw_at(file, max, map.path_of("max"), "must be > min");
  } else {
    d.a = as_finite_number(file, map.required("mean"), map.path_of("mean"));
    const YAML::Node sd = map.required("stddev");
    d.b = as_finite_number(file, sd, map.path_of("stddev"));
    if (!(d.b >= 0.0)) throw_at(file, sd, map.path_of("stddev"), "must be >= 0");
    if (auto min = map.optional("min")) d.min = as_finite_number(file, *min, map.path_of("min"));
    if (auto max = map.optional("max")) {
      d.max = as_finite_number(file, *max, map.path_of("max"));
      if (d.min && !(*d.max > *d.min)) throw_at(file, *max, map.path_of("max"), "must be > min");
    }
  }
  map.finish();
  return d;
}

/// One draw; nullopt when truncation rejected kMaxRedraws draws in a row.
std::optional<double> draw(const Distribution& d, SplitMix64& rng) {
  if (d.kind == Distribution::Kind::kUniform) return d.a + (d.b - d.a) * rng.uniform01();
  for (int attempt = 0; attempt < kMaxRedraws; ++attempt) {
    const double x = d.a + d.b * rng.standard_normal();
    if ((!d.min || x >= *d.min) && (!d.max || x <= *d.max)) return x;
  }
  return std::nullopt;
}

}  // namespace

/// One axis of the grid: a key and its values, or (zip) several keys whose i-th values go
/// together.
struct SweepGridAxis {
  std::vector<std::size_t> keys;
  std::vector<std::vector<Override>> points;  // per point, one override per key
};

/// A Monte Carlo parameter.
struct SweepRandomAxis {
  std::size_t key;
  Distribution distribution;
  YAML::Node origin;
  std::string where;
};

struct SweepDefinition {
  std::filesystem::path file;  // the sweep file, for messages
  YAML::Node base;             // the base scenario's document
  std::vector<KeyPath> keys;   // never reallocated once filled (an Override points in)
  std::vector<Override> fixed;
  std::vector<SweepGridAxis> grid;
  std::vector<SweepRandomAxis> random;
};

namespace {

/// The overrides of `run` in the order they apply: set, grid, monte_carlo.
std::vector<Override> run_overrides(const SweepDefinition& d, const SweepRun& run) {
  std::vector<Override> applied = d.fixed;
  for (std::size_t g = 0; g < d.grid.size(); ++g) {
    const std::vector<Override>& point = d.grid[g].points[run.grid_point[g]];
    applied.insert(applied.end(), point.begin(), point.end());
  }
  // A run's drawn values close its list of values, in the order of the axes.
  const std::size_t first_drawn = run.values.size() - d.random.size();
  for (std::size_t r = 0; r < d.random.size(); ++r) {
    const std::string& drawn = run.values[first_drawn + r];
    const SweepRandomAxis& axis = d.random[r];
    applied.push_back({&d.keys[axis.key], YAML::Node(drawn), axis.origin,
                       axis.where + " (run " + std::to_string(run.index) + " drew " + drawn + ")",
                       drawn});
  }
  return applied;
}

/// The base scenario with `applied` put in and `seed` set to the run's seed, as YAML.
std::string run_scenario_text(const SweepDefinition& d, const SweepRun& run,
                              const std::vector<Override>& applied) {
  YAML::Node document = YAML::Clone(d.base);
  for (const Override& o : applied) apply(d.file, document, o);
  document["seed"] = run.seed;
  YAML::Emitter emitter;
  emitter << document;
  return emitter.c_str();
}

}  // namespace

Sweep parse_sweep(const std::string& text, const std::filesystem::path& file,
                  const SweepLoadOptions& options) {
  const YAML::Node document = parse_yaml_document(text, file, "sweep");
  YamlMap root(document, "", file);
  Sweep sweep;
  sweep.source = file;
  sweep.name = as_plain_name(file, root.required("name"), "name");
  const YAML::Node base_node = root.required("base");
  sweep.base = file.parent_path() / as_string(file, base_node, "base");
  // The error_code overload: a path the OS rejects (ENAMETOOLONG, ELOOP) is bad input, not a throw.
  std::error_code ec;
  if (!std::filesystem::is_regular_file(sweep.base, ec)) {
    throw_at(file, base_node, "base",
             "no such scenario file: " + sweep.base.string() +
                 (ec && ec != std::errc::no_such_file_or_directory ? " (" + ec.message() + ")"
                                                                   : std::string()));
  }
  if (auto seed = root.optional("seed")) {
    const long long value = as_integer(file, *seed, "seed");
    if (value < 0) throw_at(file, *seed, "seed", "must be >= 0");
    sweep.seed = static_cast<std::uint64_t>(value);
  }

  const auto definition = std::make_shared<SweepDefinition>();
  definition->file = file;
  std::vector<KeyPath>& keys = definition->keys;
  std::vector<Override>& fixed = definition->fixed;
  std::vector<SweepGridAxis>& grid = definition->grid;
  std::vector<SweepRandomAxis>& random = definition->random;
  std::uint64_t samples = 1;

  struct PendingKey {
    YAML::Node key;
    std::string where;
  };
  std::vector<PendingKey> pending;
  const auto collect = [&](const YAML::Node& map_node, const std::string& path) {
    YamlMap map(map_node, path, file);
    for (const auto& entry : map_node) {
      if (path == "grid" && entry.first.Scalar() == "zip") {
        YamlMap zip(entry.second, "grid.zip", file);
        for (const auto& zipped : entry.second) {
          pending.push_back({zipped.first, zip.path_of(zipped.first.Scalar())});
        }
        continue;
      }
      pending.push_back({entry.first, map.path_of(entry.first.Scalar())});
    }
  };
  const std::optional<YAML::Node> set_node = root.optional("set");
  const std::optional<YAML::Node> grid_node = root.optional("grid");
  const std::optional<YAML::Node> mc_node = root.optional("monte_carlo");
  std::optional<YAML::Node> parameters_node;
  if (set_node) collect(*set_node, "set");
  if (grid_node) collect(*grid_node, "grid");
  if (mc_node) {
    YamlMap mc(*mc_node, "monte_carlo", file);
    const YAML::Node samples_node = mc.required("samples");
    const long long n = as_integer(file, samples_node, "monte_carlo.samples");
    if (n < 1) throw_at(file, samples_node, "monte_carlo.samples", "must be >= 1");
    samples = static_cast<std::uint64_t>(n);
    parameters_node = mc.required("parameters");
    mc.finish();
    collect(*parameters_node, "monte_carlo.parameters");
  }
  root.finish();
  if (!grid_node && !mc_node) {
    throw error_at(file, document, "grid",
                   "missing required key: a sweep needs grid, monte_carlo or both", "neither");
  }
  keys.reserve(pending.size());
  for (const PendingKey& p : pending) keys.push_back(parse_key_path(file, p.key, p.where));

  std::size_t next_key = 0;
  if (set_node) {
    for (const auto& entry : *set_node) {
      const std::size_t k = next_key++;
      fixed.push_back({&keys[k], entry.second, entry.second, pending[k].where, ""});
    }
  }
  std::uint64_t grid_points = 1;
  std::function<void(const YAML::Node&, bool)> add_axis = [&](const YAML::Node& map_node,
                                                              bool zipped) {
    SweepGridAxis axis;
    for (const auto& entry : map_node) {
      if (!zipped && entry.first.Scalar() == "zip") {
        add_axis(entry.second, true);
        continue;
      }
      const std::size_t k = next_key++;
      const YAML::Node& list = entry.second;
      if (!list.IsSequence() || list.size() == 0) {
        throw_at(file, list, pending[k].where, "expected a non-empty list of values");
      }
      if (!axis.points.empty() && axis.points.size() != list.size()) {
        throw_at(file, list, pending[k].where,
                 "zipped lists must have equal lengths, " + pending[axis.keys.front()].where +
                     " has " + std::to_string(axis.points.size()));
      }
      axis.points.resize(list.size());
      axis.keys.push_back(k);
      for (std::size_t i = 0; i < list.size(); ++i) {
        axis.points[i].push_back({&keys[k], list[i], list[i],
                                  pending[k].where + "[" + std::to_string(i) + "]",
                                  flow_text(list[i])});
      }
      if (!zipped) {
        grid_points *= axis.points.size();
        if (grid_points > kMaxRuns) {
          throw_at(file, list, pending[k].where,
                   "the grid has more than " + std::to_string(kMaxRuns) + " points");
        }
        grid.push_back(std::move(axis));
        axis = SweepGridAxis{};
      }
    }
    if (zipped) {
      if (axis.points.empty()) throw_at(file, map_node, "grid.zip", "expected keys to zip");
      grid_points *= axis.points.size();
      if (grid_points > kMaxRuns) {
        throw_at(file, map_node, "grid.zip",
                 "the grid has more than " + std::to_string(kMaxRuns) + " points");
      }
      grid.push_back(std::move(axis));
    }
  };
  if (grid_node) add_axis(*grid_node, false);
  if (parameters_node) {
    for (const auto& entry : *parameters_node) {
      const std::size_t k = next_key++;
      random.push_back({k, read_distribution(entry.second, pending[k].where, file), entry.second,
                        pending[k].where});
    }
  }
  // A key swept twice would make its column ambiguous.
  std::vector<std::size_t> swept;
  for (const SweepGridAxis& axis : grid)
    swept.insert(swept.end(), axis.keys.begin(), axis.keys.end());
  for (const SweepRandomAxis& axis : random) swept.push_back(axis.key);
  for (std::size_t i = 0; i < swept.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (keys[swept[i]].dotted == keys[swept[j]].dotted) {
        throw_at(file, pending[swept[i]].key, pending[swept[i]].where,
                 "already swept as " + pending[swept[j]].where);
      }
    }
    sweep.parameters.push_back(keys[swept[i]].dotted);
  }
  if (samples > kMaxRuns / grid_points) {
    throw error_at(
        file, *mc_node, "monte_carlo.samples",
        "the sweep has more than " + std::to_string(kMaxRuns) + " runs",
        std::to_string(grid_points) + " grid points x " + std::to_string(samples) + " samples");
  }

  const std::string base_text = read_text_file(sweep.base);
  definition->base = parse_yaml(base_text, sweep.base);
  if (!definition->base.IsMap()) {
    throw_at(file, base_node, "base", "the base scenario is not a map of scenario keys");
  }
  if (!options.base_overrides.empty()) {
    // Checked on the base alone first, so that a refused value is named as given.
    ScenarioLoadOptions check;
    check.override_label = options.override_label;
    check.robot_cache = options.robot_cache.get();
    load_scenario(sweep.base, options.base_overrides, check);
    for (const ScenarioOverride& o : options.base_overrides) {
      set_at_key_path(definition->base, *split_key_path(o.key), YAML::Load(o.value));
    }
  }
  sweep.definition = definition;

  // A run's scenario is a function of the base's text, the fixed overrides, its values and
  // its seed: those are hashed rather than every run's scenario text.
  std::uint64_t fingerprint = kFnv1aOffset;
  for (const std::string& p : sweep.parameters) fingerprint = fnv1a_field(fingerprint, p);
  fingerprint = fnv1a_field(fingerprint, base_text);
  for (const ScenarioOverride& o : options.base_overrides) {
    fingerprint = fnv1a_field(fnv1a_field(fingerprint, o.key), o.value);
  }
  for (const Override& o : fixed) {
    fingerprint = fnv1a_field(fnv1a_field(fingerprint, o.key->dotted), flow_text(o.value));
  }
  const std::uint64_t total = grid_points * samples;
  sweep.runs.reserve(total);
  std::set<std::pair<std::size_t, std::size_t>> validated_points;  // (axis, point)
  sweep.robots = options.robot_cache ? options.robot_cache : std::make_shared<RobotModelCache>();
  ScenarioLoadOptions load_options;
  load_options.robot_cache = sweep.robots.get();
  std::set<std::uint64_t> robot_digests_seen;
  std::set<std::filesystem::path> plugins_seen;
  std::set<const HeightGrid*> grids_seen;
  for (std::uint64_t index = 0; index < total; ++index) {
    SweepRun run;
    run.index = index;
    run.seed = run_seed(sweep.seed, index);
    // Row-major: the last grid key varies fastest.
    std::uint64_t point = index / samples;
    run.grid_point.resize(grid.size());
    for (std::size_t g = grid.size(); g-- > 0;) {
      run.grid_point[g] = static_cast<std::uint32_t>(point % grid[g].points.size());
      point /= grid[g].points.size();
    }
    for (std::size_t g = 0; g < grid.size(); ++g) {
      for (const Override& o : grid[g].points[run.grid_point[g]]) run.values.push_back(o.shown);
    }
    // A stream of its own, apart from the scenario's seed use (encoder faults).
    SplitMix64 rng(mix64(run.seed ^ 0x6d6f6e7465636172ULL));
    for (const SweepRandomAxis& axis : random) {
      const std::optional<double> value = draw(axis.distribution, rng);
      if (!value) {
        throw_at(file, axis.origin, axis.where,
                 "run " + std::to_string(index) + ": min/max reject nearly every draw");
      }
      run.values.push_back(shortest_text(*value));
    }

    // A grid value is one override; a Monte Carlo axis, whatever it drew, is one too.
    bool brings_new_override = index == 0;
    for (std::size_t g = 0; g < grid.size(); ++g) {
      brings_new_override =
          validated_points.insert({g, run.grid_point[g]}).second || brings_new_override;
    }
    Scenario scenario;  // validated here, dropped at the end of the iteration
    if (options.validate_every_run || brings_new_override) {
      const std::vector<Override> applied = run_overrides(*definition, run);
      try {
        scenario =
            parse_scenario(run_scenario_text(*definition, run, applied), sweep.base, load_options);
      } catch (const InputError& e) {
        // The base scenario's error, placed at the override that caused it when one did.
        const std::optional<InputLocation>& where = e.location();
        if (where && !where->key_path.empty()) {
          for (auto o = applied.rbegin(); o != applied.rend(); ++o) {
            if (!key_path_covers(o->key->loader_path, where->key_path)) continue;
            throw error_at(
                file, o->origin,
                o->where + (where->key_path == o->key->loader_path ? std::string()
                                                                   : ": " + where->key_path),
                where->message, where->value);
          }
        }
        std::string shown;
        for (std::size_t p = 0; p < sweep.parameters.size(); ++p) {
          shown += (p == 0 ? "" : ", ") + sweep.parameters[p] + "=" + run.values[p];
        }
        throw error_at(file, base_node, "base",
                       "run " + std::to_string(index) + " (" + shown +
                           "): " + (where ? InputError::unplaced(*where) : std::string(e.what())));
      }
    }
    fingerprint = fnv1a_field(fingerprint, std::to_string(run.seed));
    for (const std::string& v : run.values) fingerprint = fnv1a_field(fingerprint, v);
    // A path read from a file is part of the run too: a resumed sweep whose samples
    // changed must not mix old rows with new ones.
    for (const auto& [name, table] : scenario.trajectory.parameters.sample_entries()) {
      for (const std::vector<double>& column : table->values) {
        for (const double value : column) {
          fingerprint = fnv1a_field(fingerprint, shortest_text(value));
        }
      }
    }
    // So is a heightfield's grid (read from an image) and a plugin law's library or a
    // Python law's module: a rebuilt plugin or an edited module computes other numbers.
    // Each distinct one is hashed once.
    const std::shared_ptr<const HeightGrid>& heights = scenario.physics.terrain.grid;
    if (heights && grids_seen.insert(heights.get()).second) {
      for (const double h : heights->height)
        fingerprint = fnv1a_field(fingerprint, shortest_text(h));
    }
    if (const auto& plugin = scenario.controller.plugin;
        plugin && plugins_seen.insert(plugin->file).second) {
      fingerprint = fnv1a_field(fingerprint, plugin->file.string());
      fingerprint = fnv1a_field(fingerprint, read_text_file(plugin->file));
    }
    // The robot is part of every run too: its URDF and every file it reads, so that a
    // resume after the robot changed is refused rather than mixing rows of two robots.
    // By digest, not by URDF: robot_args may make one xacro file include other files.
    const RobotModel& robot = scenario.robot;
    if (!robot.source.empty()) {
      const std::uint64_t digest = sweep.robots->files_digest(robot);
      if (robot_digests_seen.insert(digest).second) {
        fingerprint = fnv1a_field(fingerprint, std::to_string(digest));
      }
    }
    sweep.runs.push_back(std::move(run));
  }
  sweep.fingerprint = fingerprint;
  return sweep;
}

Scenario run_scenario(const Sweep& sweep, const SweepRun& run) {
  ScenarioLoadOptions options;
  options.robot_cache = sweep.robots.get();
  const SweepDefinition& definition = *sweep.definition;
  return parse_scenario(run_scenario_text(definition, run, run_overrides(definition, run)),
                        sweep.base, options);
}

Sweep load_sweep(const std::filesystem::path& file, const SweepLoadOptions& options) {
  return parse_sweep(read_text_file(file), file, options);
}

}  // namespace wmr
