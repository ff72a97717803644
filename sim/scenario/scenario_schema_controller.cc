// The controller's sections: the tracking law (a registered one, or a plugin library's,
// which is opened here), its limits, and the communication link to the drivers.

#include <cmath>
#include <exception>
#include <optional>
#include <string_view>

#include "sim/io/input_error.h"
#include "sim/io/number_text.h"
#include "sim/scenario/controller_registry.h"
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

/// `library` and `parameters` of a plugin law: the library is opened and one law built
/// from the parameters, so that a plugin that cannot run them is bad input here.
/// `map` is the controller map; finish() has already rejected unknown keys.
void load_plugin(const YamlMap& map, const YAML::Node& library_node,
                 const std::optional<YAML::Node>& parameters_node, PluginControllerConfig& plugin) {
  const std::filesystem::path& file = map.file();
  const std::string library_path = map.path_of("library");
  std::error_code ec;
  if (!std::filesystem::exists(plugin.library, ec)) {
    throw_at(file, library_node, library_path, "no such file: " + plugin.library.string());
  }
  if (!std::filesystem::is_regular_file(plugin.library, ec)) {
    throw_at(file, library_node, library_path, "not a regular file: " + plugin.library.string());
  }
  try {
    plugin.loaded = ControllerPluginLibrary::open(plugin.library);
  } catch (const PluginLoadError& e) {
    throw_at(file, library_node, library_path, e.what());
  }
  std::optional<std::string> rejected;
  try {
    plugin.law_name = std::string(plugin.loaded->make(plugin.parameters)->name());
  } catch (const std::exception& e) {
    // Copied while the library, which may own the exception's type, is still loaded.
    rejected = e.what();
  }
  if (rejected) {
    const YAML::Node& at = parameters_node ? *parameters_node : map.node();
    InputLocation where{file,
                        0,
                        0,
                        map.path_of("parameters"),
                        "rejected by " + plugin.library.filename().string() + ": " + *rejected,
                        parameters_node ? flow_text(*parameters_node) : "none"};
    if (!at.Mark().is_null()) {
      where.line = at.Mark().line + 1;
      where.column = at.Mark().column + 1;
    }
    throw InputError(where);
  }
  if (!is_plain_name(plugin.law_name)) {
    throw_at(file, library_node, library_path,
             "its law's name() must be a non-empty name without '/' (it returned \"" +
                 plugin.law_name + "\")");
  }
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
  const std::size_t type = as_choice(file, map.required("type"), map.path_of("type"), types);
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
  std::optional<YAML::Node> library_node, parameters_node;
  if (c.type == kPluginControllerType) {
    PluginControllerConfig& plugin = c.plugin.emplace();
    library_node = map.required("library");
    plugin.library = file.parent_path() / as_string(file, *library_node, map.path_of("library"));
    if ((parameters_node = map.optional("parameters"))) {
      YamlMap parameters(*parameters_node, map.path_of("parameters"), file);
      for (const auto& entry : *parameters_node) {
        const std::string name = entry.first.Scalar();
        const std::string key_path = parameters.path_of(name);
        if (name.empty()) throw_at(file, entry.first, key_path, "expected a parameter name");
        plugin.parameters.set(name, as_finite_number(file, *parameters.optional(name), key_path));
      }
      parameters.finish();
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
  if (c.plugin) load_plugin(map, *library_node, parameters_node, *c.plugin);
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
  return {"controller",
          "",
          "the tracking law: `type` picks a registered law, whose gains follow, or a plugin "
          "library's law (tools/examples/README.md)",
          {KeyDoc{"type", "choice", "", "required", "one of " + joined(types),
                  "a registered law, or plugin"},
           KeyDoc{"period", "number", "s", "required", "a positive multiple of physics.dt",
                  "control period h (paper: 0.1)"},
           section_key("gains", "controller.gains",
                       "a registered law's gains (below, per law); each one left out takes its "
                       "default",
                       "map", "the law's defaults"),
           KeyDoc{"library", "string", "", "required for plugin", "",
                  "type plugin: the shared library built with WMRSIM_CONTROLLER_PLUGIN, "
                  "relative to the scenario file"},
           section_key("parameters", "controller.parameters",
                       "type plugin: the numbers its constructor reads", "map", "none"),
           section_key("limits", "controller.limits", "command limits")}};
}

SectionDoc controller_parameters_section_doc() {
  SectionDoc doc{"controller.parameters",
                 kPluginControllerType,
                 "any names, each a finite number, handed to the plugin's constructor as "
                 "wmr::PluginParameters in the order written; a missing or unsuitable one is "
                 "the plugin's to refuse (by throwing), which fails the load",
                 {KeyDoc{"NAME", "number", "", "none", "finite",
                         "what the plugin reads with p.number(\"NAME\") or "
                         "p.number(\"NAME\", default); sweepable as controller.parameters.NAME"}}};
  doc.any_key = true;
  return doc;
}

}  // namespace wmr
