#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/run/step_record.h"
#include "sim/scenario/scenario.h"

namespace wmr {

/// What a scenario asks of each drive wheel, against which the URDF's drive-joint
/// <limit velocity effort> are held (motors_for sizes the motors to them: the no-load
/// wheel speed at most the velocity limit, the peak torque at most the effort). With r the
/// wheel radius, b the track, n the driven wheels, m the mass (payload included), J_w a
/// wheel's inertia about its axle and the reference's u_r, w_r:
struct DriveWheelNeeds {
  double path_speed{0.0};     // max over the path of (|u_r| + |w_r| b / 2) / r [rad/s]
  double command_speed{0.0};  // (v_max + w_max b / 2) / r, at most wheel_speed_limit [rad/s]
  double path_torque{0.0};    // max over the path of (m r / n + J_w / r) (|u_r'| + |w_r'| b / 2)
                              // [N m]: the push on the robot's mass alone, a lower bound (yaw
                              // inertia and rolling losses add to it)
  double peak_torque{0.0};    // the motors' peak wheel torque sized without the URDF's effort
                              // (size_motors: 10 % under the traction limit) [N m]: what a
                              // step command draws, the command limits bounding no acceleration
};

/// The needs of `scenario`, the path sampled every min(controller period, 10 ms) over the
/// run (w_r' by differences between samples). REQUIRES: a validated scenario.
DriveWheelNeeds drive_wheel_needs(const Scenario& scenario);

/// One line per drive joint and limit that caps its wheel below a need, "FILE: joint
/// 'NAME': <limit velocity="3.5">: ...", naming the limit and the needs. None when the
/// motors are the scenario's own (a motors: block: the URDF's limits size nothing) or the
/// plant is kinematic.
std::vector<std::string> drive_limit_warnings(const Scenario& scenario);

/// Watches how long the wheels sit at a limit that the URDF set on the sized motors: a
/// velocity limit that set the gear ratio (the motors at full supply voltage), an effort
/// that set the current limit (the motors at that current). Every physics step counts dt.
class UrdfLimitObserver final : public RunObserver {
 public:
  explicit UrdfLimitObserver(const Scenario& scenario);
  void on_step(const StepRecord& record) override;

  /// "the wheels sat at a URDF limit for 12.3 s of the 20 s run (61.5 %): ...", naming each
  /// limit that set the motors and its share; nothing when no URDF limit set them.
  std::optional<std::string> report() const;

 private:
  struct Watched {
    std::string what;     // "<limit velocity=\"3.5\"> of joint 'j' (full voltage)"
    bool voltage{false};  // at the supply voltage (else at the current limit)
    double ceiling{0.0};  // [V] or [A]
    long steps{0};        // physics steps at it
  };
  std::vector<Watched> watched_;
  long any_steps_{0};  // steps with any of them held
  long steps_{0};
  double dt_{0.0};
};

}  // namespace wmr
