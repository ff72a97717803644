#pragma once

// Header-only and installed for plugins (controller/plugin/wmrsim/controller_plugin.h),
// so that a plugin links no wmrsim library: its layout and these inline members are part
// of the controller plugin ABI (WMRSIM_CONTROLLER_PLUGIN_ABI_VERSION).
#include <algorithm>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace wmr {

/// Named numbers handed to a controller or reference path when it is built: a
/// scenario's `controller.gains` or its `trajectory` keys, validated against the
/// declared parameters (sim/scenario/schema.h) and kept in declaration order, or a
/// plugin's `controller.parameters`, in the order the scenario lists them.
class ParameterValues {
 public:
  /// Sets `name` (replacing an earlier value).
  void set(std::string_view name, double value) {
    for (auto& [key, v] : entries_) {
      if (key == name) {
        v = value;
        return;
      }
    }
    entries_.emplace_back(std::string(name), value);
  }
  bool has(std::string_view name) const {
    return std::any_of(entries_.begin(), entries_.end(),
                       [&](const auto& entry) { return entry.first == name; });
  }
  /// The value of `name`. Throws std::out_of_range("parameter NAME is not set") when it
  /// was never set.
  double number(std::string_view name) const {
    for (const auto& [key, value] : entries_) {
      if (key == name) return value;
    }
    throw std::out_of_range("parameter " + std::string(name) + " is not set");
  }
  /// The value of `name`, or `fallback` when it was never set.
  double number(std::string_view name, double fallback) const {
    return has(name) ? number(name) : fallback;
  }
  const std::vector<std::pair<std::string, double>>& entries() const { return entries_; }

 private:
  std::vector<std::pair<std::string, double>> entries_;
};

}  // namespace wmr
