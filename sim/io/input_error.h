#pragma once

#include <algorithm>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "sim/io/message_text.h"

namespace wmr {

/// Where in an input file something is wrong, and what.
struct InputLocation {
  std::filesystem::path file;
  int line{0};                       // 1-based; 0 when unknown (then column is ignored)
  int column{0};                     // 1-based
  std::string key_path;              // e.g. "controller.gains.h1"; "" for the whole document
  std::string message;               // what is wrong, e.g. "must be > 0"
  std::optional<std::string> value;  // the offending value as written, when there is one
  // A key missing, unknown or misspelt: a problem of the file's shape, which no other
  // value depends on, so that all of them can be reported at once.
  bool key_problem{false};
};

/// Bad input: a file, key or value the user must fix (exit code 2). The message is
/// complete, e.g. "scenario.yaml:4:7: physics.dt: must be > 0 (got -0.001)"; a located
/// error also keeps its parts, so that a caller can place it elsewhere (a sweep puts a
/// base scenario's error at the override that caused it).
class InputError : public std::runtime_error {
 public:
  /// An error whose text is already complete (e.g. "robot.urdf: link wheel: ...").
  explicit InputError(const std::string& text) : std::runtime_error(text) {}
  /// "FILE:LINE:COL: key.path: message (got value)".
  explicit InputError(InputLocation where)
      : std::runtime_error(format(where)), where_(std::move(where)) {}

  /// Several problems of one file found in one pass, in the order of their lines (then
  /// columns): what() and location() are the first's, messages() all of them.
  /// REQUIRES: `errors` is not empty.
  static InputError combined(std::vector<InputError> errors) {
    std::vector<InputError> all;
    for (InputError& e : errors) {
      for (InputError& part : e.parts()) all.push_back(std::move(part));
    }
    std::stable_sort(all.begin(), all.end(), [](const InputError& a, const InputError& b) {
      const auto line = [](const InputError& e) {
        return e.where_ ? std::pair{e.where_->line, e.where_->column} : std::pair{0, 0};
      };
      return line(a) < line(b);
    });
    InputError first = all.front();
    for (std::size_t i = 1; i < all.size(); ++i) first.also_.push_back(all[i]);
    return first;
  }

  /// Every problem's own one-line message: what() alone unless combined().
  std::vector<std::string> messages() const {
    std::vector<std::string> out{what()};
    for (const InputError& e : also_) out.emplace_back(e.what());
    return out;
  }

  /// Each problem as an error of its own.
  std::vector<InputError> parts() const {
    InputError first = *this;
    first.also_.clear();
    std::vector<InputError> out{first};
    out.insert(out.end(), also_.begin(), also_.end());
    return out;
  }

  /// The parts of a located error; nullopt for a free-text one.
  const std::optional<InputLocation>& location() const { return where_; }

  /// "FILE:LINE:COL" ("FILE" when the line is unknown).
  static std::string place(const InputLocation& where) {
    if (where.line <= 0) return where.file.string();
    return where.file.string() + ":" + std::to_string(where.line) + ":" +
           std::to_string(where.column);
  }
  /// "key.path: message (got value)": the error without its place; the value escaped and
  /// bounded (quoted_text), as read from a file it may be anything.
  static std::string unplaced(const InputLocation& where) {
    return (where.key_path.empty() ? std::string("(document)") : where.key_path) + ": " +
           where.message +
           (where.value ? " (got " + quoted_text(*where.value) + ")" : std::string());
  }

 private:
  static std::string format(const InputLocation& where) {
    return place(where) + ": " + unplaced(where);
  }

  std::optional<InputLocation> where_;
  std::vector<InputError> also_;  // further problems found in the same pass
};

}  // namespace wmr
