#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace wmr {

/// Offset of the first byte that does not belong to well-formed UTF-8 (RFC 3629: no
/// overlong forms, no surrogates, nothing above U+10FFFF), or nothing when all is well.
std::optional<std::size_t> first_invalid_utf8(std::string_view text);

/// Line and column (1-based) of a byte offset in a text.
std::pair<int, int> line_and_column_of(std::string_view text, std::size_t offset);

/// The same as "LINE:COL".
std::string line_and_column(std::string_view text, std::size_t offset);

}  // namespace wmr
