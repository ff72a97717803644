#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <filesystem>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "controller/path_parameters.h"
#include "controller/pose.h"
#include "sim/io/input_error.h"
#include "sim/io/number_text.h"
#include "sim/scenario/schema.h"
#include "sim/scenario/yaml_reader.h"

namespace wmr {

/// Reads a map of declared parameters (a controller's gains, a trajectory's shape) in
/// the order of `schema`: a required one must be there, an optional one takes its
/// default; a number must be finite and within its bound, a list of points long enough
/// and without a point repeated at once, a file of samples a regular file (relative to
/// the scenario file, map.file()) whose contents fit its layout; the file is read here,
/// once. Keys outside `schema` are left for the caller's YamlMap (`map`) to reject in
/// its finish(). Throws InputError (a sample file's own errors name its line).
void read_parameters(YamlMap& map, const std::vector<ParameterSchema>& schema,
                     PathParameters& values);

/// The reference entry of a declared number.
KeyDoc parameter_doc(const ParameterSchema& parameter);

/// A number within a bound, read from one located node (throws InputError).
double read_bounded_number(const std::filesystem::path& file, const YAML::Node& node,
                           const std::string& path, Bound bound);

/// Problems of one file gathered in one pass: every key problem (missing, unknown,
/// misspelt) and the first value problem, once each place.
class ErrorCollector {
 public:
  void add(const InputError& error) {
    for (const InputError& part : error.parts()) {
      const std::optional<InputLocation>& where = part.location();
      const bool key_problem = where && where->key_problem;
      if (!key_problem && value_problem_) continue;
      value_problem_ = value_problem_ || !key_problem;
      const std::string place = where ? InputError::place(*where) : std::string(part.what());
      if (!places_.insert(place).second) continue;  // e.g. a typo met by required and finish
      errors_.push_back(part);
    }
  }
  void throw_if_any() {
    if (!errors_.empty()) throw InputError::combined(std::move(errors_));
  }

 private:
  std::vector<InputError> errors_;
  std::set<std::string> places_;
  bool value_problem_{false};
};

/// One section's declared keys bound to the fields of a plain struct T: read()
/// validates a YAML map against the declarations, in order, and stores each value into
/// T; doc() lists them with the defaults of a value-initialised T. Accessors are member
/// pointers (&T::field) or callables T& -> field&.
template <class T>
class StructSchema {
 public:
  /// Reads the node of one key into `target`; `path` is the key's path (for messages).
  using Reader = std::function<void(const YAML::Node& node, const std::string& path,
                                    const std::filesystem::path& file, T& target)>;

  StructSchema(std::string path, std::string doc) : path_(std::move(path)), doc_(std::move(doc)) {}

  /// A finite number within `bound`.
  template <class Access>
  StructSchema& number(std::string key, Access access, Bound bound, std::string unit,
                       std::string doc, bool required = false) {
    KeyDoc d{std::move(key),    "number",      std::move(unit), default_text(access, required),
             bound_text(bound), std::move(doc)};
    return add(std::move(d), required,
               [access, bound](const YAML::Node& node, const std::string& path,
                               const std::filesystem::path& file, T& target) {
                 std::invoke(access, target) = read_bounded_number(file, node, path, bound);
               });
  }
  /// A finite number within `bound`, unset (std::optional) when absent.
  template <class Access>
  StructSchema& optional_number(std::string key, Access access, Bound bound, std::string unit,
                                std::string doc) {
    KeyDoc d{std::move(key), "number", std::move(unit), "none", bound_text(bound), std::move(doc)};
    return add(std::move(d), false,
               [access, bound](const YAML::Node& node, const std::string& path,
                               const std::filesystem::path& file, T& target) {
                 std::invoke(access, target) = read_bounded_number(file, node, path, bound);
               });
  }
  /// An integer in [min, max].
  template <class Access>
  StructSchema& integer(std::string key, Access access, long long min, long long max,
                        std::string unit, std::string doc) {
    // Appended rather than "[" + ...: GCC 12 warns falsely (-Wrestrict) on that form
    // when it inlines it in some translation units.
    std::string bounds = "[";
    bounds += std::to_string(min) + ", " + std::to_string(max) + "]";
    KeyDoc d{std::move(key),    "integer",     std::move(unit), default_text(access, false),
             std::move(bounds), std::move(doc)};
    return add(std::move(d), false,
               [access, min, max](const YAML::Node& node, const std::string& path,
                                  const std::filesystem::path& file, T& target) {
                 const long long v = as_integer(file, node, path);
                 if (v < min || v > max) {
                   throw_at(
                       file, node, path,
                       "must be in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
                 }
                 std::invoke(access, target) = static_cast<int>(v);
               });
  }
  /// true or false.
  template <class Access>
  StructSchema& boolean(std::string key, Access access, std::string doc) {
    KeyDoc d{std::move(key), "boolean", "", default_text(access, false), "", std::move(doc)};
    return add(
        std::move(d), false,
        [access](const YAML::Node& node, const std::string& path, const std::filesystem::path& file,
                 T& target) { std::invoke(access, target) = as_bool(file, node, path); });
  }
  /// One of `names`, stored as the enumerator of the same index.
  /// `default_text` replaces the value-initialised default where it depends on others.
  template <class Access>
  StructSchema& choice(std::string key, Access access, std::vector<std::string> names,
                       std::string doc, std::optional<std::string> default_text = std::nullopt) {
    T defaults{};
    const auto index = static_cast<std::size_t>(std::invoke(access, defaults));
    KeyDoc d{std::move(key),
             "choice",
             "",
             default_text ? *default_text : (index < names.size() ? names[index] : "none"),
             "one of " + join(names),
             std::move(doc)};
    return add(std::move(d), false,
               [access, names](const YAML::Node& node, const std::string& path,
                               const std::filesystem::path& file, T& target) {
                 using Enum = std::remove_reference_t<decltype(std::invoke(access, target))>;
                 std::invoke(access, target) =
                     static_cast<Enum>(as_choice(file, node, path, names));
               });
  }
  /// A list of exactly N finite numbers.
  template <std::size_t N, class Access>
  StructSchema& numbers(std::string key, Access access, std::string unit, std::string doc,
                        bool required = false) {
    T defaults{};
    const std::array<double, N> values = std::invoke(access, defaults);
    KeyDoc d{std::move(key),
             "list of " + std::to_string(N) + " numbers",
             std::move(unit),
             required ? "required" : list_text(values.data(), N),
             "",
             std::move(doc)};
    d.list_size = N;
    return add(std::move(d), required,
               [access](const YAML::Node& node, const std::string& path,
                        const std::filesystem::path& file, T& target) {
                 const std::vector<double> v = as_number_list(file, node, path, N);
                 std::copy(v.begin(), v.end(), std::invoke(access, target).begin());
               });
  }
  /// [x, y, theta]: a pose in the ground plane.
  template <class Access>
  StructSchema& pose(std::string key, Access access, std::string doc, bool required = false) {
    T defaults{};
    const Pose2 p = std::invoke(access, defaults);
    const double values[3] = {p.x, p.y, p.theta};
    KeyDoc d{std::move(key),
             "[x, y, theta]",
             "m, m, rad",
             required ? "required" : list_text(values, 3),
             "",
             std::move(doc)};
    d.list_size = 3;
    return add(std::move(d), required,
               [access](const YAML::Node& node, const std::string& path,
                        const std::filesystem::path& file, T& target) {
                 const std::vector<double> v = as_number_list(file, node, path, 3);
                 std::invoke(access, target) = Pose2{v[0], v[1], v[2]};
               });
  }
  /// A nested section, read by its own schema into the field `access` names.
  template <class Access, class Section>
  StructSchema& section(KeyDoc key, Access access, const StructSchema<Section>& (*schema)(),
                        bool required = false) {
    return custom(
        std::move(key),
        [access, schema](const YAML::Node& node, const std::string&,
                         const std::filesystem::path& file,
                         T& target) { schema().read(node, file, std::invoke(access, target)); },
        required);
  }
  /// Anything else (a nested section, a registry lookup): documented by `key`, read by
  /// `reader`.
  StructSchema& custom(KeyDoc key, Reader reader, bool required = false) {
    if (required) key.default_text = "required";
    return add(std::move(key), required, std::move(reader));
  }

  /// Reads the map `node` at `path` (this section's path unless given) into `target`.
  void read(const YAML::Node& node, const std::filesystem::path& file, T& target) const {
    read(node, path_, file, target);
  }
  void read(const YAML::Node& node, const std::string& path, const std::filesystem::path& file,
            T& target) const {
    YamlMap map(node, path, file);
    // Every key problem of the map (and the first problem of a value) in one pass: a first
    // scenario took six runs when errors came one at a time. Later values may depend on
    // one that failed, so only the first value problem is kept.
    ErrorCollector errors;
    for (const Field& field : fields_) {
      const std::string key_path = map.path_of(field.doc.name);
      try {
        if (field.required) {
          field.read(map.required(field.doc.name), key_path, file, target);
        } else if (const std::optional<YAML::Node> value = map.optional(field.doc.name)) {
          field.read(*value, key_path, file, target);
        }
      } catch (const InputError& e) {
        errors.add(e);
      }
    }
    try {
      map.finish();
    } catch (const InputError& e) {
      errors.add(e);
    }
    errors.throw_if_any();
  }

  const std::string& path() const { return path_; }
  SectionDoc doc() const {
    SectionDoc d{path_, "", doc_, {}};
    for (const Field& field : fields_) d.keys.push_back(field.doc);
    return d;
  }

 private:
  struct Field {
    KeyDoc doc;
    bool required;
    Reader read;
  };

  StructSchema& add(KeyDoc doc, bool required, Reader reader) {
    fields_.push_back({std::move(doc), required, std::move(reader)});
    return *this;
  }

  template <class Access>
  static std::string default_text(Access access, bool required) {
    if (required) return "required";
    T defaults{};
    return value_text(std::invoke(access, defaults));
  }
  static std::string value_text(double v) { return readable_text(v); }
  static std::string value_text(int v) { return std::to_string(v); }
  static std::string value_text(bool v) { return v ? "true" : "false"; }
  static std::string list_text(const double* values, std::size_t n) {
    std::string text = "[";
    for (std::size_t i = 0; i < n; ++i) text += (i ? ", " : "") + readable_text(values[i]);
    return text + "]";
  }
  static std::string join(const std::vector<std::string>& words) {
    std::string out;
    for (const auto& w : words) out += (out.empty() ? "" : ", ") + w;
    return out;
  }

  std::string path_;
  std::string doc_;
  std::vector<Field> fields_;
};

}  // namespace wmr
