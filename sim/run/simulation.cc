#include "sim/run/simulation.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "sim/io/number_text.h"

namespace wmr {
namespace {

EncoderModel make_encoder(const EncoderConfig& config, std::uint64_t seed, double angle) {
  const int counts = config.pulses_per_revolution * (config.quadrature ? 4 : 1);
  return EncoderModel(counts, config.noise_counts, config.missed_count_probability, seed, angle);
}

/// An independent stream for the command channel from the run's seed (splitmix64 of the
/// seed and a tag, so it shares no state with the encoders' seed * 2 + 1, seed * 2 + 2).
std::uint64_t channel_seed(std::uint64_t seed) {
  std::uint64_t z = seed ^ 0x636f6d6d616e6473ULL;  // "commands"
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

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
      rate_limiter_(config.rate_limits, config.control_period,
                    BodyVelocity{plant_->state().v, plant_->state().w}),
      channel_(config.communication, config.dt, channel_seed(config.seed)),
      divergence_(config.dt),
      total_steps_(total_steps(config)),
      control_every_(steps_per_control_period(config)) {}

Simulation::~Simulation() = default;

bool Simulation::control_due() const {
  return !finished_ && step_ % control_every_ == 0 && !observed_;
}

Simulation::Observation Simulation::observe() {
  const PlantState& state = plant_->state();
  record_.reset_to(step_, static_cast<double>(step_) * config_.dt, reference_.get());
  record_.odometry = odometry_.update(state);
  observed_ = true;
  return {record_.t, step_, record_.reference(),
          config_.feedback == FeedbackSource::kOdometry ? record_.odometry : state.pose};
}

void Simulation::command(const ControllerOutput& control) {
  if (!observed_) throw std::logic_error("command() answers an observe()d control tick");
  record_.control = control;
  // Velocity limits, then acceleration and jerk (which keep within them from a command that
  // was), as ros2's speed_limiter orders them; no rate limits: unchanged.
  const BodyVelocity limited = saturate(
      rate_limiter_.limit(saturate(record_.control.command, config_.limits)), config_.limits);
  record_.setpoints = drive_.limited_wheel_speeds(limited, wheel_speed_limit_);
  record_.command = drive_.body_velocity(record_.setpoints);
  record_.saturated = std::abs(record_.command.v - record_.control.command.v) > 1e-12 ||
                      std::abs(record_.command.w - record_.control.command.w) > 1e-12;
  channel_.send(step_, record_.setpoints);
  record_.control_tick = true;
  observed_ = false;
  finish_step();
}

void Simulation::control_with_law() {
  const Observation o = observe();
  ControllerOutput control;
  try {
    control = controller_->update(o.reference, o.feedback);
    // A command of inf or NaN would be clamped to the limits and pass for a saturated law.
    if (!std::isfinite(control.command.v) || !std::isfinite(control.command.w)) {
      throw std::runtime_error("update() returned a command that is not finite (v = " +
                               readable_text(control.command.v) +
                               ", w = " + readable_text(control.command.w) + ")");
    }
  } catch (const std::exception& e) {
    throw ControllerError("controller " + std::string(controller_->name()) + " failed at step " +
                          std::to_string(o.step) + " (t = " + std::to_string(o.t) +
                          " s): " + e.what());
  }
  command(control);
}

void Simulation::start(std::span<RunObserver* const> observers, const std::atomic<bool>* stop) {
  observers_.assign(observers.begin(), observers.end());
  stop_ = stop;
  record_ = StepRecord{};
  record_.odometry = odometry_.pose();
  record_.plant = &plant_->state();
  result_ = RunResult{};
  step_ = 0;
  observed_ = false;
  finished_ = false;
  check_stop();
}

void Simulation::check_stop() {
  if (finished_) return;
  if (step_ >= total_steps_) {
    finished_ = true;
  } else if (stop_ != nullptr && stop_->load(std::memory_order_relaxed)) {
    result_.status = RunStatus::kInterrupted;
    result_.reason = "interrupted at step " + std::to_string(step_);
    finished_ = true;
  }
}

bool Simulation::advance() {
  if (finished_) return false;
  if (observed_) throw std::logic_error("an observed control tick is answered with command()");
  if (control_due()) {
    control_with_law();
  } else {
    record_.reset_to(step_, static_cast<double>(step_) * config_.dt, reference_.get());
    finish_step();
  }
  return !finished_;
}

void Simulation::finish_step() {
  if (const std::optional<WheelSpeeds> arrived = channel_.receive(step_)) {
    plant_->set_wheel_speed_setpoints(*arrived);
  }
  for (RunObserver* observer : observers_) observer->on_step(record_);
  plant_->step();
  ++step_;
  if (auto why = divergence_.check(plant_->state(), step_)) {
    result_.status = RunStatus::kDiverged;
    result_.reason = *why;
    finished_ = true;
    return;
  }
  check_stop();
}

RunResult Simulation::finish() {
  // The final record: the state reached, with a fresh encoder read for the drift
  // (none after a divergence: the wheel angles may not be finite).
  record_.reset_to(step_, static_cast<double>(step_) * config_.dt, reference_.get());
  record_.final = true;
  if (result_.status != RunStatus::kDiverged) record_.odometry = odometry_.update(plant_->state());
  for (RunObserver* observer : observers_) observer->on_step(record_);
  finished_ = true;
  result_.steps = step_;
  result_.simulated_time = static_cast<double>(step_) * config_.dt;
  return result_;
}

RunResult Simulation::run(std::span<RunObserver* const> observers, const std::atomic<bool>* stop) {
  start(observers, stop);
  while (advance()) {
  }
  return finish();
}

}  // namespace wmr
