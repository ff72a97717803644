#pragma once

#include <array>
#include <vector>

#include "sim/outputs/log_columns.h"
#include "sim/outputs/log_writer.h"
#include "sim/run/step_record.h"

namespace wmr {

/// The log of a run held in memory instead of written: the rows log.csv would hold at
/// the same rate (LogWriter), for callers that read columns directly (the Python module).
class LogRecorder final : public RunObserver {
 public:
  explicit LogRecorder(LogRate rate) : rate_(rate) {}

  void on_step(const StepRecord& record) override {
    if (rate_ == LogRate::kControl && !record.control_tick && !record.final) return;
    rows_.push_back(log_row(record));
  }

  const std::vector<std::array<double, kLogColumns>>& rows() const { return rows_; }
  /// One column's values over the rows; REQUIRES column < kLogColumns.
  std::vector<double> column(std::size_t column) const;

 private:
  LogRate rate_;
  std::vector<std::array<double, kLogColumns>> rows_;
};

}  // namespace wmr
