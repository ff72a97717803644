#include "sim/drive/dc_motor.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace wmr {
namespace {

void require(bool ok, const char* field, const char* rule, double value) {
  if (ok) return;
  std::ostringstream message;
  message << "motors." << field << ": must be " << rule << " (got " << value << ")";
  throw std::invalid_argument(message.str());
}

}  // namespace

DcMotor::DcMotor(const MotorConfig& config) : config_(config) {
  require(config.resistance > 0.0, "resistance", "> 0", config.resistance);
  require(config.inductance >= 0.0, "inductance", ">= 0", config.inductance);
  require(config.torque_constant > 0.0, "torque_constant", "> 0", config.torque_constant);
  require(config.back_emf_constant > 0.0, "back_emf_constant", "> 0", config.back_emf_constant);
  require(config.gear_ratio > 0.0, "gear_ratio", "> 0", config.gear_ratio);
  require(config.supply_voltage > 0.0, "supply_voltage", "> 0", config.supply_voltage);
  require(config.current_limit > 0.0, "current_limit", "> 0", config.current_limit);
  require(config.viscous_friction >= 0.0, "viscous_friction", ">= 0", config.viscous_friction);
  require(config.coulomb_friction >= 0.0, "coulomb_friction", ">= 0", config.coulomb_friction);
  require(config.dead_band >= 0.0, "dead_band", ">= 0", config.dead_band);
  require(config.rotor_inertia >= 0.0, "rotor_inertia", ">= 0", config.rotor_inertia);
}

double DcMotor::step(double commanded_voltage, double wheel_speed, double dt) {
  const MotorConfig& c = config_;
  voltage_ = std::clamp(commanded_voltage, -c.supply_voltage, c.supply_voltage);
  // Inside the dead band the bridge gives nothing, and a small change of command neither.
  const bool in_dead_band = std::abs(voltage_) < c.dead_band;
  if (in_dead_band) voltage_ = 0.0;
  const bool voltage_clamped = voltage_ != commanded_voltage || in_dead_band;
  const double motor_speed = c.gear_ratio * wheel_speed;  // [rad/s]
  const double steady_current = (voltage_ - c.back_emf_constant * motor_speed) / c.resistance;
  // decay: the share of the old current left after dt (0 for L = 0); the new current
  // depends on V and w through (1 - decay) i_ss.
  double decay = 0.0;
  if (c.inductance > 0.0) {
    decay = std::exp(-c.resistance * dt / c.inductance);
    current_ = steady_current + (current_ - steady_current) * decay;
  } else {
    current_ = steady_current;
  }
  const double unlimited_current = current_;
  current_ = std::clamp(current_, -c.current_limit, c.current_limit);
  const bool current_clamped = current_ != unlimited_current;

  const double coulomb =
      c.coulomb_friction * std::clamp(wheel_speed / kCoulombSmoothingSpeed, -1.0, 1.0);
  wheel_torque_ =
      c.gear_ratio * c.torque_constant * current_ - c.viscous_friction * wheel_speed - coulomb;

  // d tau / d i_ss = N k_t (1 - decay); d i_ss / d w = -k_e N / R, d i_ss / d V = 1 / R.
  const double torque_per_steady_current =
      current_clamped ? 0.0 : c.gear_ratio * c.torque_constant * (1.0 - decay);
  torque_speed_slope_ =
      -torque_per_steady_current * c.back_emf_constant * c.gear_ratio / c.resistance -
      c.viscous_friction;
  if (std::abs(wheel_speed) < kCoulombSmoothingSpeed) {
    torque_speed_slope_ -= c.coulomb_friction / kCoulombSmoothingSpeed;
  }
  torque_voltage_slope_ = voltage_clamped ? 0.0 : torque_per_steady_current / c.resistance;
  return wheel_torque_;
}

std::pair<double, double> DcMotor::usable_voltage(double wheel_speed) const {
  const MotorConfig& c = config_;
  const double back_emf = c.back_emf_constant * c.gear_ratio * wheel_speed;
  const double headroom = c.resistance * c.current_limit;
  return {std::clamp(back_emf - headroom, -c.supply_voltage, c.supply_voltage),
          std::clamp(back_emf + headroom, -c.supply_voltage, c.supply_voltage)};
}

double DcMotor::speed_damping() const {
  const MotorConfig& c = config_;
  return c.gear_ratio * c.gear_ratio * c.torque_constant * c.back_emf_constant / c.resistance +
         c.viscous_friction;
}

double DcMotor::torque_per_volt() const {
  return config_.gear_ratio * config_.torque_constant / config_.resistance;
}

}  // namespace wmr
