#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace wmr {

/// Entries looked up by their `name` (a scenario's `controller.type` or
/// `trajectory.type`), kept in registration order, which is the order messages and
/// the reference list them in. Built-ins register first; plugins add to the same
/// registry. Not thread-safe: register before loading scenarios.
template <class Entry>
class NameRegistry {
 public:
  /// Throws std::invalid_argument when the name is empty or already taken.
  void add(Entry entry) {
    if (entry.name.empty()) throw std::invalid_argument("a registry entry needs a name");
    if (find(entry.name) != nullptr) {
      throw std::invalid_argument("\"" + entry.name + "\" is registered twice");
    }
    entries_.push_back(std::move(entry));
  }
  /// The entry called `name`, or nullptr.
  const Entry* find(std::string_view name) const {
    for (const Entry& e : entries_) {
      if (e.name == name) return &e;
    }
    return nullptr;
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const Entry& e : entries_) out.push_back(e.name);
    return out;
  }
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  std::vector<Entry> entries_;
};

}  // namespace wmr
