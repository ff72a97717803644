#pragma once

#include <array>
#include <cstddef>
#include <string>

#include "sim/run/step_record.h"

namespace wmr {

/// One column of a run's log: the only place its name, unit, meaning and value are
/// written (log.csv's header and rows, the Python module's arrays and the list in
/// tools/cli/README.md all read this table).
struct LogColumn {
  const char* name;     // e.g. "v_lat"
  const char* unit;     // SI, e.g. "m/s"; "-" for a ratio or a flag
  const char* meaning;  // one line, e.g. "lateral velocity of the axle centre, body frame"
  double (*value)(const StepRecord& record);
};

/// How many columns a log has.
inline constexpr std::size_t kLogColumns = 52;

/// The columns in log order: SI units, radians, headings wrapped to (-pi, pi].
const std::array<LogColumn, kLogColumns>& log_columns();

/// "t,x,y,...": the names joined by commas (log.csv's header).
const std::string& log_header();

/// The values of one record, in column order.
std::array<double, kLogColumns> log_row(const StepRecord& record);

/// The columns as a Markdown table (| column | unit | meaning |), for tools/cli/README.md.
std::string log_columns_markdown();

}  // namespace wmr
