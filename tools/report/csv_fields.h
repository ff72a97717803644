#pragma once

#include <string>
#include <vector>

namespace wmr {

/// The fields of one CSV line (RFC 4180: a quoted field may hold commas and doubled
/// quotes, which come back as one quote). A trailing newline or return is ignored.
std::vector<std::string> csv_fields(const std::string& line);

}  // namespace wmr
