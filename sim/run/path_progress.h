#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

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
/// - it ended far from its path, or stayed far from it for longer than kFarHoldTime: far
///   is an error above max(kFarShareOfPath min(S, kFarPathScale), kFarStartMultiple e_0 +
///   tolerance), S the diagonal of the box around the whole reference path: half the
///   path's size, at most 2 m, or twice the start error (a robot that starts on its path
///   and drifts off it, or skids out and stays out, whatever its start error), unless the
///   scenario declares such an error (a `min` on a position-error metric in `expect:`).
/// Such a run's tracking figures describe no tracking; it must not end ok.
class PathProgressObserver final : public RunObserver {
 public:
  /// tolerance: the position error that counts as on the path [m] (metrics.settling_tolerance).
  /// expects_large_error: the scenario declares a large position error (no far check).
  PathProgressObserver(double tolerance, bool expects_large_error);

  void on_step(const StepRecord& record) override;

  /// Why the robot did not follow its path, or nothing when it did (or the reference
  /// moved too little to tell). Call after the run.
  std::optional<std::string> problem() const;

  static constexpr double kMinReferenceTravel = 0.1;  // [m]
  static constexpr double kMinTravelShare = 0.05;     // [-]
  static constexpr double kReachTravel = 10.0;        // [-]
  static constexpr double kFarShareOfPath = 0.5;      // [-]
  static constexpr double kFarPathScale = 4.0;        // [m]
  static constexpr double kFarStartMultiple = 2.0;    // [-]
  static constexpr double kFarHoldTime = 2.0;         // [s]

 private:
  double tolerance_;
  bool started_{false};
  double reference_x_{0.0}, reference_y_{0.0};  // at the previous sample [m]
  double robot_x_{0.0}, robot_y_{0.0};
  double reference_travel_{0.0};  // sum of the chords between samples [m]
  double robot_travel_{0.0};
  double initial_error_{0.0};  // e_0 [m]
  double closest_error_{0.0};  // min e_p over the samples [m]
  bool expects_large_error_;
  double min_x_{0.0}, max_x_{0.0}, min_y_{0.0}, max_y_{0.0};  // the reference's box [m]
  // The position error over time, for the far check (whose bound needs the whole path):
  // one bucket per sample until kMaxBuckets, then neighbours merge and each bucket holds
  // twice as many samples, so memory stays bounded on any run length; a bucket counts as
  // far only when all its samples are (so a coarse record never makes a stay longer).
  struct ErrorBucket {
    double t{0.0};         // its first sample's time [s]
    double smallest{0.0};  // [m]
    double largest{0.0};   // [m]
  };
  static constexpr std::size_t kMaxBuckets = 1 << 16;
  void add_error(double t, double error);
  std::vector<ErrorBucket> errors_;
  std::size_t samples_per_bucket_{1};
  std::size_t samples_in_last_{0};
  double final_error_{0.0};  // [m]
};

}  // namespace wmr
