#include "sim/bullet/wheel_actuation.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/io/input_error.h"

namespace wmr {
namespace {

WheelSpeedDriver make_driver(const MotorConfig& motors, double dt, long* steps) {
  if (!(motors.driver_rate > 0.0)) {
    throw InputError("motors.driver_rate: must be > 0 (got " + std::to_string(motors.driver_rate) +
                     ")");
  }
  *steps = std::max(1L, std::lround(1.0 / (motors.driver_rate * dt)));
  try {
    // Feed-forward of the motor's back-EMF at the wheel (WheelSpeedDriver header).
    return WheelSpeedDriver(motors.driver_kp, motors.driver_ki, motors.supply_voltage,
                            static_cast<double>(*steps) * dt,
                            motors.back_emf_constant * motors.gear_ratio);
  } catch (const std::invalid_argument& error) {
    throw InputError(error.what());
  }
}

DcMotor make_motor(const MotorConfig& motors) {
  try {
    return DcMotor(motors);
  } catch (const std::invalid_argument& error) {
    throw InputError(error.what());
  }
}

}  // namespace

void check_motor_config(const MotorConfig& motors) { make_motor(motors); }

double forward_speed(const btMultiBody& body, const DrivenWheel& wheel) {
  return wheel.link.sign * body.getJointVel(wheel.link.link);
}

WheelActuation::WheelActuation(const MotorConfig& m, double dt, const UrdfMultibody& robot)
    : dt_(dt) {
  const btMultiBody& body = robot.body();
  for (const DriveWheelLink& link : robot.drive_wheels()) {
    // The wheel's inertia about its axle from Bullet's principal inertia and joint axis.
    const btVector3 axis = body.getLink(link.link).getAxisTop(0);
    const btVector3 principal = body.getLinkInertia(link.link);
    const double inertia = principal.x() * axis.x() * axis.x() +
                           principal.y() * axis.y() * axis.y() +
                           principal.z() * axis.z() * axis.z();
    // The joint's URDF damping acts where the motor's own viscous friction does, so the
    // motor carries it and the implicit torque below covers it (JointDynamics header).
    MotorConfig own = m;
    own.viscous_friction += robot.joint_dynamics(link.link).damping;
    wheels_.push_back({link, make_motor(own), make_driver(m, dt, &driver_steps_), inertia,
                       m.gear_ratio * m.torque_constant * m.current_limit + m.coulomb_friction,
                       own.viscous_friction, 0.0});
  }
}

void WheelActuation::set_wheel_speed_setpoints(const WheelSpeeds& setpoints) {
  mode_ = Mode::kWheelSpeed;
  setpoints_ = setpoints;
}

void WheelActuation::set_motor_voltages(double left, double right) {
  mode_ = Mode::kVoltage;
  voltage_cmd_l_ = left;
  voltage_cmd_r_ = right;
}

void WheelActuation::set_joint_torques(double left, double right) {
  mode_ = Mode::kTorque;
  torque_cmd_l_ = left;
  torque_cmd_r_ = right;
}

double WheelActuation::drive_torque(DrivenWheel& wheel, double speed, double sampled,
                                    bool driver_update, double* slope) const {
  double speed_gain = 0.0;  // dV/dw of this step's driver update [V s/rad]
  double torque = 0.0;
  if (mode_ == Mode::kWheelSpeed) {
    if (driver_update) {
      const auto [low, high] = wheel.motor.usable_voltage(speed);
      wheel.driver.update(wheel.link.left ? setpoints_.left : setpoints_.right, speed, sampled, low,
                          high);
      speed_gain = wheel.driver.speed_gain();
    }
    torque = wheel.motor.step(wheel.driver.voltage(), speed, dt_);
  } else {
    torque = wheel.motor.step(wheel.link.left ? voltage_cmd_l_ : voltage_cmd_r_, speed, dt_);
  }
  if (slope != nullptr) {
    *slope = wheel.motor.torque_speed_slope() + wheel.motor.torque_voltage_slope() * speed_gain;
  }
  return torque;
}

void WheelActuation::apply(btMultiBody& body, long step) {
  const bool driver_update = step % driver_steps_ == 0;
  for (DrivenWheel& wheel : wheels_) {
    const double w = forward_speed(body, wheel);
    double torque = wheel.link.left ? torque_cmd_l_ : torque_cmd_r_;
    if (mode_ != Mode::kTorque) {
      // Implicit coupling. The motor and driver act on the wheel as a stiff, saturating
      // damper tau = f(w); applied explicitly (f(w_k) held over the step) it flips a light
      // wheel's speed every step once -f' dt / J > 2 (a 1 kg robot's 2e-5 kg m^2 wheel on
      // the paper's motors: -f' dt / J ~ 600). Instead the torque solves
      //   tau = f(w_k + tau dt / J),  J: the wheel's own inertia about its axle,
      // i.e. f is evaluated at the speed the wheel would reach by the end of the step
      // (implicit Euler on the wheel alone; a wheel on the ground carries more inertia and
      // moves less, so this never overshoots). g(tau) = tau - f(w_k + tau dt / J) is
      // increasing (f' <= 0), so the root is unique: safeguarded Newton from the explicit
      // torque, inside a bracket that |f| <= M bounds. The motor and driver then advance
      // once, at that speed; the driver's integral accumulates the sampled speed w_k's
      // error, so that a wheel under a steady load (a slope, a push) still settles on its
      // set-point rather than tau dt / J below it. On the paper robot -f' dt / J ~ 1e-4: the root
      // is the explicit torque to 1e-4 relative.
      const double c = dt_ / wheel.inertia;  // [rad/s per N m]
      const auto g = [&](double tau, double* derivative) {
        DrivenWheel trial = wheel;  // the motor and driver are small values: try on a copy
        double slope = 0.0;
        const double value = tau - drive_torque(trial, w + c * tau, w, driver_update, &slope);
        if (derivative != nullptr) *derivative = 1.0 - slope * c;
        return value;
      };
      double derivative = 1.0;
      double tau = -g(0.0, &derivative) / derivative;  // Newton from 0: the linear implicit
      const double bound = wheel.torque_bound + wheel.viscous * std::abs(w) + 1e-12;
      double low = -bound, high = bound;
      for (int iteration = 0; iteration < 60; ++iteration) {
        const double value = g(tau, &derivative);
        if (std::abs(value) <= 1e-12 * (std::abs(tau) + 1e-9)) break;
        (value > 0.0 ? high : low) = tau;
        double next = tau - value / derivative;
        if (!(next > low && next < high)) next = 0.5 * (low + high);  // keep to the bracket
        tau = next;
      }
      torque = drive_torque(wheel, w + c * tau, w, driver_update, nullptr);
    }
    wheel.applied_torque = torque;
    body.addJointTorque(wheel.link.link, wheel.link.sign * torque);
  }
}

}  // namespace wmr
