#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace wmr {

/// Strict, located access to one YAML map: every read knows its key path, every
/// error reads "FILE:LINE:COL: key.path: what is wrong (got X)", and `finish()`
/// rejects any key that was never read. Throws InputError.
class YamlMap {
 public:
  /// `node` must be a map; `path` is its key path ("" for the document root).
  YamlMap(const YAML::Node& node, std::string path, const std::filesystem::path& file);

  bool has(const std::string& key) const;
  /// The value under `key`, marking it read; throws when it is missing.
  YAML::Node required(const std::string& key);
  /// The value under `key` when present, marking it read.
  std::optional<YAML::Node> optional(const std::string& key);

  /// Throws on the first key (in document order) that no read asked for.
  void finish() const;

  /// Key path of a child.
  std::string path_of(const std::string& key) const;
  const std::filesystem::path& file() const { return file_; }
  const YAML::Node& node() const { return node_; }

 private:
  YAML::Node node_;
  std::string path_;
  std::filesystem::path file_;
  std::set<std::string> read_;   // keys present and read
  std::set<std::string> asked_;  // every key a read asked for: the keys allowed here
};

/// Helpers that convert one located node and throw InputError on a bad value.
/// `path` is the node's key path, used in the message.
[[noreturn]] void throw_at(const std::filesystem::path& file, const YAML::Node& node,
                           const std::string& path, const std::string& what);
/// How a node's value is shown after "got": the scalar as written (control characters
/// as \xNN, so that a message stays one line and a NUL cannot cut it), or its kind.
std::string shown_value(const YAML::Node& node);
/// `text` with control characters (bytes below 0x20, and 0x7f) written as \xNN.
std::string printable(const std::string& text);

double as_finite_number(const std::filesystem::path& file, const YAML::Node& node,
                        const std::string& path);
long long as_integer(const std::filesystem::path& file, const YAML::Node& node,
                     const std::string& path);
bool as_bool(const std::filesystem::path& file, const YAML::Node& node, const std::string& path);
std::string as_string(const std::filesystem::path& file, const YAML::Node& node,
                      const std::string& path);
/// A sequence of exactly `size` finite numbers.
std::vector<double> as_number_list(const std::filesystem::path& file, const YAML::Node& node,
                                   const std::string& path, std::size_t size);
/// One of `choices`, returned as its index.
std::size_t as_choice(const std::filesystem::path& file, const YAML::Node& node,
                      const std::string& path, const std::vector<std::string>& choices);

/// Parses YAML text holding one document; a syntax error (in any document) becomes
/// "FILE:LINE:COL: yaml: <reason>", and a second document is an error too.
YAML::Node parse_yaml(const std::string& text, const std::filesystem::path& file);

/// Parses a whole document that must not be empty; `what` names its kind in the
/// message ("scenario", "sweep").
YAML::Node parse_yaml_document(const std::string& text, const std::filesystem::path& file,
                               const std::string& what);

/// A name that is used as a folder name: a non-empty string without '/' or '\' that
/// is not "." or "..".
std::string as_plain_name(const std::filesystem::path& file, const YAML::Node& node,
                          const std::string& path);

}  // namespace wmr
