#include "controller/path_parameters.h"

#include <stdexcept>

namespace wmr {
namespace {

/// Sets `name` in a list of named values, replacing an earlier value.
template <class Value>
void set_named(std::vector<std::pair<std::string, Value>>& entries, std::string_view name,
               Value value) {
  for (auto& [key, v] : entries) {
    if (key == name) {
      v = std::move(value);
      return;
    }
  }
  entries.emplace_back(std::string(name), std::move(value));
}

template <class Value>
const Value& find_named(const std::vector<std::pair<std::string, Value>>& entries,
                        std::string_view name, const char* kind) {
  for (const auto& [key, value] : entries) {
    if (key == name) return value;
  }
  throw std::out_of_range(std::string(kind) + " " + std::string(name) + " is not set");
}

}  // namespace

void PathParameters::set_points(std::string_view name, std::vector<Eigen::Vector2d> points) {
  set_named(points_, name, std::move(points));
}

const std::vector<Eigen::Vector2d>& PathParameters::points(std::string_view name) const {
  return find_named(points_, name, "points");
}

void PathParameters::set_samples(std::string_view name, std::shared_ptr<const SampleTable> table) {
  set_named(samples_, name, std::move(table));
}

const SampleTable& PathParameters::samples(std::string_view name) const {
  return *find_named(samples_, name, "samples");
}

}  // namespace wmr
