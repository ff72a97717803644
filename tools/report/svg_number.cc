#include "tools/report/svg_number.h"

#include <cstdio>

namespace wmr {

std::string svg_number(double value, const char* printf_format) {
  char text[64];
  std::snprintf(text, sizeof text, printf_format, value);
  return text;
}

}  // namespace wmr
