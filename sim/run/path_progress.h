#pragma once

#include <optional>
#include <string>

#include "sim/run/step_record.h"

namespace wmr {

/// Watches whether the robot took part in its run at all, from the ground truth against the
/// reference at each control instant. A run fails this when either holds:
/// - the robot moved less than kMinTravelShare of the distance the reference moved, once
///   the reference has moved kMinReferenceTravel (a robot that never left its start: a
///   dead band or rate limit that swallows every command, gains of zero, stalled motors,
///   wheels spinning on ice);
/// - its position error never fell to max(e_0 / 2, tolerance), e_0 the error at t = 0,
///   though the reference moved kReachTravel e_0 (a robot that never came near its path:
///   one that drives away, or far too slowly; the paper's law on its circle closes 0.5 m
///   to 5 cm within 3 m of travel).
/// Such a run's tracking figures describe no tracking; it must not end ok.
class PathProgressObserver final : public RunObserver {
 public:
  /// tolerance: the position error that counts as on the path [m] (metrics.settling_tolerance).
  explicit PathProgressObserver(double tolerance);

  void on_step(const StepRecord& record) override;

  /// Why the robot did not follow its path, or nothing when it did (or the reference
  /// moved too little to tell). Call after the run.
  std::optional<std::string> problem() const;

  static constexpr double kMinReferenceTravel = 0.1;  // [m]
  static constexpr double kMinTravelShare = 0.05;     // [-]
  static constexpr double kReachTravel = 10.0;        // [-]

 private:
  double tolerance_;
  bool started_{false};
  double reference_x_{0.0}, reference_y_{0.0};  // at the previous sample [m]
  double robot_x_{0.0}, robot_y_{0.0};
  double reference_travel_{0.0};  // sum of the chords between samples [m]
  double robot_travel_{0.0};
  double initial_error_{0.0};  // e_0 [m]
  double closest_error_{0.0};  // min e_p over the samples [m]
};

}  // namespace wmr
