#include "controller/kanayama_controller.h"

#include <cmath>

#include "controller/tracking_error.h"

namespace wmr {

KanayamaController::KanayamaController(const KanayamaGains& gains) : gains_(gains) {}

ControllerOutput KanayamaController::update(const ReferenceSample& reference, const Pose2& pose) {
  const TrackingError e = tracking_error(reference.pose, pose);
  ControllerOutput out;
  out.command.v = reference.u_r * std::cos(e.phi_e) + gains_.kx * e.x_e;
  out.command.w =
      reference.w_r + reference.u_r * (gains_.ky * e.y_e + gains_.ktheta * std::sin(e.phi_e));
  return out;
}

}  // namespace wmr
