#pragma once

#include "controller/pose.h"

namespace wmr {

/// The tracking error: the reference expressed in the robot frame (Kanayama 1990;
/// the paper's lost eq. 13). With a look-ahead offset a, both the robot and the
/// reference are represented by the point a ahead of their axle centre,
/// p_a = p + a (cos theta, sin theta), and
///   [x_e; y_e] = Rot(-theta) (p_a,ref - p_a),   phi_e = wrap(theta_r - theta).
/// With a = 0 this is  x_e = cos(theta)(x_r - x) + sin(theta)(y_r - y),
///                     y_e = -sin(theta)(x_r - x) + cos(theta)(y_r - y).
/// Its dynamics are those eq. 18 uses (see `tracking_error_rate`).
struct TrackingError {
  double x_e{0.0};    // along the robot's heading [m]
  double y_e{0.0};    // to the robot's left [m]
  double phi_e{0.0};  // heading error, wrapped to (-pi, pi] [rad]
};

/// REQUIRES: lookahead a [m] finite.
TrackingError tracking_error(const Pose2& reference, const Pose2& robot, double lookahead = 0.0);

/// Time derivative of the tracking error under robot command (u, w) and reference
/// (u_r, w_r):
///   x_e' =  y_e w - u + u_r cos phi_e - a w_r sin phi_e
///   y_e' = -x_e w - a w + u_r sin phi_e + a w_r cos phi_e
///   phi_e' = w_r - w
TrackingError tracking_error_rate(const TrackingError& e, double u, double w, double u_r,
                                  double w_r, double lookahead = 0.0);

}  // namespace wmr
