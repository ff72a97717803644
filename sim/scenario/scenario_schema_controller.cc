// The controller's sections: the tracking law (a registered one, a plugin library's or a
// Python class's, which are loaded here), its limits, and the communication link to the
// drivers.

#include <cmath>
#include <exception>
#include <optional>
#include <string_view>

#include "sim/io/input_error.h"
#include "sim/io/number_text.h"
#include "sim/scenario/controller_plugin_library.h"
#include "sim/scenario/controller_registry.h"
#include "sim/scenario/python_law_bridge.h"
#include "sim/scenario/scenario_schema.h"
#include "sim/scenario/scenario_schema_keys.h"

namespace wmr {

using scenario_schema_detail::joined;
using scenario_schema_detail::section_key;

namespace {

/// A map as written, on one line: how a plugin's parameters are shown after "got".
std::string flow_text(const YAML::Node& node) {
  YAML::Emitter out;
  out.SetMapFormat(YAML::Flow);
  out.SetSeqFormat(YAML::Flow);
  out << node;
  return out.c_str();
}

/// True for a name outputs can use as a folder: not empty, no slash, not . or ..
bool is_plain_name(std::string_view name) {
  return !name.empty() && name != "." && name != ".." &&
         name.find_first_of("/\\") == std::string_view::npos;
}

/// Throws the bad input of a law whose constructor refused `parameters` (`who` refused
/// them, saying `why`), placed at controller.parameters, or at the controller map when
/// the scenario gives none.
[[noreturn]] void throw_rejected_parameters(const YamlMap& map,
                                            const std::optional<YAML::Node>& parameters_node,
                                            const std::string& who, const std::string& why) {
  const YAML::Node& at = parameters_node ? *parameters_node : map.node();
  InputLocation where{map.file(),
                      0,
                      0,
                      map.path_of("parameters"),
                      "rejected by " + who + ": " + why,
                      parameters_node ? flow_text(*parameters_node) : "none"};
  if (!at.Mark().is_null()) {
    where.line = at.Mark().line + 1;
    where.column = at.Mark().column + 1;
  }
  throw InputError(where);
}

/// The file a plugin's `library` or a Python law's `module` names must exist as a file.
void require_regular_file(const YamlMap& map, const YAML::Node& node, const std::string& key,
                          const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw_at(map.file(), node, map.path_of(key), "no such file: " + path.string());
  }
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw_at(map.file(), node, map.path_of(key), "not a regular file: " + path.string());
  }
}

/// The nodes of a plugin's or Python law's keys, for placing its problems.
struct ExternalLawNodes {
  YAML::Node type, file, class_name;  // file: `library` or `module`; class_name: Python's
  std::optional<YAML::Node> parameters;
};

/// `library` and `parameters` of a plugin law: the library is opened and one law built
/// from the parameters, so that a plugin that cannot run them is bad input here.
/// `map` is the controller map; finish() has already rejected unknown keys.
void load_plugin(const YamlMap& map, const ExternalLawNodes& nodes,
                 PluginControllerConfig& plugin) {
  const std::filesystem::path& file = map.file();
  const YAML::Node& library_node = nodes.file;
  const std::string library_path = map.path_of("library");
  require_regular_file(map, library_node, "library", plugin.file);
  std::shared_ptr<const ControllerPluginLibrary> library;
  try {
    library = ControllerPluginLibrary::open(plugin.file);
  } catch (const PluginLoadError& e) {
    throw_at(file, library_node, library_path, e.what());
  }
  plugin.loaded = library;
  std::optional<std::string> rejected;
  try {
    plugin.law_name = std::string(plugin.loaded->make(plugin.parameters)->name());
  } catch (const std::exception& e) {
    // Copied while the library, which may own the exception's type, is still loaded.
    rejected = e.what();
  }
  if (rejected) {
    throw_rejected_parameters(map, nodes.parameters, plugin.file.filename().string(), *rejected);
  }
  if (!is_plain_name(plugin.law_name)) {
    throw_at(file, library_node, library_path,
             "its law's name() must be a non-empty name without '/' (it returned \"" +
                 plugin.law_name + "\")");
  }
}

/// `module`, `class` and `parameters` of a Python law: the bridge imports the module and
/// builds one object from the parameters, so that a law that cannot run is bad input
/// here, at the key its problem belongs to.
void load_python(const YamlMap& map, const ExternalLawNodes& nodes, PluginControllerConfig& law) {
  const std::filesystem::path& file = map.file();
  require_regular_file(map, nodes.file, "module", law.file);
  const PythonLawBridge* bridge = nullptr;
  try {
    bridge = &python_law_bridge();
  } catch (const PythonBridgeUnavailable& e) {
    throw_at(file, nodes.type, map.path_of("type"), e.what());
  }
  PythonLawLoad load = bridge->load(law.file, law.class_name, law.parameters);
  if (load.problem) {
    const std::string& message = load.problem->message;
    switch (load.problem->key) {
      case PythonLawKey::kModule:
        throw_at(file, nodes.file, map.path_of("module"), message);
      case PythonLawKey::kClass:
        throw_at(file, nodes.class_name, map.path_of("class"), message);
      case PythonLawKey::kParameters:
        throw_rejected_parameters(map, nodes.parameters, law.class_name + "()", message);
    }
  }
  law.loaded = std::move(load.factory);
  law.law_name = std::move(load.law_name);
}

/// `controller.parameters` of a plugin or Python law: any names, each a finite number.
void read_law_parameters(const YamlMap& map, const YAML::Node& node, ParameterValues& values) {
  const std::filesystem::path& file = map.file();
  YamlMap parameters(node, map.path_of("parameters"), file);
  for (const auto& entry : node) {
    const std::string name = entry.first.Scalar();
    const std::string key_path = parameters.path_of(name);
    if (name.empty()) throw_at(file, entry.first, key_path, "expected a parameter name");
    values.set(name, as_finite_number(file, *parameters.optional(name), key_path));
  }
  parameters.finish();
}

}  // namespace

namespace scenario_schema_detail {

void read_controller(const YAML::Node& node, const std::string& path,
                     const std::filesystem::path& file, Scenario& scenario) {
  YamlMap map(node, path, file);
  ControllerConfig& c = scenario.controller;
  const ControllerRegistry& registry = controller_registry();
  std::vector<std::string> types = registry.names();
  types.push_back(kPluginControllerType);
  types.push_back(kPythonControllerType);
  const YAML::Node type_node = map.required("type");
  const std::size_t type = as_choice(file, type_node, map.path_of("type"), types);
  c.type = types[type];
  const YAML::Node period_node = map.required("period");
  c.period = as_finite_number(file, period_node, map.path_of("period"));
  const double dt = scenario.physics.dt;
  const double ratio = c.period / dt;
  const double steps = std::round(ratio);
  if (!(c.period > 0.0) || steps < 1.0 || std::abs(ratio - steps) > 1e-6 * ratio) {
    throw_at(file, period_node, map.path_of("period"),
             "must be a positive multiple of physics.dt = " + readable_text(dt));
  }
  c.gains = ParameterValues{};
  c.plugin.reset();
  const bool is_plugin = c.type == kPluginControllerType;
  const bool is_python = c.type == kPythonControllerType;
  ExternalLawNodes law_nodes{type_node, {}, {}, {}};
  if (is_plugin || is_python) {
    PluginControllerConfig& law = c.plugin.emplace();
    const char* file_key = is_plugin ? "library" : "module";
    law_nodes.file = map.required(file_key);
    law.file = file.parent_path() / as_string(file, law_nodes.file, map.path_of(file_key));
    if (is_python) {
      law_nodes.class_name = map.required("class");
      law.class_name = as_string(file, law_nodes.class_name, map.path_of("class"));
    }
    if ((law_nodes.parameters = map.optional("parameters"))) {
      read_law_parameters(map, *law_nodes.parameters, law.parameters);
    }
  } else {
    // Every gain left out (or the whole map) takes the law's default: a first scenario
    // needs only `type` and `period`.
    const std::optional<YAML::Node> gains_node = map.optional("gains");
    YamlMap gains(gains_node ? *gains_node : YAML::Node(YAML::NodeType::Map), map.path_of("gains"),
                  file);
    PathParameters values;  // a law declares numbers only: its gains are the numbers read
    read_parameters(gains, gains_with_defaults(registry.entries()[type]), values);
    c.gains = values;
    gains.finish();
  }
  if (auto limits = map.optional("limits")) controller_limits_schema().read(*limits, file, c);
  map.finish();
  if (is_plugin) load_plugin(map, law_nodes, *c.plugin);
  if (is_python) load_python(map, law_nodes, *c.plugin);
}

/// `communication`: its delay a whole number of physics steps, and some commands arriving.
void read_communication(const YAML::Node& node, const std::string& path,
                        const std::filesystem::path& file, Scenario& s) {
  communication_schema().read(node, file, s.communication);
  const double ratio = s.communication.delay / s.physics.dt;
  if (std::abs(ratio - std::round(ratio)) > 1e-6 * std::max(1.0, ratio)) {
    throw_at(file, node["delay"], path + ".delay",
             "must be a multiple of physics.dt = " + readable_text(s.physics.dt));
  }
  if (!(s.communication.drop_probability < 1.0)) {
    throw_at(file, node["drop_probability"], path + ".drop_probability",
             "must be < 1 (a link that loses every command)");
  }
}

}  // namespace scenario_schema_detail

const StructSchema<ControllerConfig>& controller_limits_schema() {
  static const auto schema =
      StructSchema<ControllerConfig>("controller.limits",
                                     "limits on the command sent to the wheels")
          .number(
              "v", [](ControllerConfig& c) -> double& { return c.limits.v_max; }, Bound::kPositive,
              "m/s", "limit on |v| (paper section 3: 1.5)")
          .number(
              "w", [](ControllerConfig& c) -> double& { return c.limits.w_max; }, Bound::kPositive,
              "rad/s", "limit on |w| (paper section 3: 1.5)")
          .optional_number("wheel", &ControllerConfig::wheel_speed_limit, Bound::kPositive, "rad/s",
                           "limit on each wheel's speed set-point, scaling both to keep the "
                           "curvature")
          .number(
              "v_acceleration",
              [](ControllerConfig& c) -> double& { return c.rate_limits.v_acceleration; },
              Bound::kPositive, "m/s^2", "limit on the change of v per period / period")
          .number(
              "w_acceleration",
              [](ControllerConfig& c) -> double& { return c.rate_limits.w_acceleration; },
              Bound::kPositive, "rad/s^2", "limit on the change of w per period / period")
          .number(
              "v_jerk", [](ControllerConfig& c) -> double& { return c.rate_limits.v_jerk; },
              Bound::kPositive, "m/s^3", "limit on the change of v's acceleration per period")
          .number(
              "w_jerk", [](ControllerConfig& c) -> double& { return c.rate_limits.w_jerk; },
              Bound::kPositive, "rad/s^3", "limit on the change of w's acceleration per period");
  return schema;
}

const StructSchema<CommunicationConfig>& communication_schema() {
  using C = CommunicationConfig;
  static const auto schema =
      StructSchema<C>(
          "communication",
          "the link from the controller to the wheel drivers (sim/run/command_channel.h)")
          .number("delay", &C::delay, Bound::kNonNegative, "s",
                  "transport delay of every command, a multiple of physics.dt")
          .number("drop_probability", &C::drop_probability, Bound::kProbability, "-",
                  "chance that a command is lost (seeded; the drivers hold the last one), < 1");
  return schema;
}

SectionDoc controller_section_doc() {
  std::vector<std::string> types = controller_registry().names();
  types.push_back(kPluginControllerType);
  types.push_back(kPythonControllerType);
  return {"controller",
          "",
          "the tracking law: `type` picks a registered law, whose gains follow, a plugin "
          "library's law (tools/examples/README.md) or a Python class (tools/python/README.md)",
          {KeyDoc{"type", "choice", "", "required", "one of " + joined(types),
                  "a registered law, plugin or python"},
           KeyDoc{"period", "number", "s", "required", "a positive multiple of physics.dt",
                  "control period h (paper: 0.1)"},
           section_key("gains", "controller.gains",
                       "a registered law's gains (below, per law); each one left out takes its "
                       "default",
                       "map", "the law's defaults"),
           KeyDoc{"library", "string", "", "required for plugin", "",
                  "type plugin: the shared library built with WMRSIM_CONTROLLER_PLUGIN, "
                  "relative to the scenario file"},
           KeyDoc{"module", "string", "", "required for python", "",
                  "type python: the .py file defining the class, relative to the scenario "
                  "file"},
           KeyDoc{"class", "string", "", "required for python", "",
                  "type python: the class in `module`, whose objects have update(reference, "
                  "pose) -> (v, w)"},
           section_key("parameters", "controller.parameters",
                       "type plugin or python: the numbers its constructor reads", "map", "none"),
           section_key("limits", "controller.limits", "command limits")}};
}

SectionDoc controller_parameters_section_doc() {
  SectionDoc doc{"controller.parameters",
                 std::string(kPluginControllerType) + "|" + kPythonControllerType,
                 "any names, each a finite number, handed to the plugin's constructor as "
                 "wmr::PluginParameters, or to the Python class as keyword arguments (floats), "
                 "in the order written; a missing or unsuitable one is the law's to refuse (by "
                 "throwing or raising), which fails the load",
                 {KeyDoc{"NAME", "number", "", "none", "finite",
                         "what the plugin reads with p.number(\"NAME\") or "
                         "p.number(\"NAME\", default), or the class's keyword argument NAME; "
                         "sweepable as controller.parameters.NAME"}}};
  doc.any_key = true;
  return doc;
}

}  // namespace wmr
