#pragma once

#include <atomic>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "controller/differential_drive.h"
#include "controller/rate_limiter.h"
#include "controller/reference_trajectory.h"
#include "controller/tracking_controller.h"
#include "sim/plant/plant.h"
#include "sim/run/command_channel.h"
#include "sim/run/divergence_monitor.h"
#include "sim/run/odometry_estimator.h"
#include "sim/run/run_config.h"
#include "sim/run/run_status.h"
#include "sim/run/step_record.h"

namespace wmr {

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
  /// the end time. The same as start(), advance() until false, finish().
  RunResult run(std::span<RunObserver* const> observers, const std::atomic<bool>* stop = nullptr);

  // Step by step, for callers that drive the loop themselves. Each advance() is one
  // physics step; at a control tick it first asks the law, unless the caller has
  // observe()d the tick and answers with command() instead.

  /// What the law sees at a control tick.
  struct Observation {
    double t{0.0};              // [s]
    long step{0};               // physics step index
    ReferenceSample reference;  // the reference at t
    Pose2 feedback;             // the pose fed back (odometry or ground truth)
  };

  /// Begins a run (observers and stop flag kept until finish()).
  void start(std::span<RunObserver* const> observers, const std::atomic<bool>* stop = nullptr);
  /// One physics step; false once the run has ended (duration, divergence or stop).
  bool advance();
  /// True when the next step starts with a control tick not yet observed.
  bool control_due() const;
  /// At a due control tick: reads the encoders and returns what a law would see.
  /// REQUIRES: control_due().
  Observation observe();
  /// Answers the observed tick with `control` (limits applied as for any law), then
  /// takes that physics step. REQUIRES: observe() was called for this tick.
  void command(const ControllerOutput& control);
  /// True once the run has ended; finish() then gives its result.
  bool finished() const { return finished_; }
  /// The final record to the observers, and the result.
  RunResult finish();

  const PlantState& state() const { return plant_->state(); }
  /// Plant::failure_hint of the plant it runs.
  std::string plant_failure_hint() const { return plant_->failure_hint(); }
  /// The odometry's pose at its last encoder read (every control tick and at finish()).
  const Pose2& odometry_pose() const { return odometry_.pose(); }

 private:
  void control_with_law();
  void finish_step();
  void check_stop();

  RunConfig config_;
  std::unique_ptr<Plant> plant_;
  std::unique_ptr<ReferenceTrajectory> reference_;
  std::unique_ptr<TrackingController> controller_;
  DifferentialDrive drive_;
  double wheel_speed_limit_;  // [rad/s]
  OdometryEstimator odometry_;
  RateLimiter rate_limiter_;
  CommandChannel channel_;
  DivergenceMonitor divergence_;
  long total_steps_;
  long control_every_;

  // The run in progress.
  std::vector<RunObserver*> observers_;
  const std::atomic<bool>* stop_{nullptr};
  StepRecord record_;
  RunResult result_;
  long step_{0};
  bool observed_{false};  // the due control tick was observe()d
  bool finished_{false};
};

}  // namespace wmr
