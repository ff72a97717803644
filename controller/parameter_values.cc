#include "controller/parameter_values.h"

#include <algorithm>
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

void ParameterValues::set(std::string_view name, double value) { set_named(entries_, name, value); }

bool ParameterValues::has(std::string_view name) const {
  return std::any_of(entries_.begin(), entries_.end(),
                     [&](const auto& entry) { return entry.first == name; });
}

double ParameterValues::number(std::string_view name) const {
  return find_named(entries_, name, "parameter");
}

double ParameterValues::number(std::string_view name, double fallback) const {
  return has(name) ? number(name) : fallback;
}

void ParameterValues::set_points(std::string_view name, std::vector<Eigen::Vector2d> points) {
  set_named(points_, name, std::move(points));
}

const std::vector<Eigen::Vector2d>& ParameterValues::points(std::string_view name) const {
  return find_named(points_, name, "points");
}

void ParameterValues::set_samples(std::string_view name, std::shared_ptr<const SampleTable> table) {
  set_named(samples_, name, std::move(table));
}

const SampleTable& ParameterValues::samples(std::string_view name) const {
  return *find_named(samples_, name, "samples");
}

}  // namespace wmr
