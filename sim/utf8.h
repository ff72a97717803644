#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace wmr {

/// Offset of the first byte that does not belong to well-formed UTF-8 (RFC 3629: no
/// overlong forms, no surrogates, nothing above U+10FFFF), or nothing when all is well.
std::optional<std::size_t> first_invalid_utf8(std::string_view text);

/// "LINE:COL" (1-based) of a byte offset in a text.
std::string line_and_column(std::string_view text, std::size_t offset);

}  // namespace wmr
