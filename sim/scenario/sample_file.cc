#include "sim/scenario/sample_file.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string_view>
#include <system_error>

#include "sim/io/input_error.h"
#include "sim/io/message_text.h"
#include "sim/io/number_text.h"
#include "sim/io/text_file.h"
#include "sim/io/utf8.h"

namespace wmr {
namespace {

[[noreturn]] void fail(const std::filesystem::path& file, int line, const std::string& what,
                       const std::string& got) {
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on one long chain of +.
  std::string message = file.string();
  message.append(":").append(std::to_string(line)).append(": ").append(what);
  message.append(" (got ").append(quoted_text(got)).append(")");
  throw InputError(message);
}

std::string_view trimmed(std::string_view text) {
  const std::size_t first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

std::vector<std::string_view> fields_of(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(trimmed(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

std::string joined(const std::vector<std::string>& names, std::size_t count, const char* glue) {
  std::string out;
  for (std::size_t i = 0; i < count; ++i) out += (i > 0 ? glue : "") + names[i];
  return out;
}

/// The header's column names when `fields` is an accepted header.
std::optional<std::vector<std::string>> header_columns(const std::vector<std::string_view>& fields,
                                                       const SampleFileLayout& layout) {
  std::vector<std::string> all = layout.columns;
  all.insert(all.end(), layout.optional_columns.begin(), layout.optional_columns.end());
  if (fields.size() < layout.columns.size() || fields.size() > all.size()) return std::nullopt;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (fields[i] != all[i]) return std::nullopt;
  }
  all.resize(fields.size());
  return all;
}

double number_in(const std::filesystem::path& file, int line, const std::string& column,
                 std::string_view field) {
  const std::string shown = field.empty() ? "an empty field" : std::string(field);
  double value = 0.0;
  const char* end = field.data() + field.size();
  const std::string_view digits = !field.empty() && field.front() == '+' ? field.substr(1) : field;
  const auto [stop, error] = std::from_chars(digits.data(), end, value);
  if (error == std::errc::result_out_of_range && stop == end) {
    fail(file, line, "column " + column + ": number out of range", shown);
  }
  if (field.empty() || error != std::errc() || stop != end) {
    fail(file, line, "column " + column + ": expected a number", shown);
  }
  if (!std::isfinite(value)) fail(file, line, "column " + column + ": must be finite", shown);
  return value;
}

}  // namespace

std::string accepted_headers(const SampleFileLayout& layout) {
  std::string out = joined(layout.columns, layout.columns.size(), ",");
  std::vector<std::string> all = layout.columns;
  for (const std::string& optional : layout.optional_columns) {
    all.push_back(optional);
    out += " or " + joined(all, all.size(), ",");
  }
  return out;
}

std::shared_ptr<const SampleTable> read_sample_file(const std::filesystem::path& file,
                                                    const SampleFileLayout& layout) {
  const std::string text = read_text_file(file);
  if (const auto bad = first_invalid_utf8(text)) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned char>(text[*bad]));
    fail(file, line_and_column_of(text, *bad).first, "not valid UTF-8", std::string("byte ") + hex);
  }
  auto table = std::make_shared<SampleTable>();
  table->source = file.string();
  int header_line = 0;
  int line_number = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + start, end - start);
    start = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (trimmed(line).empty() || trimmed(line).front() == '#') continue;
    const std::vector<std::string_view> fields = fields_of(line);
    if (header_line == 0) {
      const auto columns = header_columns(fields, layout);
      if (!columns) {
        fail(file, line_number, "expected the header " + accepted_headers(layout),
             std::string(trimmed(line)));
      }
      header_line = line_number;
      table->columns = *columns;
      table->values.resize(columns->size());
      continue;
    }
    if (fields.size() != table->columns.size()) {
      fail(file, line_number,
           "expected " + std::to_string(table->columns.size()) + " values (" +
               joined(table->columns, table->columns.size(), ", ") + ") as in the header",
           std::to_string(fields.size()));
    }
    for (std::size_t c = 0; c < fields.size(); ++c) {
      table->values[c].push_back(number_in(file, line_number, table->columns[c], fields[c]));
    }
    const std::vector<double>& first = table->values.front();
    if (first.size() > 1 && !(first.back() > first[first.size() - 2])) {
      fail(file, line_number,
           table->columns.front() + " must increase strictly from row to row, after " +
               shortest_text(first[first.size() - 2]) + " on line " +
               std::to_string(table->lines.back()),
           std::string(fields.front()));
    }
    table->lines.push_back(line_number);
  }
  if (header_line == 0) {
    fail(file, 1, "expected the header " + accepted_headers(layout),
         text.empty() ? "an empty file" : "only comments and blank lines");
  }
  if (table->rows() < layout.min_rows) {
    fail(file, header_line,
         "expected at least " + std::to_string(layout.min_rows) +
             " rows of samples after the header",
         std::to_string(table->rows()));
  }
  return table;
}

}  // namespace wmr
