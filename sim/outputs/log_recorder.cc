#include "sim/outputs/log_recorder.h"

namespace wmr {

std::vector<double> LogRecorder::column(std::size_t column) const {
  std::vector<double> values;
  values.reserve(rows_.size());
  for (const auto& row : rows_) values.push_back(row.at(column));
  return values;
}

}  // namespace wmr
