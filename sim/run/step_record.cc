#include "sim/run/step_record.h"

#include "sim/plant/plant.h"

namespace wmr {

const ReferenceSample& StepRecord::reference() const {
  if (!reference_) reference_ = trajectory_->sample(t);
  return *reference_;
}

const TrackingError& StepRecord::error() const {
  if (!error_) error_ = tracking_error(reference().pose, plant->pose);
  return *error_;
}

void StepRecord::reset_to(long step_index, double time, const ReferenceTrajectory* trajectory) {
  step = step_index;
  t = time;
  trajectory_ = trajectory;
  reference_.reset();
  error_.reset();
  control_tick = false;
}

}  // namespace wmr
