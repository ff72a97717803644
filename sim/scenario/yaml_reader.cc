#include "sim/scenario/yaml_reader.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "sim/io/input_error.h"
#include "sim/io/utf8.h"

namespace wmr {
namespace {

InputLocation located(const std::filesystem::path& file, const YAML::Mark& mark,
                      std::string key_path, std::string message,
                      std::optional<std::string> value = std::nullopt) {
  InputLocation where{file, 0, 0, std::move(key_path), std::move(message), std::move(value)};
  if (!mark.is_null()) {
    where.line = mark.line + 1;
    where.column = mark.column + 1;
  }
  return where;
}

std::string join(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

}  // namespace

std::string shown_value(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      return node.Scalar().empty() ? "an empty string" : node.Scalar();
    case YAML::NodeType::Sequence: {
      // Short lists of plain values are shown as written, e.g. [3.0, 2.0].
      if (node.size() > 8) return "a sequence of " + std::to_string(node.size());
      std::string shown = "[";
      for (std::size_t i = 0; i < node.size(); ++i) {
        if (!node[i].IsScalar()) return "a sequence";
        shown += (i > 0 ? ", " : "") + node[i].Scalar();
      }
      return shown + "]";
    }
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Null:
      return "null";
    case YAML::NodeType::Undefined:
      break;
  }
  return "nothing";
}

void throw_at(const std::filesystem::path& file, const YAML::Node& node, const std::string& path,
              const std::string& what) {
  throw InputError(located(file, node.Mark(), path, what, shown_value(node)));
}

YAML::Node parse_yaml(const std::string& text, const std::filesystem::path& file) {
  if (const auto bad = first_invalid_utf8(text)) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned char>(text[*bad]));
    const auto [line, column] = line_and_column_of(text, *bad);
    throw InputError(
        InputLocation{file, line, column, "yaml", "not valid UTF-8", std::string("byte ") + hex});
  }
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(located(file, e.mark, "yaml", e.msg));
  }
}

YAML::Node parse_yaml_document(const std::string& text, const std::filesystem::path& file,
                               const std::string& what) {
  YAML::Node document = parse_yaml(text, file);
  if (!document.IsDefined() || document.IsNull()) {
    throw InputError(
        InputLocation{file, 1, 1, "", "expected a map of " + what + " keys", "an empty document"});
  }
  return document;
}

std::string as_plain_name(const std::filesystem::path& file, const YAML::Node& node,
                          const std::string& path) {
  std::string name = as_string(file, node, path);
  if (name.find_first_of("/\\") != std::string::npos || name == "." || name == "..") {
    throw_at(file, node, path, "must be a plain name (it names the output folder)");
  }
  return name;
}

YamlMap::YamlMap(const YAML::Node& node, std::string path, const std::filesystem::path& file)
    : node_(node), path_(std::move(path)), file_(file) {
  if (!node_.IsMap()) throw_at(file_, node_, path_, "expected a map");
  std::set<std::string> seen;
  for (const auto& entry : node_) {
    const YAML::Node& key = entry.first;
    if (!key.IsScalar()) throw_at(file_, key, path_, "keys must be plain names");
    if (!seen.insert(key.Scalar()).second) {
      throw_at(file_, key, path_of(key.Scalar()), "duplicate key");
    }
  }
}

std::string YamlMap::path_of(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool YamlMap::has(const std::string& key) const {
  for (const auto& entry : node_) {
    if (entry.first.Scalar() == key) return true;
  }
  return false;
}

YAML::Node YamlMap::required(const std::string& key) {
  if (auto value = optional(key)) return *value;
  throw InputError(
      located(file_, node_.Mark(), path_of(key), "missing required key",
              path_.empty() ? std::string("a document without it") : path_ + " without it"));
}

std::optional<YAML::Node> YamlMap::optional(const std::string& key) {
  asked_.insert(key);
  for (const auto& entry : node_) {
    if (entry.first.Scalar() == key) {
      read_.insert(key);
      return entry.second;
    }
  }
  return std::nullopt;
}

void YamlMap::finish() const {
  const std::vector<std::string> allowed(asked_.begin(), asked_.end());
  for (const auto& entry : node_) {
    const std::string& key = entry.first.Scalar();
    if (read_.count(key) == 0) {
      throw InputError(located(
          file_, entry.first.Mark(), path_of(key),
          "unknown key" + (allowed.empty() ? std::string() : ", expected one of " + join(allowed)),
          key));
    }
  }
}

double as_finite_number(const std::filesystem::path& file, const YAML::Node& node,
                        const std::string& path) {
  if (!node.IsScalar()) throw_at(file, node, path, "expected a number");
  double value = 0.0;
  if (!YAML::convert<double>::decode(node, value)) {
    // A decimal number too large for a double is out of range, not a wrong type.
    const std::string& text = node.Scalar();
    char* end = nullptr;
    errno = 0;
    std::strtod(text.c_str(), &end);
    if (errno == ERANGE && end != nullptr && *end == '\0') {
      throw_at(file, node, path, "number out of range");
    }
    throw_at(file, node, path, "expected a number");
  }
  if (!std::isfinite(value)) throw_at(file, node, path, "must be finite");
  return value;
}

long long as_integer(const std::filesystem::path& file, const YAML::Node& node,
                     const std::string& path) {
  if (!node.IsScalar()) throw_at(file, node, path, "expected an integer");
  long long value = 0;
  if (!YAML::convert<long long>::decode(node, value)) {
    throw_at(file, node, path, "expected an integer");
  }
  return value;
}

bool as_bool(const std::filesystem::path& file, const YAML::Node& node, const std::string& path) {
  bool value = false;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value)) {
    throw_at(file, node, path, "expected true or false");
  }
  return value;
}

std::string as_string(const std::filesystem::path& file, const YAML::Node& node,
                      const std::string& path) {
  if (!node.IsScalar() || node.Scalar().empty()) throw_at(file, node, path, "expected a string");
  return node.Scalar();
}

std::vector<double> as_number_list(const std::filesystem::path& file, const YAML::Node& node,
                                   const std::string& path, std::size_t size) {
  if (!node.IsSequence() || node.size() != size) {
    throw_at(file, node, path, "expected a list of " + std::to_string(size) + " numbers");
  }
  std::vector<double> values;
  for (std::size_t i = 0; i < size; ++i) {
    values.push_back(as_finite_number(file, node[i], path + "[" + std::to_string(i) + "]"));
  }
  return values;
}

std::size_t as_choice(const std::filesystem::path& file, const YAML::Node& node,
                      const std::string& path, const std::vector<std::string>& choices) {
  if (node.IsScalar()) {
    for (std::size_t i = 0; i < choices.size(); ++i) {
      if (node.Scalar() == choices[i]) return i;
    }
  }
  throw_at(file, node, path, "expected one of " + join(choices));
}

}  // namespace wmr
