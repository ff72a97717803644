#pragma once

#include <ostream>
#include <string>

namespace wmr {

/// The shortest decimal text that reads back as the same double (std::to_chars): what
/// logs and tables write, so that a rerun gives identical bytes.
std::string shortest_text(double value);
/// The same, written to a stream without a temporary string.
void write_shortest(std::ostream& out, double value);

/// Six significant digits ("0.001", "1e+09"), as a stream prints by default: what
/// messages quote.
std::string readable_text(double value);

}  // namespace wmr
