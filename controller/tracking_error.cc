#include "controller/tracking_error.h"

#include <cmath>

#include "controller/angle.h"

namespace wmr {

TrackingError tracking_error(const Pose2& reference, const Pose2& robot, double lookahead) {
  // Differences first, so that equal poses give exactly 0 for any look-ahead (a sum of
  // offsets leaves a 1e-16 residue, which a pure sgn() law turns into a full switch).
  const double dx =
      (reference.x - robot.x) + lookahead * (std::cos(reference.theta) - std::cos(robot.theta));
  const double dy =
      (reference.y - robot.y) + lookahead * (std::sin(reference.theta) - std::sin(robot.theta));
  const double c = std::cos(robot.theta);
  const double s = std::sin(robot.theta);
  return {c * dx + s * dy, -s * dx + c * dy, wrap_angle(reference.theta - robot.theta)};
}

TrackingError tracking_error_rate(const TrackingError& e, double u, double w, double u_r,
                                  double w_r, double lookahead) {
  const double a = lookahead;
  const double c = std::cos(e.phi_e);
  const double s = std::sin(e.phi_e);
  return {e.y_e * w - u + u_r * c - a * w_r * s, -e.x_e * w - a * w + u_r * s + a * w_r * c,
          w_r - w};
}

}  // namespace wmr
