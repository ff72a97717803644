#include "controller/parameter_values.h"

#include <algorithm>
#include <stdexcept>

namespace wmr {

void ParameterValues::set(std::string_view name, double value) {
  for (auto& [key, v] : entries_) {
    if (key == name) {
      v = value;
      return;
    }
  }
  entries_.emplace_back(std::string(name), value);
}

bool ParameterValues::has(std::string_view name) const {
  return std::any_of(entries_.begin(), entries_.end(),
                     [&](const auto& entry) { return entry.first == name; });
}

double ParameterValues::number(std::string_view name) const {
  for (const auto& [key, value] : entries_) {
    if (key == name) return value;
  }
  throw std::out_of_range("parameter " + std::string(name) + " is not set");
}

double ParameterValues::number(std::string_view name, double fallback) const {
  return has(name) ? number(name) : fallback;
}

}  // namespace wmr
