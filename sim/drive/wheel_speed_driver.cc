#include "sim/drive/wheel_speed_driver.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace wmr {

WheelSpeedDriver::WheelSpeedDriver(double kp, double ki, double voltage_limit, double period,
                                   double feedforward)
    : kp_(kp), ki_(ki), voltage_limit_(voltage_limit), period_(period), feedforward_(feedforward) {
  if (!(kp >= 0.0) || !(ki >= 0.0) || !(voltage_limit > 0.0) || !(period > 0.0) ||
      !(feedforward >= 0.0)) {
    std::ostringstream message;
    message << "wheel-speed driver: need kp >= 0, ki >= 0, voltage limit > 0, period > 0, "
               "feedforward >= 0 (got kp = "
            << kp << ", ki = " << ki << ", voltage limit = " << voltage_limit
            << ", period = " << period << ", feedforward = " << feedforward << ")";
    throw std::invalid_argument(message.str());
  }
}

double WheelSpeedDriver::update(double setpoint, double measured) {
  return update(setpoint, measured, -voltage_limit_, voltage_limit_);
}

double WheelSpeedDriver::update(double setpoint, double measured, double voltage_low,
                                double voltage_high) {
  return update(setpoint, measured, measured, voltage_low, voltage_high);
}

double WheelSpeedDriver::update(double setpoint, double measured, double integrated,
                                double voltage_low, double voltage_high) {
  const double low = std::clamp(voltage_low, -voltage_limit_, voltage_limit_);
  const double high = std::clamp(voltage_high, low, voltage_limit_);
  const double error = setpoint - measured;
  const double integrated_error = setpoint - integrated;
  const double candidate_integral = integral_ + integrated_error * period_;
  const double feedforward = feedforward_ * setpoint;
  const double unsaturated = feedforward + kp_ * error + ki_ * candidate_integral;
  const bool winding_up = (unsaturated > high && integrated_error > 0.0) ||
                          (unsaturated < low && integrated_error < 0.0);
  if (!winding_up) integral_ = candidate_integral;
  const double output = feedforward + kp_ * error + ki_ * integral_;
  voltage_ = std::clamp(output, low, high);
  // d error / d measured = -1; the integral adds -T when it advanced on `measured`.
  if (voltage_ != output) {
    speed_gain_ = 0.0;
  } else {
    speed_gain_ = winding_up || integrated != measured ? -kp_ : -(kp_ + ki_ * period_);
  }
  return voltage_;
}

}  // namespace wmr
