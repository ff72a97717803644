#include "sim/scenario/schema.h"

#include <algorithm>
#include <charconv>
#include <optional>
#include <set>

#include "sim/run/metrics.h"
#include "sim/scenario/controller_registry.h"
#include "sim/scenario/scenario_schema.h"
#include "sim/scenario/trajectory_registry.h"

namespace wmr {
namespace {

bool is_index(const std::string& component) {
  return !component.empty() && component.find_first_not_of("0123456789") == std::string::npos;
}

/// An index below `size`, however many digits it is written with.
bool is_index_below(const std::string& component, std::size_t size) {
  std::size_t value = 0;
  const auto [end, error] =
      std::from_chars(component.data(), component.data() + component.size(), value);
  return is_index(component) && error == std::errc() && value < size;
}

std::string expected_one_of(const std::string& what, const std::set<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return "unknown " + what + ", expected one of " + out;
}

}  // namespace

std::vector<SectionDoc> scenario_schema() {
  std::vector<SectionDoc> sections{scenario_root_schema().doc(),  physics_schema().doc(),
                                   friction_patch_schema().doc(), motors_schema().doc(),
                                   payload_schema().doc(),        trajectory_section_doc()};
  for (const TrajectoryEntry& t : trajectory_registry().entries()) {
    SectionDoc s{"trajectory", t.name, t.doc, {}};
    for (const ParameterSchema& p : t.parameters) s.keys.push_back(parameter_doc(p));
    sections.push_back(s);
  }
  sections.push_back(controller_section_doc());
  for (const ControllerEntry& c : controller_registry().entries()) {
    SectionDoc s{"controller.gains", c.name, c.doc, {}};
    for (const ParameterSchema& p : gains_with_defaults(c)) s.keys.push_back(parameter_doc(p));
    sections.push_back(s);
  }
  sections.push_back(controller_parameters_section_doc());
  for (const SectionDoc& s :
       {controller_limits_schema().doc(), encoders_schema().doc(), log_schema().doc(),
        render_schema().doc(), metrics_schema().doc(), expect_section_doc(),
        drive_joints_schema().doc(), robot_args_section_doc(), communication_schema().doc(),
        uncertainty_schema().doc(), terrain_schema().doc(), obstacle_schema().doc(),
        disturbance_schema().doc()}) {
    sections.push_back(s);
  }
  return sections;
}

namespace {

/// scenario_schema(), built once per thread and again only after a controller or trajectory
/// type registers: a sweep checks every key path it sets against it, and building it
/// allocates some thousand strings.
const std::vector<SectionDoc>& current_scenario_schema() {
  struct Built {
    std::size_t trajectories{0};
    std::size_t controllers{0};
    std::vector<SectionDoc> sections;
  };
  thread_local std::optional<Built> built;
  const std::size_t trajectories = trajectory_registry().entries().size();
  const std::size_t controllers = controller_registry().entries().size();
  if (!built || built->trajectories != trajectories || built->controllers != controllers) {
    built = Built{trajectories, controllers, scenario_schema()};
  }
  return built->sections;
}

}  // namespace

std::optional<KeyPathProblem> scenario_key_problem(const std::vector<std::string>& components) {
  const std::vector<SectionDoc>& sections = current_scenario_schema();
  // The keys of a section path, over every variant of it.
  const auto keys_of = [&](const std::string& path) {
    std::vector<const KeyDoc*> keys;
    for (const SectionDoc& s : sections) {
      if (s.path != path) continue;
      for (const KeyDoc& k : s.keys) keys.push_back(&k);
    }
    return keys;
  };
  std::string section;  // the section the next component is a key of
  for (std::size_t i = 0; i < components.size(); ++i) {
    const std::string& part = components[i];
    const bool last = i + 1 == components.size();
    if (section == "expect") {
      // expect.METRIC[.max|.min]
      const auto& names = metric_names();
      if (std::find(names.begin(), names.end(), part) == names.end()) {
        return KeyPathProblem{
            expected_one_of("metric", std::set<std::string>(names.begin(), names.end())), part};
      }
      section = "expect.metric";
      continue;
    }
    const auto open = std::find_if(sections.begin(), sections.end(), [&](const SectionDoc& s) {
      return s.path == section && s.any_key && !s.keys.empty();
    });
    if (open != sections.end()) {
      // Any name (a plugin's parameter), each a number.
      if (last) return std::nullopt;
      return KeyPathProblem{part + " is a " + open->keys.front().type + ", not a map",
                            components[i + 1]};
    }
    const std::vector<const KeyDoc*> keys =
        keys_of(section == "expect.metric" ? "expect" : section);
    const auto found =
        std::find_if(keys.begin(), keys.end(), [&](const KeyDoc* k) { return k->name == part; });
    if (found == keys.end()) {
      std::set<std::string> names;
      for (const KeyDoc* k : keys) names.insert(k->name);
      return KeyPathProblem{expected_one_of("key", names), part};
    }
    const KeyDoc& key = **found;
    if (last) return std::nullopt;
    const std::string& next = components[i + 1];
    if (key.list_size > 0) {
      // One entry of a list of numbers, and nothing below it.
      if (!is_index_below(next, key.list_size)) {
        return KeyPathProblem{
            "expected an index below " + std::to_string(key.list_size) + " into " + key.name, next};
      }
      if (i + 2 < components.size()) {
        return KeyPathProblem{key.name + "[" + next + "] is a number, not a map",
                              components[i + 2]};
      }
      return std::nullopt;
    }
    if (key.section.empty()) {
      return KeyPathProblem{key.name + " is a " + key.type + ", not a map", next};
    }
    section = key.section;
    if (key.type == "list of maps") {
      if (!is_index(next)) return KeyPathProblem{"expected an index into " + key.name, next};
      ++i;  // the index; the section of the list's entries follows
      if (i + 1 == components.size()) return std::nullopt;
    }
  }
  return std::nullopt;
}

}  // namespace wmr
