#include "sim/scenario/yaml_reader.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string_view>
#include <vector>

#include "sim/io/input_error.h"
#include "sim/io/message_text.h"
#include "sim/io/number_text.h"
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

bool is_control(char c) {
  const auto byte = static_cast<unsigned char>(c);
  return byte < 0x20 || byte == 0x7f;
}

}  // namespace

std::string printable(const std::string& text) { return escaped_controls(text); }

std::string shown_value(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      return node.Scalar().empty() ? "an empty string" : printable(node.Scalar());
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

namespace {

/// Where a second document starts: a "---" after the first document's content (the first
/// may open with one), or content after a "..." that ended it. Document markers stand at
/// the start of a line, alone or before a space (YAML 1.2: never inside a scalar).
std::optional<std::size_t> second_document_offset(const std::string& text) {
  bool content = false, ended = false;
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const std::string_view line(text.data() + start, end - start);
    const auto marker = [&](std::string_view m) {
      return line.substr(0, 3) == m &&
             (line.size() == 3 || line[3] == ' ' || line[3] == '\t' || line[3] == '\r');
    };
    const std::size_t first = line.find_first_not_of(" \t\r");
    const bool blank = first == std::string_view::npos || line[first] == '#';
    if (marker("---")) {
      if (content || ended) return start;
      content = line.find_first_not_of(" \t\r", 3) != std::string_view::npos;  // "--- {a: 1}"
    } else if (marker("...")) {
      ended = content;
    } else if (!blank && line[0] != '%') {
      if (ended) return start;
      content = true;
    }
    start = end + 1;
  }
  return std::nullopt;
}

}  // namespace

YAML::Node parse_yaml(const std::string& text, const std::filesystem::path& file) {
  if (const auto bad = first_invalid_utf8(text)) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned char>(text[*bad]));
    const auto [line, column] = line_and_column_of(text, *bad);
    throw InputError(
        InputLocation{file, line, column, "yaml", "not valid UTF-8", std::string("byte ") + hex});
  }
  if (const std::optional<std::size_t> second = second_document_offset(text)) {
    const auto [line, column] = line_and_column_of(text, *second);
    throw InputError(InputLocation{
        file, line, column, "yaml", "a second YAML document; the file must hold one",
        text.substr(*second, std::min<std::size_t>(text.find('\n', *second) - *second, 40))});
  }
  try {
    // Not YAML::LoadAll: yaml-cpp 0.7's LoadAll never returns on a stray ',' at the start
    // of a document (found by tools/dev/fuzz); a second document is refused above instead.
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
  // A newline or escape sequence would break sweep.manifest, the terminal and the
  // folder names a name becomes.
  if (std::any_of(name.begin(), name.end(), is_control)) {
    throw_at(file, node, path, "must not hold control characters (it names the output folder)");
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

namespace {

/// Levenshtein distance of a and b, stopping early past `limit` (returns limit + 1).
std::size_t edit_distance(const std::string& a, const std::string& b, std::size_t limit) {
  if ((a.size() > b.size() ? a.size() - b.size() : b.size() - a.size()) > limit) return limit + 1;
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    std::size_t best = row[0];
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
      best = std::min(best, row[j]);
    }
    if (best > limit) return limit + 1;
  }
  return row[b.size()];
}

}  // namespace

YAML::Node YamlMap::required(const std::string& key) {
  if (auto value = optional(key)) return *value;
  // A key a typo away (duraton, k_theta) is reported at its own line, not as the required
  // one missing at the map's. Short names are left out: kx and ky are both real gains.
  constexpr std::size_t kMinNameForTypos = 4;
  constexpr std::size_t kMaxTypoEdits = 2;
  if (key.size() >= kMinNameForTypos) {
    for (const auto& entry : node_) {
      const std::string& written = entry.first.Scalar();
      if (read_.count(written) != 0 || written.size() < kMinNameForTypos) continue;
      if (edit_distance(written, key, kMaxTypoEdits) <= kMaxTypoEdits) {
        InputLocation where = located(file_, entry.first.Mark(), path_of(written),
                                      "unknown key, did you mean " + key + "?", written);
        where.key_problem = true;
        throw InputError(std::move(where));
      }
    }
  }
  InputLocation where =
      located(file_, node_.Mark(), path_of(key), "missing required key",
              path_.empty() ? std::string("a document without it") : path_ + " without it");
  where.key_problem = true;
  throw InputError(std::move(where));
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
  std::vector<InputError> unknown;  // every one at once: each is a typo of its own
  for (const auto& entry : node_) {
    const std::string& key = entry.first.Scalar();
    if (read_.count(key) == 0) {
      InputLocation where = located(
          file_, entry.first.Mark(), path_of(key),
          "unknown key" + (allowed.empty() ? std::string() : ", expected one of " + join(allowed)),
          key);
      where.key_problem = true;
      unknown.emplace_back(std::move(where));
    }
  }
  if (!unknown.empty()) throw InputError::combined(std::move(unknown));
}

namespace {

/// A scalar read as a number or a boolean must be plain (tag "?"), built in code (""),
/// or carry YAML's own tag for that type: "2.0" in quotes is a string, and a custom
/// tag (!metres 2.0) means something this reader does not know.
void require_plain_scalar(const std::filesystem::path& file, const YAML::Node& node,
                          const std::string& path, const char* expected,
                          std::initializer_list<const char*> own_tags) {
  const std::string& tag = node.Tag();
  if (tag == "?" || tag.empty()) return;
  for (const char* own : own_tags) {
    if (tag == own) return;
  }
  if (tag == "!") throw_at(file, node, path, std::string(expected) + ", not a quoted string");
  throw_at(file, node, path, std::string(expected) + ", not a value tagged " + tag);
}

}  // namespace

double as_finite_number(const std::filesystem::path& file, const YAML::Node& node,
                        const std::string& path) {
  if (!node.IsScalar()) throw_at(file, node, path, "expected a number");
  require_plain_scalar(file, node, path, "expected a number",
                       {"tag:yaml.org,2002:float", "tag:yaml.org,2002:int"});
  double value = 0.0;
  if (!YAML::convert<double>::decode(node, value)) {
    // A decimal number too large for a double is out of range, not a wrong type.
    const std::string& text = node.Scalar();
    char* end = nullptr;
    errno = 0;
    c_strtod(text.c_str(), &end);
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
  require_plain_scalar(file, node, path, "expected an integer", {"tag:yaml.org,2002:int"});
  // Decimal only, as numbers are (yaml-cpp would also take 0x10 and 0o17).
  const std::string& text = node.Scalar();
  const std::size_t digits = text.find_first_not_of("+-") == 1 ? 1 : 0;
  if (text.size() <= digits || text.find_first_not_of("0123456789", digits) != std::string::npos) {
    const bool other_base = text.find_first_of("xXoObB") != std::string::npos &&
                            text.find_first_not_of("+-0") != digits;
    throw_at(file, node, path, other_base ? "expected a decimal integer" : "expected an integer");
  }
  long long value = 0;
  if (!YAML::convert<long long>::decode(node, value)) {
    throw_at(file, node, path, "expected an integer");
  }
  return value;
}

bool as_bool(const std::filesystem::path& file, const YAML::Node& node, const std::string& path) {
  bool value = false;
  if (node.IsScalar()) {
    require_plain_scalar(file, node, path, "expected true or false", {"tag:yaml.org,2002:bool"});
  }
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
