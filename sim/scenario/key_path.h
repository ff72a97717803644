#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

namespace wmr {

/// A scenario key path such as "controller.gains.h1" or "initial_pose.1" (a number
/// indexes a list), as sweeps and overrides name the key they set.
struct KeyPath {
  std::string dotted;                   // as written
  std::string loader_path;              // as the scenario loader names it: initial_pose[1]
  std::vector<std::string> components;  // split at the dots
};

/// Splits a dotted key path; nullopt when a component is empty ("a..b", ".a").
std::optional<KeyPath> split_key_path(const std::string& dotted);

/// Puts a copy of `value` at `path` in a scenario document, creating maps on the way;
/// "" when done, else what is wrong ("the base scenario's initial_pose has only 3
/// entries", "the base scenario's duration is not a map").
std::string set_at_key_path(YAML::Node document, const KeyPath& path, const YAML::Node& value);

/// True when the loader's key path `path` ("controller.gains.h1", "initial_pose[1]") is
/// `key` or lies below it.
bool key_path_covers(const std::string& key, const std::string& path);

}  // namespace wmr
