#pragma once

#include "sim/run/metrics_accumulator.h"
#include "sim/run/step_record.h"

namespace wmr {

/// Feeds a MetricsAccumulator from a run's records: the contact and motor measures of
/// every physics step, the command of every control step, and the pose errors at every
/// control step and at the end (sim/run/metrics.h defines each metric).
class MetricsObserver final : public RunObserver {
 public:
  /// settling_tolerance [m] > 0.
  explicit MetricsObserver(double settling_tolerance) : metrics_(settling_tolerance) {}

  void on_step(const StepRecord& record) override;
  Metrics finish() const { return metrics_.finish(); }

 private:
  MetricsAccumulator metrics_;
};

}  // namespace wmr
