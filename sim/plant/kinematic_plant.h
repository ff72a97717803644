#pragma once

#include "sim/plant/plant.h"

namespace wmr {

/// The paper's kinematic model, Euler-integrated at the physics step (eq. 7):
///   x[k+1] = x[k] + v[k] dt cos theta[k],  y[k+1] = y[k] + v[k] dt sin theta[k],
///   theta[k+1] = theta[k] + w[k] dt,
/// with (v, w) from the wheel-speed set-points through the differential drive: the
/// wheels follow their set-points exactly and never slip.
class KinematicPlant final : public Plant {
 public:
  /// REQUIRES: dt [s] > 0.
  KinematicPlant(const DifferentialDrive& drive, const Pose2& initial_pose,
                 const BodyVelocity& initial_velocity, double dt);

  void set_wheel_speed_setpoints(const WheelSpeeds& setpoints) override;
  void step() override;
  const PlantState& state() const override { return state_; }

 private:
  DifferentialDrive drive_;
  double dt_;  // [s]
  PlantState state_;
};

}  // namespace wmr
