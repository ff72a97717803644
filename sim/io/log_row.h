#pragma once

#include <array>
#include <cstddef>
#include <string>

#include "sim/run/step_record.h"

namespace wmr {

/// The columns of a run's log (README "What a run writes"), one value each per record:
/// SI units, radians, headings wrapped to (-pi, pi].
inline constexpr std::size_t kLogColumns = 52;

/// The column names, in order.
const std::array<const char*, kLogColumns>& log_column_names();

/// "t,x,y,...": the names joined by commas (log.csv's header).
const std::string& log_header();

/// The values of one record, in column order.
std::array<double, kLogColumns> log_row(const StepRecord& record);

}  // namespace wmr
