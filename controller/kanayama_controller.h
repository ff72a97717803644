#pragma once

#include "controller/tracking_controller.h"

namespace wmr {

/// Gains of Kanayama's law.
struct KanayamaGains {
  double kx{1.0};      // [1/s], >= 0
  double ky{1.0};      // [1/m^2], >= 0
  double ktheta{1.0};  // [1/m], >= 0
};

/// Kanayama, Kimura, Miyazaki and Noguchi (1990), "A stable tracking control method
/// for an autonomous mobile robot":
///   v = v_r cos e_theta + k_x e_x,
///   w = w_r + v_r (k_y e_y + k_theta sin e_theta),
/// with (e_x, e_y, e_theta) the tracking error of `tracking_error` (a = 0).
/// It has no sliding surfaces; s1 and s2 are reported as 0.
class KanayamaController final : public TrackingController {
 public:
  explicit KanayamaController(const KanayamaGains& gains);

  ControllerOutput update(const ReferenceSample& reference, const Pose2& pose) override;
  void reset() override {}
  std::string_view name() const override { return "kanayama"; }

 private:
  KanayamaGains gains_;
};

}  // namespace wmr
