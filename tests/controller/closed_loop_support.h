#pragma once

// Shared by the sliding-mode law tests: a law closed around the paper's Euler model.

#include <algorithm>
#include <cmath>
#include <vector>

#include "controller/circle_trajectory.h"
#include "controller/tracking_controller.h"

namespace wmr::closed_loop_test {

/// The sliding surfaces at every step, and the largest |v| or |w| commanded.
struct SurfaceTrace {
  std::vector<double> s1, s2;
  double max_command{0.0};
};

/// Closes the loop on the Euler kinematic model (paper eq. 7) with the law run at every
/// step h, from 0.2 m and 0.1 rad of initial error on the unit circle at 1 m/s.
inline SurfaceTrace run_on_unit_circle(TrackingController& controller, double h, double duration) {
  const CircleTrajectory circle({0, 0, 0}, 1.0, 1.0);
  Pose2 robot{0.1, -0.2, 0.1};
  SurfaceTrace trace;
  const auto steps = static_cast<int>(std::lround(duration / h));
  for (int k = 0; k <= steps; ++k) {
    const ControllerOutput out = controller.update(circle.sample(k * h), robot);
    trace.s1.push_back(out.s1);
    trace.s2.push_back(out.s2);
    trace.max_command =
        std::max({trace.max_command, std::abs(out.command.v), std::abs(out.command.w)});
    const double theta = robot.theta;
    robot.x += out.command.v * h * std::cos(theta);
    robot.y += out.command.v * h * std::sin(theta);
    robot.theta += out.command.w * h;
  }
  return trace;
}

}  // namespace wmr::closed_loop_test
