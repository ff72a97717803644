#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace wmr {

/// The most bytes of a value quoted in a message ("(got ...)"), and of a whole message.
inline constexpr std::size_t kMaxQuotedBytes = 80;
inline constexpr std::size_t kMaxMessageBytes = 2000;

/// `text` with every control character (newline, CR, tab, ESC, BEL, ...) and DEL written
/// as \xNN, so that it can neither break a line nor drive the terminal.
std::string escaped_controls(std::string_view text);

/// `text` escaped and cut to at most `max_bytes` of it (at a UTF-8 character's start),
/// with " ... (N bytes)" after a cut: a value read from a file, quoted in a message (a CSV
/// "line" of 4.8 MB, with CR-only line endings, was printed whole).
std::string quoted_text(std::string_view text, std::size_t max_bytes = kMaxQuotedBytes);

/// A whole message made one bounded line: quoted_text with kMaxMessageBytes.
std::string message_line(std::string_view text);

}  // namespace wmr
