#include "tests/bench/mujoco_plant.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "sim/drive/dc_motor.h"
#include "sim/drive/wheel_speed_driver.h"
#include "tests/validation/mujoco/mujoco_robot.h"

namespace wmr {
namespace {

using namespace mujoco_twin;

// PhysicsPlant's floor of the slip ratio's denominator [m/s].
constexpr double kSlipSpeedFloor = 1e-3;

/// One drive joint with its motor and driver.
struct MotorJoint {
  DriveJoint joint;
  int qpos{-1};
  int body{-1};
  double angle_at_start{0.0};  // [rad]
  DcMotor motor;
  WheelSpeedDriver driver;
  double torque{0.0};  // applied over the last step, forward positive [N m]
};

}  // namespace

struct MujocoPlant::Impl {
  mjModel* m{nullptr};
  mjData* d{nullptr};
  RobotLayout robot;
  std::vector<MotorJoint> wheels;
  long driver_steps{1};
  long step{0};
  WheelSpeeds setpoints;
  PlantState state;
  double previous_yaw{0.0};

  ~Impl() {
    if (d != nullptr) mj_deleteData(d);
    if (m != nullptr) mj_deleteModel(m);
  }

  void read_state(const AxleState& axle) {
    state.pose.theta += wrap_angle(axle.pose.theta - previous_yaw);
    previous_yaw = axle.pose.theta;
    state.pose.x = axle.pose.x;
    state.pose.y = axle.pose.y;
    state.v = axle.velocity.v;
    state.v_lat = axle.velocity.v_lat;
    state.w = axle.velocity.w;
    struct Side {
      double angle{0}, speed{0}, torque{0}, current{0}, voltage{0};
      int count{0};
      bool contact{false};
    } left, right;
    for (const MotorJoint& wheel : wheels) {
      Side& side = wheel.joint.left ? left : right;
      side.angle += wheel.joint.sign * d->qpos[wheel.qpos] - wheel.angle_at_start;
      side.speed += wheel.joint.sign * d->qvel[wheel.joint.dof];
      side.torque += wheel.torque;
      side.current += wheel.motor.current();
      side.voltage += wheel.motor.voltage();
      ++side.count;
      for (int c = 0; c < d->ncon; ++c) {
        const int b1 = m->geom_bodyid[d->contact[c].geom1],
                  b2 = m->geom_bodyid[d->contact[c].geom2];
        if ((b1 == wheel.body && b2 == 0) || (b2 == wheel.body && b1 == 0)) side.contact = true;
      }
    }
    const auto finish = [&](const Side& side, double sign, double* angle, double* speed,
                            double* torque, double* current, double* voltage, double* slip) {
      const double n = side.count;
      *angle = side.angle / n;
      *speed = side.speed / n;
      *torque = side.torque;
      *current = side.current / n;
      *voltage = side.voltage / n;
      const double rolling = robot.wheel_radius * *speed;
      const double ground = state.v + sign * state.w * robot.track / 2.0;
      *slip = (rolling - ground) / std::max({std::abs(rolling), std::abs(ground), kSlipSpeedFloor});
    };
    finish(left, -1.0, &state.wheel_angle_l, &state.wheel_w_l, &state.torque_l,
           &state.motor_current_l, &state.motor_voltage_l, &state.slip_l);
    finish(right, 1.0, &state.wheel_angle_r, &state.wheel_w_r, &state.torque_r,
           &state.motor_current_r, &state.motor_voltage_r, &state.slip_r);
    state.contact_l = left.contact;
    state.contact_r = right.contact;
    const RootFrame frame = root_frame(d, robot);
    const mjtNum* R = frame.R.data();
    state.z = frame.origin[2] + rotate(R, robot.axle)[2];
    state.tilt = std::acos(std::clamp(R[8], -1.0, 1.0));
    state.roll = std::atan2(R[7], R[8]);
    state.pitch = std::asin(std::clamp(-R[6], -1.0, 1.0));
  }
};

MujocoPlant::MujocoPlant(const MujocoPlantConfig& config) : impl_(std::make_unique<Impl>()) {
  Impl& p = *impl_;
  char error[1000] = "";
  p.m = mj_loadXML(config.model_file.c_str(), nullptr, error, sizeof error);
  if (p.m == nullptr) throw InputError(config.model_file + ": " + error);
  p.d = mj_makeData(p.m);
  p.robot = inspect(p.m, p.d, config.model_file);
  set_ground_friction(p.m, config.ground_friction, config.model_file);
  p.m->opt.timestep = config.dt;
  p.m->opt.integrator = mjINT_EULER;  // implicit in joint damping: the motors' coupling

  const MotorConfig& motors = config.motors;
  // The driver's period and feed-forward as WheelActuation sets them.
  p.driver_steps = std::max(1L, std::lround(1.0 / (motors.driver_rate * config.dt)));
  const double rotor_at_wheel = motors.gear_ratio * motors.gear_ratio * motors.rotor_inertia;
  for (const DriveJoint& joint : p.robot.drives) {
    const int j = p.m->dof_jntid[joint.dof];
    p.m->dof_armature[joint.dof] += rotor_at_wheel;
    p.wheels.push_back({joint, p.m->jnt_qposadr[j], p.m->jnt_bodyid[j], 0.0, DcMotor(motors),
                        WheelSpeedDriver(motors.driver_kp, motors.driver_ki, motors.supply_voltage,
                                         static_cast<double>(p.driver_steps) * config.dt,
                                         motors.back_emf_constant * motors.gear_ratio),
                        0.0});
  }

  const double v = config.initial_velocity.v, w = config.initial_velocity.w;
  const double half_track = p.robot.track / 2.0;
  place(p.m, p.d, p.robot,
        {config.initial_pose.x, config.initial_pose.y, config.initial_pose.theta}, {v, 0.0, w},
        (v - w * half_track) / p.robot.wheel_radius, (v + w * half_track) / p.robot.wheel_radius);
  for (MotorJoint& wheel : p.wheels)
    wheel.angle_at_start = wheel.joint.sign * p.d->qpos[wheel.qpos];
  const AxleState start = axle_state(p.d, p.robot);
  p.state.pose.theta = config.initial_pose.theta;
  p.previous_yaw = start.pose.theta;
  p.read_state(start);
}

MujocoPlant::~MujocoPlant() = default;

void MujocoPlant::set_wheel_speed_setpoints(const WheelSpeeds& setpoints) {
  impl_->setpoints = setpoints;
}

void MujocoPlant::step() {
  Impl& p = *impl_;
  const bool driver_update = p.step % p.driver_steps == 0;
  for (MotorJoint& wheel : p.wheels) {
    const double speed = wheel.joint.sign * p.d->qvel[wheel.joint.dof];
    double speed_gain = 0.0;
    if (driver_update) {
      const auto [low, high] = wheel.motor.usable_voltage(speed);
      wheel.driver.update(wheel.joint.left ? p.setpoints.left : p.setpoints.right, speed, speed,
                          low, high);
      speed_gain = wheel.driver.speed_gain();
    }
    const double torque = wheel.motor.step(wheel.driver.voltage(), speed, p.m->opt.timestep);
    const double damping =
        -(wheel.motor.torque_speed_slope() + wheel.motor.torque_voltage_slope() * speed_gain);
    p.m->dof_damping[wheel.joint.dof] = damping;
    p.d->qfrc_applied[wheel.joint.dof] = wheel.joint.sign * (torque + damping * speed);
    wheel.torque = torque + damping * speed;  // completed below with the end speed
  }
  const RootFrame solved = root_frame(p.d, p.robot);
  mj_step(p.m, p.d);
  ++p.step;
  check_warnings(p.d, p.d->time);
  for (MotorJoint& wheel : p.wheels) {
    wheel.torque -=
        p.m->dof_damping[wheel.joint.dof] * wheel.joint.sign * p.d->qvel[wheel.joint.dof];
  }
  p.read_state(axle_state(p.d, p.robot, solved));
}

const PlantState& MujocoPlant::state() const { return impl_->state; }

}  // namespace wmr
