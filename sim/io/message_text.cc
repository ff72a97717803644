#include "sim/io/message_text.h"

#include <cstdio>

namespace wmr {
namespace {

bool is_control(unsigned char c) { return c < 0x20 || c == 0x7F; }

bool is_continuation(unsigned char c) { return (c & 0xC0) == 0x80; }

}  // namespace

std::string escaped_controls(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    if (!is_control(static_cast<unsigned char>(c))) {
      out += c;
      continue;
    }
    char escaped[8];
    std::snprintf(escaped, sizeof escaped, "\\x%02X", static_cast<unsigned char>(c));
    out += escaped;
  }
  return out;
}

std::string quoted_text(std::string_view text, std::size_t max_bytes) {
  if (text.size() <= max_bytes) {
    std::string out = escaped_controls(text);
    if (out.size() <= max_bytes) return out;
  }
  // Cut the input so that its escaped form fits, then at a character's first byte.
  std::size_t kept = 0, shown = 0;
  while (kept < text.size()) {
    const std::size_t width = is_control(static_cast<unsigned char>(text[kept])) ? 4 : 1;
    if (shown + width > max_bytes) break;
    shown += width;
    ++kept;
  }
  while (kept > 0 && kept < text.size() &&
         is_continuation(static_cast<unsigned char>(text[kept]))) {
    --kept;
  }
  return escaped_controls(text.substr(0, kept)) + " ... (" + std::to_string(text.size()) +
         " bytes)";
}

std::string message_line(std::string_view text) { return quoted_text(text, kMaxMessageBytes); }

}  // namespace wmr
