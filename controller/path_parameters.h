#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "controller/parameter_values.h"
#include "controller/sample_table.h"

namespace wmr {

/// What a reference path is built from: its declared numbers (ParameterValues) and
/// what a path may take besides them, a list of points or a table of samples read from
/// a file (read once, at load, and shared by every copy of these values). Kept apart
/// from ParameterValues, whose layout is part of the controller plugin ABI.
class PathParameters : public ParameterValues {
 public:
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
  std::vector<std::pair<std::string, std::vector<Eigen::Vector2d>>> points_;
  std::vector<std::pair<std::string, std::shared_ptr<const SampleTable>>> samples_;
};

}  // namespace wmr
