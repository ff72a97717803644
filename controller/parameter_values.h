#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "controller/sample_table.h"

namespace wmr {

/// Named values handed to a controller or reference path when it is built: a
/// scenario's `controller.gains` or its `trajectory` keys, validated against the
/// declared parameters (sim/scenario/schema.h) and kept in declaration order, or a
/// plugin's `parameters`. Numbers are what every law takes; a path may also take a
/// list of points or a table of samples read from a file (the file is read once, at
/// load, and its table shared by every copy of these values).
class ParameterValues {
 public:
  /// Sets the number `name` (replacing an earlier value).
  void set(std::string_view name, double value);
  /// Whether the number `name` was set.
  bool has(std::string_view name) const;
  /// The number `name`. Throws std::out_of_range naming it when it was never set.
  double number(std::string_view name) const;
  /// The number `name`, or `fallback` when it was never set.
  double number(std::string_view name, double fallback) const;
  /// The numbers, in the order they were first set.
  const std::vector<std::pair<std::string, double>>& entries() const { return entries_; }

  /// Sets the list of points `name` [m] (replacing an earlier one).
  void set_points(std::string_view name, std::vector<Eigen::Vector2d> points);
  /// The points `name`. Throws std::out_of_range naming it when they were never set.
  const std::vector<Eigen::Vector2d>& points(std::string_view name) const;

  /// Sets the table of samples `name` (replacing an earlier one). REQUIRES: table.
  void set_samples(std::string_view name, std::shared_ptr<const SampleTable> table);
  /// The samples `name`. Throws std::out_of_range naming it when they were never set.
  const SampleTable& samples(std::string_view name) const;
  /// The tables of samples, in the order they were first set.
  const std::vector<std::pair<std::string, std::shared_ptr<const SampleTable>>>& sample_entries()
      const {
    return samples_;
  }

 private:
  std::vector<std::pair<std::string, double>> entries_;
  std::vector<std::pair<std::string, std::vector<Eigen::Vector2d>>> points_;
  std::vector<std::pair<std::string, std::shared_ptr<const SampleTable>>> samples_;
};

}  // namespace wmr
