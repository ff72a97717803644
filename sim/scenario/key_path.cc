#include "sim/scenario/key_path.h"

#include <charconv>

namespace wmr {
namespace {

bool is_index(const std::string& component) {
  return !component.empty() && component.find_first_not_of("0123456789") == std::string::npos;
}

}  // namespace

std::optional<KeyPath> split_key_path(const std::string& dotted) {
  KeyPath path;
  path.dotted = dotted;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = dotted.find('.', start);
    path.components.push_back(dotted.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  for (const std::string& c : path.components) {
    if (c.empty()) return std::nullopt;
    path.loader_path += is_index(c) ? "[" + c + "]" : (path.loader_path.empty() ? "" : ".") + c;
  }
  return path;
}

std::string set_at_key_path(YAML::Node root, const KeyPath& path, const YAML::Node& value) {
  YAML::Node node;
  node.reset(root);
  const std::vector<std::string>& parts = path.components;
  std::string prefix;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    const bool last = i + 1 == parts.size();
    prefix += (prefix.empty() ? "" : ".") + part;
    if (node.IsSequence() && is_index(part)) {
      std::size_t at = 0;
      const auto parsed = std::from_chars(part.data(), part.data() + part.size(), at);
      if (parsed.ec != std::errc() || at >= node.size()) {
        return "the base scenario's " + prefix.substr(0, prefix.rfind('.')) + " has only " +
               std::to_string(node.size()) + " entries";
      }
      if (last) {
        node[at] = YAML::Clone(value);
      } else {
        YAML::Node child = node[at];
        node.reset(child);
      }
      continue;
    }
    if (!node.IsMap() && !node.IsNull()) {
      return "the base scenario's " + prefix.substr(0, prefix.rfind('.')) + " is not a map";
    }
    if (last) {
      node[part] = YAML::Clone(value);
      return "";
    }
    const YAML::Node& lookup = node;
    if (!lookup[part].IsDefined() || lookup[part].IsNull()) {
      node[part] = YAML::Node(YAML::NodeType::Map);
    }
    YAML::Node child = node[part];
    node.reset(child);
  }
  return "";
}

bool key_path_covers(const std::string& key, const std::string& path) {
  return path == key || path.rfind(key + ".", 0) == 0 || path.rfind(key + "[", 0) == 0;
}

}  // namespace wmr
