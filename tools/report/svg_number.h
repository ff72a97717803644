#pragma once

#include <string>

namespace wmr {

/// `value` printed with `printf_format` (one double conversion, e.g. "%.1f" for SVG
/// coordinates, "%.3g" for labels): the numbers the inline SVG pictures are made of.
std::string svg_number(double value, const char* printf_format = "%.1f");

}  // namespace wmr
