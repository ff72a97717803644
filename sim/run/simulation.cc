#include "sim/run/simulation.h"

#include <cmath>
#include <limits>

namespace wmr {
namespace {

EncoderModel make_encoder(const EncoderConfig& config, std::uint64_t seed, double angle) {
  const int counts = config.pulses_per_revolution * (config.quadrature ? 4 : 1);
  return EncoderModel(counts, config.noise_counts, config.missed_count_probability, seed, angle);
}

}  // namespace

const char* to_string(RunStatus status) {
  switch (status) {
    case RunStatus::kOk:
      return "ok";
    case RunStatus::kThresholdMissed:
      return "threshold_missed";
    case RunStatus::kDiverged:
      return "diverged";
    case RunStatus::kInterrupted:
      return "interrupted";
  }
  return "unknown";
}

long total_steps(const RunConfig& config) { return std::lround(config.duration / config.dt); }

long steps_per_control_period(const RunConfig& config) {
  return std::lround(config.control_period / config.dt);
}

Simulation::Simulation(const RunConfig& config, std::unique_ptr<Plant> plant,
                       std::unique_ptr<ReferenceTrajectory> reference,
                       std::unique_ptr<TrackingController> controller)
    : config_(config),
      plant_(std::move(plant)),
      reference_(std::move(reference)),
      controller_(std::move(controller)),
      drive_(config.wheel_radius, config.track_width),
      wheel_speed_limit_(
          config.wheel_speed_limit.value_or(std::numeric_limits<double>::infinity())),
      // Each wheel's encoder gets its own stream, derived from the run's seed.
      odometry_(make_encoder(config.encoders, config.seed * 2 + 1, plant_->state().wheel_angle_l),
                make_encoder(config.encoders, config.seed * 2 + 2, plant_->state().wheel_angle_r),
                drive_, config.initial_pose, plant_->state()),
      divergence_(config.dt) {}

Simulation::~Simulation() = default;

void Simulation::control_step(StepRecord& record) {
  const PlantState& state = plant_->state();
  record.odometry = odometry_.update(state);
  const Pose2 feedback =
      config_.feedback == FeedbackSource::kOdometry ? record.odometry : state.pose;
  try {
    record.control = controller_->update(record.reference(), feedback);
  } catch (const std::exception& e) {
    throw ControllerError("controller " + std::string(controller_->name()) + " failed at step " +
                          std::to_string(record.step) + " (t = " + std::to_string(record.t) +
                          " s): " + e.what());
  }

  const BodyVelocity limited = saturate(record.control.command, config_.limits);
  record.setpoints = drive_.limited_wheel_speeds(limited, wheel_speed_limit_);
  record.command = drive_.body_velocity(record.setpoints);
  record.saturated = std::abs(record.command.v - record.control.command.v) > 1e-12 ||
                     std::abs(record.command.w - record.control.command.w) > 1e-12;
  plant_->set_wheel_speed_setpoints(record.setpoints);
  record.control_tick = true;
}

RunResult Simulation::run(std::span<RunObserver* const> observers, const std::atomic<bool>* stop) {
  const double dt = config_.dt;
  const long steps = total_steps(config_);
  const long control_every = steps_per_control_period(config_);

  RunResult result;
  StepRecord record;
  record.odometry = odometry_.pose();
  record.plant = &plant_->state();
  const auto begin_record = [&](long step) {
    record.reset_to(step, static_cast<double>(step) * dt, reference_.get());
  };
  const auto publish_record = [&] {
    for (RunObserver* observer : observers) observer->on_step(record);
  };

  long step = 0;
  for (; step < steps; ++step) {
    if (stop != nullptr && stop->load(std::memory_order_relaxed)) {
      result.status = RunStatus::kInterrupted;
      result.reason = "interrupted at step " + std::to_string(step);
      break;
    }
    begin_record(step);
    if (step % control_every == 0) control_step(record);
    publish_record();
    plant_->step();
    if (auto why = divergence_.check(plant_->state(), step + 1)) {
      result.status = RunStatus::kDiverged;
      result.reason = *why;
      ++step;
      break;
    }
  }

  // The final record: the state reached, with a fresh encoder read for the drift
  // (none after a divergence: the wheel angles may not be finite).
  begin_record(step);
  record.final = true;
  if (result.status != RunStatus::kDiverged) record.odometry = odometry_.update(plant_->state());
  publish_record();

  result.steps = step;
  result.simulated_time = static_cast<double>(step) * dt;
  return result;
}

}  // namespace wmr
