#include "sim/run/metrics_observer.h"

namespace wmr {

void MetricsObserver::on_step(const StepRecord& record) {
  const PlantState& state = *record.plant;
  if (record.control_tick) {
    metrics_.add_command(record.command, record.saturated, record.control.denominator_guarded);
  }
  if (record.control_tick || record.final) {
    metrics_.add_pose_sample(record.t, record.reference().pose, state.pose, record.odometry);
  }
  metrics_.add_physics_step(record.t, state);
}

}  // namespace wmr
