#pragma once

#include <atomic>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>

#include "controller/differential_drive.h"
#include "controller/reference_trajectory.h"
#include "controller/tracking_controller.h"
#include "sim/plant/plant.h"
#include "sim/run/divergence_monitor.h"
#include "sim/run/odometry_estimator.h"
#include "sim/run/run_config.h"
#include "sim/run/step_record.h"

namespace wmr {

enum class RunStatus { kOk, kThresholdMissed, kDiverged, kInterrupted };

/// The status as outputs name it: "ok", "threshold_missed", "diverged", "interrupted".
const char* to_string(RunStatus status);

/// A tracking law that threw from update(): the run cannot go on (exit code 4). The
/// message names the law, the step and the time, then what it threw.
class ControllerError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RunResult {
  RunStatus status{RunStatus::kOk};  // kOk, kDiverged or kInterrupted (expect: is applied later)
  std::string reason;                // why the run diverged or stopped, empty when ok
  long steps{0};                     // physics steps taken
  double simulated_time{0.0};        // [s]
};

/// The fixed-step loop of one run: every physics step the plant advances by dt; every
/// control period h = n dt the encoders are read, the controller maps
/// (reference(t), feedback pose) to (v, w), the limits and the differential drive turn
/// that into wheel-speed set-points held until the next period (zero-order hold).
/// Plant, reference and controller are injected: the loop is the same for every mode,
/// law and path. Logs, metrics and frames are observers.
class Simulation {
 public:
  /// REQUIRES: a valid config (RunConfig's comments) and non-null parts, the plant built
  /// for the same robot and initial pose.
  Simulation(const RunConfig& config, std::unique_ptr<Plant> plant,
             std::unique_ptr<ReferenceTrajectory> reference,
             std::unique_ptr<TrackingController> controller);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Runs to the duration, or until the state diverges or `stop` becomes true (checked
  /// every step). Observers see one record per physics step, then a final record at
  /// the end time.
  RunResult run(std::span<RunObserver* const> observers, const std::atomic<bool>* stop = nullptr);

 private:
  void control_step(StepRecord& record);

  RunConfig config_;
  std::unique_ptr<Plant> plant_;
  std::unique_ptr<ReferenceTrajectory> reference_;
  std::unique_ptr<TrackingController> controller_;
  DifferentialDrive drive_;
  double wheel_speed_limit_;  // [rad/s]
  OdometryEstimator odometry_;
  DivergenceMonitor divergence_;
};

}  // namespace wmr
