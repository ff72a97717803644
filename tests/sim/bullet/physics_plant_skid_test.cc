// Tests that the physics robot starts to skid on a circle where friction can no longer supply the
// centripetal force.

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tests/sim/bullet/physics_test_support.h"

namespace wmr {
namespace {

using physics_test::kGravity;

// The robot as a rigid body for the skid model: mass, COM ahead of the axle and height
// above the ground, from the built model (the URDF's masses, not a simulation outcome).
struct RigidRobot {
  double mass;        // m [kg]
  double com_ahead;   // d [m]
  double com_height;  // h [m]
  double track;       // b [m]
  double caster_x;    // x_c: caster contact ahead of the axle [m]
};

RigidRobot rigid_robot(const PhysicsPlant& plant) {
  const btMultiBody& body = plant.robot().body();
  double mass = body.getBaseMass();
  btVector3 moment = body.getBasePos() * body.getBaseMass();
  for (int i = 0; i < body.getNumLinks(); ++i) {
    mass += body.getLinkMass(i);
    moment += body.localPosToWorld(i, btVector3(0, 0, 0)) * body.getLinkMass(i);
  }
  const btVector3 com = moment / mass;  // the robot stands at the origin, heading +x
  return {mass, com.x(), com.z(), 0.504, 0.35 - 0.03};
}

// Steady turn of the axle centre on radius R at speed v (yaw rate w = v / R), left turn,
// in the body frame (x forward, y left, z up, origin on the ground under the axle
// centre; turn centre at (0, R)). Bodies: drive wheels at (0, +-b/2) with ground forces
// (Fx_i, Fy_i, N_i); an ideal swivel caster at (x_c, 0) that carries only N_c (a caster
// that trails its velocity transmits no horizontal force). The COM (d, 0, h) moves on a
// circle about (0, R): its acceleration is w^2 (-d, R, 0). D'Alembert, forces and
// moments about the origin, a = w^2 R = v^2 / R:
//   x force:   Fx_l + Fx_r = -m w^2 d
//   y force:   Fy_l + Fy_r =  m a
//   roll:      N_r - N_l   =  2 m a h / b                (load moves to the outer wheel)
//   pitch:     N_c         =  m d (g + w^2 h) / x_c
//   yaw:       Fx_r - Fx_l =  2 m a d / b                (the lateral force acts d behind
//                                                        the COM; the wheels' differential
//                                                        traction balances that moment)
//   vertical:  N_l + N_r   =  m g - N_c
// Each wheel's Coulomb cone allows |Fy_i| <= sqrt((mu N_i)^2 - Fx_i^2). Skid starts when
// the demanded m a exceeds the sum of both allowances. Neglected: wheel spin inertia
// (gyroscopic roll moment 2 I_w w_wheel w, ~2 N m against m a h ~ 8 N m; it moves load
// outward and so changes the sum little) and solver compliance.
//
// Cruder models, for comparison: the whole weight, a = mu g (ignores that the caster
// carries 44 % of the load and no lateral force); the drive wheels' share only,
// a = mu g (1 - d / x_c) (ignores the yaw balance and load transfer).
double predicted_skid_acceleration(const RigidRobot& robot, double mu, double radius) {
  const auto margin = [&](double a) {
    const double w2 = a / radius;
    const double m = robot.mass;
    const double n_c = m * robot.com_ahead * (kGravity + w2 * robot.com_height) / robot.caster_x;
    const double n_sum = m * kGravity - n_c;
    const double n_diff = 2.0 * m * a * robot.com_height / robot.track;
    const double fx_sum = -m * w2 * robot.com_ahead;
    const double fx_diff = 2.0 * m * a * robot.com_ahead / robot.track;
    const double n_l = 0.5 * (n_sum - n_diff), n_r = 0.5 * (n_sum + n_diff);
    const double fx_l = 0.5 * (fx_sum - fx_diff), fx_r = 0.5 * (fx_sum + fx_diff);
    const auto allowance = [&](double n, double fx) {
      return std::sqrt(std::max(0.0, mu * mu * n * n - fx * fx));
    };
    return allowance(n_l, fx_l) + allowance(n_r, fx_r) - m * a;
  };
  double low = 0.0, high = mu * kGravity;  // margin(low) > 0 > margin(high)
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (low + high);
    (margin(mid) > 0.0 ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

struct SkidOnset {
  double speed;                 // axle speed when side-slip starts [m/s]
  double lateral_acceleration;  // v w then [m/s^2]
};

// Holds wheel-speed set-points for radius R while the speed ramps slowly (0.05 m/s^2, so
// the longitudinal force, m * 0.05 = 1.7 N, is negligible). The motors get 48 V and
// 40 A of head-room so that friction, not the motor, limits the turn. Onset: the first
// |v_lat| above 5 mm/s (before it, solver compliance leaves ~1 mm/s), looked for after
// the first second, in which the caster wheel spins up from rest.
SkidOnset measure_onset(PhysicsPlant& plant, double radius, double start_speed) {
  const double r = 0.085, b = 0.504, ramp = 0.05;
  while (plant.time() < 60.0) {
    const double v = start_speed + ramp * plant.time();
    const double w = v / radius;
    plant.set_wheel_speed_setpoints({(v - w * b / 2) / r, (v + w * b / 2) / r});
    plant.step();
    const PlantState& s = plant.state();
    if (plant.time() > 1.0 && std::abs(s.v_lat) > 0.005) return {s.v, s.v * s.w};
  }
  ADD_FAILURE() << "no skid within 60 s";
  return {0.0, 0.0};
}

class PhysicsSkidTest : public testing::TestWithParam<std::pair<double, double>> {};

TEST_P(PhysicsSkidTest, OnsetMatchesTheFrictionConeModel) {
  const auto [mu, radius] = GetParam();
  PhysicsPlantConfig config = physics_test::paper_plant_config(mu);
  config.motors.supply_voltage = 48.0;
  config.motors.current_limit = 40.0;
  const double start_speed = 0.5 * std::sqrt(0.5 * mu * kGravity * radius);
  config.initial_velocity = {start_speed, start_speed / radius};
  PhysicsPlant plant(config);
  const RigidRobot robot = rigid_robot(plant);
  const double predicted = predicted_skid_acceleration(robot, mu, radius);
  const SkidOnset onset = measure_onset(plant, radius, start_speed);
  const double v2_over_r = onset.speed * onset.speed / radius;
  std::printf(
      "mu %.2f R %.1f m: predicted a %.3f m/s^2 (whole weight %.3f, drive share %.3f); "
      "measured v^2/R %.3f, v w %.3f at v %.3f m/s\n",
      mu, radius, predicted, mu * kGravity,
      mu * kGravity * (1.0 - robot.com_ahead / robot.caster_x), v2_over_r,
      onset.lateral_acceleration, onset.speed);
  RecordProperty("predicted_mps2", std::to_string(predicted));
  RecordProperty("measured_v2_over_r_mps2", std::to_string(v2_over_r));
  EXPECT_NEAR(v2_over_r, predicted, 0.15 * predicted);
  EXPECT_NEAR(onset.lateral_acceleration, predicted, 0.15 * predicted);
}

INSTANTIATE_TEST_SUITE_P(FrictionAndRadius, PhysicsSkidTest,
                         testing::Values(std::make_pair(0.3, 1.0), std::make_pair(0.5, 2.0)));

}  // namespace
}  // namespace wmr
