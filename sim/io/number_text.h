#pragma once

#include <ostream>
#include <string>

namespace wmr {

/// The shortest decimal text that reads back as the same double (std::to_chars): what
/// logs and tables write, so that a rerun gives identical bytes.
std::string shortest_text(double value);
/// The same, written to a stream without a temporary string.
void write_shortest(std::ostream& out, double value);

/// std::strtod in the C locale, whatever the process's locale is (a Python program that
/// calls setlocale(LC_ALL, "de_DE.UTF-8") reads "0.5" as 0 with strtod): every number
/// wmrsim reads from text goes through this or std::from_chars.
double c_strtod(const char* text, char** end);

/// Six significant digits ("0.001", "1e+09"), as a stream prints by default: what
/// messages quote.
std::string readable_text(double value);

}  // namespace wmr
