#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/scenario/sample_file.h"

namespace wmr {

/// The declared schema of scenario files. Every key of every section is declared once,
/// with its type, unit, default, bounds and a one-line description: the loader reads
/// through the declarations (sim/scenario/schema_reader.h), sweeps check their key paths
/// against them, and the reference (sim/scenario/scenario_reference.h) lists them.

/// The valid range of a number.
enum class Bound { kAny, kPositive, kNonNegative, kNonZero, kProbability };

/// "" when `value` is within `bound`, else what is wrong ("must be > 0").
std::string bound_problem(Bound bound, double value);
/// The bound as the reference shows it ("> 0"; "" for kAny).
std::string bound_text(Bound bound);

/// What is known of one key: enough to document it and to check a key path.
struct KeyDoc {
  std::string name{};
  std::string type{};  // "number", "integer", "boolean", "string", "choice", "list", "map"...
  std::string unit{};  // SI unit ("m/s"), "-" for a pure number, "" when not a number
  std::string default_text{};  // the default, "required" or "none"
  std::string bounds{};        // valid values ("> 0", "one of a, b"); "" when any
  std::string doc{};           // one line
  std::string applies_to{};    // the variants (controller or trajectory types) that read it
  std::size_t list_size{0};    // a list of this many numbers: a sweep may set one entry
  std::string section{};       // a map or a list of maps: the path of its SectionDoc
};

/// One section (a YAML map) and its keys in the order the loader reads them.
struct SectionDoc {
  std::string path{};  // "" for the document root, "physics.friction_patches[]" for a list's maps
  std::string variant{};  // the controller or trajectory type it belongs to ("a|b": to
                          // either); "" for all
  std::string doc{};
  std::vector<KeyDoc> keys{};
  // Keys are free names (a plugin's parameters): every one is like keys[0], whose name
  // is a placeholder.
  bool any_key{false};
};

/// What kind of value a declared parameter takes.
enum class ParameterKind {
  kNumber,      // a finite number within `bound` (ParameterValues::number)
  kPoints,      // a list of at least `min_count` points [x, y], none equal to the one before
                // it (ParameterValues::points)
  kSampleFile,  // a CSV file of samples, relative to the scenario file, that must be a
                // regular file holding `samples` (sim/scenario/sample_file.h); read once
                // at load (ParameterValues::samples)
};

/// One value a registered controller or trajectory declares (its gains or its shape):
/// a number unless `kind` says otherwise.
struct ParameterSchema {
  std::string name;
  std::string unit;
  Bound bound{Bound::kAny};
  std::optional<double> default_value;  // nullopt: required (points and files always are)
  std::string doc;
  ParameterKind kind{ParameterKind::kNumber};
  std::size_t min_count{0};    // kPoints: the fewest points
  SampleFileLayout samples{};  // kSampleFile: the columns and fewest rows
};

/// A required list of points [x, y] in `unit` (at least `min_points`).
ParameterSchema points_parameter(std::string name, std::string unit, std::size_t min_points,
                                 std::string doc);
/// A required CSV file of samples laid out as `layout`.
ParameterSchema sample_file_parameter(std::string name, SampleFileLayout layout, std::string doc);

/// Every section of a scenario file, root first, then in reading order; each registered
/// controller's gains and each trajectory's keys form a section of their own variant.
std::vector<SectionDoc> scenario_schema();

/// What is wrong with a key path, and the component at fault.
struct KeyPathProblem {
  std::string message;    // "unknown key, expected one of a, b"
  std::string component;  // the offending component as written
};

/// Checks a scenario key path as a sweep writes it, split at its dots
/// ({"controller", "gains", "h1"}, {"initial_pose", "1"},
/// {"physics", "friction_patches", "0", "friction"}): nullopt when the schema declares
/// it for some controller or trajectory type (the loader then checks it against the
/// scenario's own).
std::optional<KeyPathProblem> scenario_key_problem(const std::vector<std::string>& components);

}  // namespace wmr
