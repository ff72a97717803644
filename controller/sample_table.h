#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace wmr {

/// Samples read from a file (sim/scenario/sample_file.h): named columns of numbers,
/// one row per sample, and where each row came from so that a check on the values can
/// name the line at fault.
struct SampleTable {
  std::string source{};                       // the file, as messages name it
  std::vector<std::string> columns{};         // header names, in file order
  std::vector<std::vector<double>> values{};  // values[column][row]
  std::vector<int> lines{};                   // lines[row]: its 1-based line in the file

  std::size_t rows() const { return lines.size(); }
  /// The index of a column, nullopt when the file has none of that name.
  std::optional<std::size_t> column_index(std::string_view name) const {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      if (columns[c] == name) return c;
    }
    return std::nullopt;
  }
};

}  // namespace wmr
