#pragma once

// The names messages list, taken from the registries that hold them, so that a test's
// expected message does not change when a law, path or metric is added.
#include <string>
#include <vector>

#include "sim/run/metrics.h"
#include "sim/scenario/controller_registry.h"
#include "sim/scenario/scenario.h"
#include "sim/scenario/trajectory_registry.h"

namespace wmr::testing {

/// "a, b, c".
inline std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

/// What controller.type may be: every registered law, then "plugin" and "python".
inline std::string controller_types() {
  std::vector<std::string> names = controller_registry().names();
  names.push_back(kPluginControllerType);
  names.push_back(kPythonControllerType);
  return joined(names);
}

/// What `compare --controllers` may name for a scenario with a plugin law: "plugin", then
/// every registered law.
inline std::string controller_types_plugin_first() {
  std::vector<std::string> names{kPluginControllerType};
  for (const std::string& name : controller_registry().names()) names.push_back(name);
  return joined(names);
}

/// What trajectory.type may be.
inline std::string trajectory_types() { return joined(trajectory_registry().names()); }

/// Every metric, in summary.json's order.
inline std::string metric_list() { return joined(metric_names()); }

/// `text` with each {controller_types}, {trajectory_types} and {metrics} replaced by its
/// list (the bad-input corpus's expected messages use them).
inline std::string with_registered_names(std::string text) {
  const std::pair<std::string, std::string> lists[] = {{"{controller_types}", controller_types()},
                                                       {"{trajectory_types}", trajectory_types()},
                                                       {"{metrics}", metric_list()}};
  for (const auto& [placeholder, list] : lists) {
    for (std::size_t at = text.find(placeholder); at != std::string::npos;
         at = text.find(placeholder, at + list.size())) {
      text.replace(at, placeholder.size(), list);
    }
  }
  return text;
}

}  // namespace wmr::testing
