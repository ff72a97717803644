#pragma once

namespace wmr {

/// How a run's metrics are measured (the scenario's `metrics:` section).
struct MetricsConfig {
  double settling_tolerance{0.05};  // position error that counts as settled [m], > 0
};

}  // namespace wmr
