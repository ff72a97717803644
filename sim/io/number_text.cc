#include "sim/io/number_text.h"

#include <locale.h>
#include <stdlib.h>

#include <array>
#include <charconv>
#include <sstream>

namespace wmr {

double c_strtod(const char* text, char** end) {
  // Made once, never freed: the C locale for the life of the process.
  static const locale_t c_locale = newlocale(LC_ALL_MASK, "C", static_cast<locale_t>(nullptr));
  return strtod_l(text, end, c_locale);
}
namespace {

// Room for any double in its shortest form ("-2.2250738585072014e-308" is 24 chars).
using ShortestBuffer = std::array<char, 32>;

std::size_t format_shortest(ShortestBuffer& text, double value) {
  const auto [end, error] = std::to_chars(text.data(), text.data() + text.size(), value);
  return static_cast<std::size_t>(end - text.data());
}

}  // namespace

std::string shortest_text(double value) {
  ShortestBuffer text{};
  return std::string(text.data(), format_shortest(text, value));
}

void write_shortest(std::ostream& out, double value) {
  ShortestBuffer text{};
  out.write(text.data(), static_cast<std::streamsize>(format_shortest(text, value)));
}

std::string readable_text(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

}  // namespace wmr
