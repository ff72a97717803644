#pragma once

// Internal to the scenario_schema*.cc files, which declare the scenario sections
// (scenario_schema.h): the key docs and readers that several sections use, and the readers
// of root keys that the root schema (scenario_schema.cc) takes from the section files.

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/scenario/scenario.h"
#include "sim/scenario/schema.h"

namespace wmr::scenario_schema_detail {

/// A key whose value is a section of its own; optional ones default to that
/// section's defaults unless `default_text` says otherwise.
KeyDoc section_key(std::string name, std::string section, std::string doc, std::string type = "map",
                   std::string default_text = "its defaults");

/// A key whose value is a string, with no default shown.
KeyDoc string_key(std::string name, std::string doc);

/// The words separated by ", ".
std::string joined(const std::vector<std::string>& words);

/// A list of exactly `count` numbers, each > 0, into out[0..count).
void read_positive_numbers(const YAML::Node& node, const std::string& path,
                           const std::filesystem::path& file, std::size_t count, double* out);

// Root keys read by the file of their section. Each throws InputError as the schema
// readers do.

/// `controller` (scenario_schema_controller.cc): a registered law and its gains, or a
/// plugin law, whose library is opened and one law built; its period a multiple of
/// scenario.physics.dt, which is read before it.
void read_controller(const YAML::Node& node, const std::string& path,
                     const std::filesystem::path& file, Scenario& scenario);
/// `communication` (scenario_schema_controller.cc): its delay a multiple of
/// s.physics.dt, its drop probability < 1.
void read_communication(const YAML::Node& node, const std::string& path,
                        const std::filesystem::path& file, Scenario& s);
/// `terrain` (scenario_schema_world.cc): the keys its type needs, and nothing else; a
/// heightfield's image is read.
void read_terrain(const YAML::Node& node, const std::string& path,
                  const std::filesystem::path& file, TerrainConfig& terrain);
/// `obstacles` (scenario_schema_world.cc): a list of boxes.
void read_obstacles(const YAML::Node& node, const std::string& path,
                    const std::filesystem::path& file, Scenario& s);
/// `disturbances` (scenario_schema_world.cc): a list of wrenches.
void read_disturbances(const YAML::Node& node, const std::string& path,
                       const std::filesystem::path& file, Scenario& s);
/// `expect` (scenario_schema_outputs.cc): bounds on registered metrics.
std::vector<MetricExpectation> read_expect(const YAML::Node& node, const std::string& path,
                                           const std::filesystem::path& file);

}  // namespace wmr::scenario_schema_detail
