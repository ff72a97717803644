#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace wmr {

/// Named numbers handed to a controller or reference path when it is built: a
/// scenario's `controller.gains` or its `trajectory` keys, validated against the
/// declared parameters (sim/scenario/schema.h) and kept in declaration order, or a
/// plugin's `parameters`.
class ParameterValues {
 public:
  /// Sets `name` (replacing an earlier value).
  void set(std::string_view name, double value);
  bool has(std::string_view name) const;
  /// The value of `name`. Throws std::out_of_range naming it when it was never set.
  double number(std::string_view name) const;
  /// The value of `name`, or `fallback` when it was never set.
  double number(std::string_view name, double fallback) const;
  const std::vector<std::pair<std::string, double>>& entries() const { return entries_; }

 private:
  std::vector<std::pair<std::string, double>> entries_;
};

}  // namespace wmr
