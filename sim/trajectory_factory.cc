#include "sim/trajectory_factory.h"

#include "controller/circle_trajectory.h"
#include "controller/lemniscate_trajectory.h"
#include "controller/line_trajectory.h"

namespace wmr {

std::unique_ptr<ReferenceTrajectory> make_reference_trajectory(const TrajectoryConfig& config) {
  switch (config.type) {
    case TrajectoryType::kLine:
      return std::make_unique<LineTrajectory>(config.start, config.speed);
    case TrajectoryType::kCircle:
      return std::make_unique<CircleTrajectory>(config.start, config.speed, config.angular_speed);
    case TrajectoryType::kFigureEight:
      return std::make_unique<LemniscateTrajectory>(config.start, config.half_width, config.period);
  }
  return nullptr;
}

}  // namespace wmr
