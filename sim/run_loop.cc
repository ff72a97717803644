#include "sim/run_loop.h"

#include <cmath>
#include <limits>

#include "sim/controller_factory.h"
#include "sim/trajectory_factory.h"

namespace wmr {
namespace {

EncoderModel make_encoder(const EncoderConfig& config, std::uint64_t seed, double angle) {
  const int counts = config.pulses_per_revolution * (config.quadrature ? 4 : 1);
  return EncoderModel(counts, config.noise_counts, config.missed_count_probability, seed, angle);
}

}  // namespace

const ReferenceSample& StepRecord::reference() const {
  if (!reference_) reference_ = trajectory_->sample(t);
  return *reference_;
}

const TrackingError& StepRecord::error() const {
  if (!error_) error_ = tracking_error(reference().pose, plant->pose);
  return *error_;
}

void StepRecord::reset_to(long step_index, double time, const ReferenceTrajectory* trajectory) {
  step = step_index;
  t = time;
  trajectory_ = trajectory;
  reference_.reset();
  error_.reset();
  control_tick = false;
}

long total_steps(const Scenario& scenario) {
  return std::lround(scenario.duration / scenario.physics.dt);
}

long steps_per_control_period(const Scenario& scenario) {
  return std::lround(scenario.controller.period / scenario.physics.dt);
}

Simulation::Simulation(const Scenario& scenario, std::unique_ptr<Plant> plant)
    : scenario_(scenario),
      plant_(std::move(plant)),
      reference_(make_reference_trajectory(scenario.trajectory)),
      controller_(make_controller(scenario.controller)),
      drive_(scenario.robot.wheel_radius, scenario.robot.track_width),
      wheel_speed_limit_(
          scenario.controller.wheel_speed_limit.value_or(std::numeric_limits<double>::infinity())),
      // Each wheel's encoder gets its own stream, derived from the run's seed.
      odometry_(
          make_encoder(scenario.encoders, scenario.seed * 2 + 1, plant_->state().wheel_angle_l),
          make_encoder(scenario.encoders, scenario.seed * 2 + 2, plant_->state().wheel_angle_r),
          drive_, scenario.initial_pose, plant_->state()),
      divergence_(scenario.physics.dt),
      metrics_(scenario.metrics.settling_tolerance) {}

Simulation::~Simulation() = default;

void Simulation::control_step(StepRecord& record) {
  const PlantState& state = plant_->state();
  record.odometry = odometry_.update(state);
  const Pose2 feedback =
      scenario_.feedback == FeedbackSource::kOdometry ? record.odometry : state.pose;
  record.control = controller_->update(record.reference(), feedback);

  const BodyVelocity limited = saturate(record.control.command, scenario_.controller.limits);
  record.setpoints = drive_.limited_wheel_speeds(limited, wheel_speed_limit_);
  record.command = drive_.body_velocity(record.setpoints);
  const bool saturated = std::abs(record.command.v - record.control.command.v) > 1e-12 ||
                         std::abs(record.command.w - record.control.command.w) > 1e-12;
  plant_->set_wheel_speed_setpoints(record.setpoints);
  metrics_.add_command(record.command, saturated, record.control.denominator_guarded);
  record.control_tick = true;
}

RunResult Simulation::run(std::span<RunObserver* const> observers, const std::atomic<bool>* stop) {
  const double dt = scenario_.physics.dt;
  const long steps = total_steps(scenario_);
  const long control_every = steps_per_control_period(scenario_);

  RunResult result;
  StepRecord record;
  record.odometry = odometry_.pose();
  record.plant = &plant_->state();
  const auto begin_record = [&](long step) {
    record.reset_to(step, static_cast<double>(step) * dt, reference_.get());
  };
  const auto publish_record = [&] {
    const PlantState& state = plant_->state();
    if (record.control_tick || record.final) {
      metrics_.add_pose_sample(record.t, record.reference().pose, state.pose, record.odometry);
    }
    metrics_.add_physics_step(state);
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
  result.metrics = metrics_.finish();
  return result;
}

}  // namespace wmr
