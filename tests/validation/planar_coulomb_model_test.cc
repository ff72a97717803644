// Tests the planar Coulomb reference model against closed-form rigid-body friction physics.
#include "tests/validation/planar_coulomb_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

namespace wmr::validation {
namespace {

constexpr double kG = 9.81;  // [m/s^2]
constexpr double kDeg = std::numbers::pi / 180.0;

// Tolerances: each is the acceptance limit for the physics it checks; the value measured
// when the test was written is noted beside each check, at least 10x below its limit but
// for the creep, 4x below: eps sets the creep (2e-8 m), the limit keeps it that small.
constexpr double kRateTolerance = 0.005;        // relative: deceleration, magnitude of F
constexpr double kAngleTolerance = 0.1 * kDeg;  // direction of F [rad]
constexpr double kLoadTolerance = 0.01;         // relative: normal forces, track ratio
constexpr double kCircleTolerance = 1e-3;       // [m]
constexpr double kLateralTolerance = 1e-3;      // [m/s]
constexpr double kCreepTolerance = 1e-7;        // [m] over 1 s (eps = 1e-8 m/s creeps 2e-8 m)
constexpr double kConvergenceTolerance = 1e-3;  // [m] change of the final position

// The paper robot (robots/paper_wmr): axle centre as reference, COM 0.14 m ahead of it
// and 0.171 m above the ground, caster contact 0.32 m ahead. See planar_robots.cc for the
// arithmetic.
PlanarRobot paper_robot(double mu) {
  PlanarRobot robot;
  robot.mass = 34.0;
  robot.yaw_inertia = 4.2236;
  robot.com_x = 0.14;
  robot.com_height = 0.171324;
  robot.mu = mu;
  robot.gravity = kG;
  robot.wheels = {{0.0, 0.252, 0.085, WheelSide::kLeft}, {0.0, -0.252, 0.085, WheelSide::kRight}};
  robot.casters = {{0.32, 0.0}};
  return robot;
}

// A four-wheel skid steer with its COM at the body centre: wheelbase L, track B.
PlanarRobot skid_steer(double mu, double wheelbase, double track, double com_height) {
  PlanarRobot robot;
  robot.mass = 15.2;
  robot.yaw_inertia = 0.55;
  robot.com_height = com_height;
  robot.mu = mu;
  robot.gravity = kG;
  const double x = wheelbase / 2;
  const double y = track / 2;
  robot.wheels = {{x, y, 0.1, WheelSide::kLeft},
                  {-x, y, 0.1, WheelSide::kLeft},
                  {x, -y, 0.1, WheelSide::kRight},
                  {-x, -y, 0.1, WheelSide::kRight}};
  return robot;
}

Eigen::Vector2d in_world(const PlanarCoulombModel& model, const Eigen::Vector2d& body) {
  const double c = std::cos(model.pose().theta);
  const double s = std::sin(model.pose().theta);
  return {c * body.x() - s * body.y(), s * body.x() + c * body.y()};
}

double angle_between(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::atan2(std::abs(a.x() * b.y() - a.y() * b.x()), a.dot(b));
}

void run(PlanarCoulombModel& model, double duration, double dt, double left, double right) {
  const int steps = static_cast<int>(std::lround(duration / dt));
  for (int i = 0; i < steps; ++i) model.step(dt, left, right);
}

TEST(PlanarCoulombModel, LockedWheelsDecelerateAtMuG) {
  // Every support is a wheel, and with w = 0 every contact slips at the COM's velocity,
  // so the friction sums to -mu (sum N) v/|v| = -mu m g v/|v| whatever the load split:
  // |v| = v0 - mu g t until it stops at t = v0 / (mu g), after x = v0^2 / (2 mu g). The
  // moment sum d_i x F_i = -(mu/|v|) (sum N_i d_i) x v = (mu h m/|v|) a x v = 0 (a || v)
  // keeps w = 0. Checked along the body axis and diagonally at a heading of 137 deg.
  const double mu = 0.5;
  const double v0 = 3.0;
  const double dt = 1e-4;
  struct Case {
    double heading, v, v_lat;
  };
  for (const Case& c : {Case{0.0, 3.0, 0.0}, Case{137.0 * kDeg, 2.4, 1.8}}) {
    SCOPED_TRACE(c.heading);
    PlanarCoulombModel model(skid_steer(mu, 0.24, 0.44, 0.124), {0.0, 0.0, c.heading},
                             {c.v, c.v_lat, 0.0});
    run(model, 0.4, dt, 0.0, 0.0);
    const PlanarVelocity v = model.velocity();
    const double deceleration = (v0 - std::hypot(v.v, v.v_lat)) / 0.4;
    EXPECT_NEAR(deceleration / (mu * kG), 1.0, kRateTolerance);  // measured 1.3e-13
    EXPECT_NEAR(v.w, 0.0, 1e-12);                                // measured 9e-16 rad/s
    run(model, 0.6, dt, 0.0, 0.0);                               // stops at 0.612 s
    const PlanarPose stopped = model.pose();
    const double distance = std::hypot(stopped.x, stopped.y);
    // Backward Euler shortens it by about v0 dt / 2 = 1.5e-4 m (1.6e-4 relative).
    EXPECT_NEAR(distance / (v0 * v0 / (2 * mu * kG)), 1.0, kRateTolerance);  // measured 1.6e-4
    // Along the initial world direction of travel.
    const double travel = c.heading + std::atan2(c.v_lat, c.v);
    EXPECT_NEAR(std::atan2(stopped.y, stopped.x), travel, kAngleTolerance);
    // Stopped, it stays put: no creep.
    run(model, 1.0, dt, 0.0, 0.0);
    EXPECT_NEAR(model.pose().x, stopped.x, 1e-9);
    EXPECT_NEAR(model.pose().y, stopped.y, 1e-9);
  }
}

TEST(PlanarCoulombModel, FrictionOpposesTheSlipAtAnyHeading) {
  // Isotropic Coulomb: a sliding contact's friction is -mu N s/|s| in any frame. One short
  // step from a sliding state, per body heading, for slips sideways (0, 0.8), diagonal
  // (0.6, 0.6) with locked wheels, and diagonal (1.0 - 1.6, 0.5) with the wheels spinning
  // at r omega = 1.6 m/s. Before any acceleration the loads are static: with the caster
  // 0.32 m ahead of the axle and the COM 0.14 m ahead, N_wheel = m g (1 - 0.14/0.32)/2.
  const double mu = 0.3;
  const double static_wheel_load = 34.0 * kG * (1.0 - 0.14 / 0.32) / 2.0;
  const double r = 0.085;
  struct Case {
    double v, v_lat, rolling;
  };
  const std::vector<Case> cases{{0.0, 0.8, 0.0}, {0.6, 0.6, 0.0}, {1.0, 0.5, 1.6}};
  for (const double heading_deg : {0.0, 30.0, 45.0, 90.0, 137.0}) {
    for (const Case& c : cases) {
      SCOPED_TRACE(testing::Message() << heading_deg << " deg, v " << c.v << ", v_lat " << c.v_lat
                                      << ", rolling " << c.rolling);
      const double heading = heading_deg * kDeg;
      PlanarCoulombModel model(paper_robot(mu), {1.0, -2.0, heading}, {c.v, c.v_lat, 0.0});
      // After dt = 1e-5 s the yaw rate (from the COM ahead of the axle) is ~6e-5 rad/s,
      // turning the slip by ~1e-3 deg: the imposed slip is still the slip.
      model.step(1e-5, c.rolling / r, c.rolling / r);
      const double c0 = std::cos(heading);
      const double s0 = std::sin(heading);
      const Eigen::Vector2d body_slip(c.v - c.rolling, c.v_lat);
      const Eigen::Vector2d imposed(c0 * body_slip.x() - s0 * body_slip.y(),
                                    s0 * body_slip.x() + c0 * body_slip.y());
      for (const WheelContact& wheel : model.wheels()) {
        EXPECT_NEAR(wheel.normal_force / static_wheel_load, 1.0, 1e-9);
        const Eigen::Vector2d force = in_world(model, wheel.friction_force);
        const Eigen::Vector2d slip = in_world(model, wheel.slip_velocity);
        EXPECT_LT(angle_between(-force, slip), kAngleTolerance);     // measured 2e-16 rad
        EXPECT_LT(angle_between(-force, imposed), kAngleTolerance);  // measured 6e-6 rad
        EXPECT_NEAR(force.norm() / (mu * wheel.normal_force), 1.0, kRateTolerance);  // 2e-16
      }
    }
  }
}

// The kinematic circle of (v, w) from the origin heading +x: centre (0, v/w).
Eigen::Vector2d circle_point(double v, double w, double t) {
  return {v / w * std::sin(w * t), v / w * (1.0 - std::cos(w * t))};
}

TEST(PlanarCoulombModel, RollingWithoutSlipFollowsTheKinematicCircle) {
  // On high friction the wheels hold: each contact rolls at r omega with no side slip, so
  // the axle centre follows v = r (wR + wL)/2 = 1 m/s, w = r (wR - wL)/b = 1 rad/s, the
  // circle of radius v/w = 1 m: x = sin t, y = 1 - cos t, heading t. The friction this
  // needs (m a_c = 34 N, a_c = w x v_c) is 0.2 of the mu N = 187 N the wheels can give.
  const double r = 0.085;
  const double b = 0.504;
  const double v = 1.0;
  const double w = 1.0;
  const double left = (v - w * b / 2) / r;
  const double right = (v + w * b / 2) / r;
  PlanarCoulombModel model(paper_robot(1.0), {0.0, 0.0, 0.0}, {v, 0.0, w});
  double max_lateral = 0.0;
  double max_slip = 0.0;
  const double dt = 1e-4;
  for (int i = 0; i < 60000; ++i) {
    model.step(dt, left, right);
    max_lateral = std::max(max_lateral, std::abs(model.velocity().v_lat));
    for (const WheelContact& wheel : model.wheels()) {
      max_slip = std::max(max_slip, wheel.slip_velocity.norm());
    }
  }
  const Eigen::Vector2d expected = circle_point(v, w, 6.0);
  const double off = std::hypot(model.pose().x - expected.x(), model.pose().y - expected.y());
  EXPECT_LT(off, kCircleTolerance);            // measured 2.8e-8 m
  EXPECT_NEAR(model.pose().theta, 6.0, 1e-6);  // measured 2.6e-8 rad
  EXPECT_LT(max_lateral, kLateralTolerance);   // measured 1.9e-9 m/s
  EXPECT_LT(max_slip, 1e-6);                   // sticking: measured 2.4e-9 m/s
}

// The largest forward acceleration the paper robot's drive wheels can hold: traction
// m a = mu (N_l + N_r), where accelerating moves load off the front caster,
// N_c x_c = m (g c_x - h a), so a_max = mu g (1 - c_x/x_c) / (1 - mu h/x_c).
double traction_limit(double mu) {
  return mu * kG * (1.0 - 0.14 / 0.32) / (1.0 - mu * 0.171324 / 0.32);
}

TEST(PlanarCoulombModel, StickingBelowTheTractionLimitDoesNotCreep) {
  // Wheel speeds ramping at 0.9 a_max / r: the contacts stick (friction at 0.9 of mu N),
  // so the axle travels exactly the distance the wheels roll, sum r omega_k dt. Exact
  // Coulomb gives no creep at all; the regularised law creeps at eps phi/sqrt(1 - phi^2)
  // = 2.1e-8 m/s at phi = 0.9, 2e-8 m in 1 s.
  const double mu = 0.3;
  const double r = 0.085;
  const double a = 0.9 * traction_limit(mu);
  const double dt = 1e-4;
  PlanarCoulombModel model(paper_robot(mu), {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0});
  double rolled = 0.0;
  for (int k = 1; k <= 10000; ++k) {
    const double omega = a * k * dt / r;
    model.step(dt, omega, omega);
    rolled += r * omega * dt;
  }
  // Measured 2.4e-8 m: the regularised creep (the first step, on static loads, also
  // slips 1e-9 m before the load moves onto the wheels).
  EXPECT_NEAR(model.pose().x, rolled, kCreepTolerance);
  EXPECT_NEAR(model.velocity().v / a, 1.0, 1e-6);  // measured 1.3e-8
}

TEST(PlanarCoulombModel, AboveTheTractionLimitTheRobotAcceleratesAtTheLimit) {
  // Wheel speeds ramping at 1.1 a_max / r: the wheels spin ahead and slide, friction is
  // mu N along x, and the robot accelerates at a_max (the limit's own derivation).
  const double mu = 0.3;
  const double r = 0.085;
  const double a_max = traction_limit(mu);
  const double dt = 1e-4;
  PlanarCoulombModel model(paper_robot(mu), {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0});
  double v_at_half = 0.0;
  for (int k = 1; k <= 10000; ++k) {
    const double omega = 1.1 * a_max * k * dt / r;
    model.step(dt, omega, omega);
    if (k == 5000) v_at_half = model.velocity().v;
  }
  const double measured = (model.velocity().v - v_at_half) / 0.5;
  EXPECT_NEAR(measured / a_max, 1.0, kRateTolerance);     // measured 5.5e-13
  EXPECT_LT(model.wheels()[0].slip_velocity.x(), -0.05);  // the wheel spins ahead of the ground
}

TEST(PlanarCoulombModel, LoadTransferFollowsTheMomentBalance) {
  // Paper robot, supports: wheels at x = 0 (y = +-0.252), caster at x_c = 0.32; COM at
  // c_x = 0.14, height h. Moments about the axle line: N_c x_c = m (g c_x - h a_x), and
  // N_l + N_r = m g - N_c; sideways, 0.252 (N_l - N_r) = -h m a_y.
  const double m = 34.0;
  const double h = 0.171324;
  const double r = 0.085;
  const double dt = 1e-4;
  const auto caster_load = [&](double a_x) { return m * (kG * 0.14 - h * a_x) / 0.32; };

  {
    SCOPED_TRACE("accelerating at 1.2 m/s^2, wheels holding");
    const double a = 1.2;
    PlanarCoulombModel model(paper_robot(0.8), {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0});
    for (int k = 1; k <= 5000; ++k) model.step(dt, a * k * dt / r, a * k * dt / r);
    const double n_c = caster_load(a);  // 109.5 N (static 145.9 N)
    EXPECT_NEAR(model.caster_normal_forces()[0] / n_c, 1.0, kLoadTolerance);  // measured 2.6e-10
    for (const WheelContact& wheel : model.wheels()) {
      EXPECT_NEAR(wheel.normal_force / ((m * kG - n_c) / 2), 1.0, kLoadTolerance);
    }
  }
  {
    // Sliding on locked wheels, friction mu (N_l + N_r) = m d brakes at d, and braking
    // moves load onto the frictionless caster: N_c x_c = m (g c_x + h d), so
    // d = mu g (1 - c_x/x_c) / (1 + mu h/x_c) = 1.426 m/s^2 at mu = 0.3.
    SCOPED_TRACE("braking on locked wheels");
    const double mu = 0.3;
    const double d = mu * kG * (1.0 - 0.14 / 0.32) / (1.0 + mu * h / 0.32);
    PlanarCoulombModel model(paper_robot(mu), {0.0, 0.0, 0.0}, {2.0, 0.0, 0.0});
    run(model, 0.2, dt, 0.0, 0.0);
    const double v1 = model.velocity().v;
    run(model, 0.5, dt, 0.0, 0.0);
    EXPECT_NEAR((v1 - model.velocity().v) / 0.5 / d, 1.0, kRateTolerance);  // measured 5.8e-13
    const double n_c = caster_load(-d);
    EXPECT_NEAR(model.caster_normal_forces()[0] / n_c, 1.0, kLoadTolerance);
    EXPECT_NEAR(model.wheels()[0].normal_force / ((m * kG - n_c) / 2), 1.0, kLoadTolerance);
    EXPECT_NEAR(model.velocity().w, 0.0, 1e-12);
  }
  {
    // Rolling on the 1 m circle at v = w = 1: a_c = w e_z x v_c with v_c = (v, w c_x), so
    // a_c = (-w^2 c_x, w v): N_r - N_l = h m w v / 0.252 = 23.1 N to the outer wheel,
    // N_c = m c_x (g + h w^2) / x_c.
    SCOPED_TRACE("on the circle");
    const double b = 0.504;
    PlanarCoulombModel model(paper_robot(1.0), {0.0, 0.0, 0.0}, {1.0, 0.0, 1.0});
    run(model, 1.0, dt, (1.0 - b / 2) / r, (1.0 + b / 2) / r);
    const double shift = h * m / 0.252;
    const double n_c = m * 0.14 * (kG + h) / 0.32;
    const std::vector<WheelContact>& wheels = model.wheels();
    // Measured 7e-6 and 6e-6: a step's acceleration is its chord's, turned w dt/2 back.
    EXPECT_NEAR((wheels[1].normal_force - wheels[0].normal_force) / shift, 1.0, kLoadTolerance);
    EXPECT_NEAR(model.caster_normal_forces()[0] / n_c, 1.0, kLoadTolerance);
    EXPECT_NEAR(wheels[0].normal_force + wheels[1].normal_force + model.caster_normal_forces()[0],
                m * kG, 1e-9);
  }
}

TEST(PlanarCoulombModel, WheelSpinMomentumMovesLoadLikeTheBalanceSays) {
  // Wheels of spin inertia I_w carry L = I_w (omega_l + omega_r) along body y. The ground
  // supplies its change dL/dt (pitch) and the turning of it with the body, w e_z x L e_y
  // = -w L e_x (roll): sum N d_x = -h m a_x - dL/dt, sum N d_y = -h m a_y - w L.
  const double m = 34.0;
  const double h = 0.171324;
  const double r = 0.085;
  const double b = 0.504;
  const double spin_inertia = 0.08;  // robots/paper_wmr: rotor and gearbox reflected
  const double dt = 1e-4;
  PlanarRobot robot = paper_robot(1.0);
  for (DriveWheel& wheel : robot.wheels) wheel.spin_inertia = spin_inertia;
  {
    // Spinning up at a = 1.2 m/s^2: N_c x_c = m (g c_x - h a) - 2 I_w a / r, 7.1 N less
    // on the caster than the 109.5 N without spin inertia.
    SCOPED_TRACE("accelerating");
    const double a = 1.2;
    PlanarCoulombModel model(robot, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0});
    for (int k = 1; k <= 5000; ++k) model.step(dt, a * k * dt / r, a * k * dt / r);
    const double n_c = (m * (kG * 0.14 - h * a) - 2 * spin_inertia * a / r) / 0.32;
    EXPECT_NEAR(model.caster_normal_forces()[0] / n_c, 1.0, kLoadTolerance);  // measured 2.1e-9
  }
  {
    // On the 1 m circle at v = w = 1: 0.252 (N_r - N_l) = h m w v + w L, the gyroscopic
    // part w L / 0.252 = 0.08 (8.80 + 14.73) / 0.252 = 7.5 N on top of 23.1 N.
    SCOPED_TRACE("on the circle");
    const double left = (1.0 - b / 2) / r;
    const double right = (1.0 + b / 2) / r;
    PlanarCoulombModel model(robot, {0.0, 0.0, 0.0}, {1.0, 0.0, 1.0});
    run(model, 1.0, dt, left, right);
    const double shift = (h * m + spin_inertia * (left + right)) / 0.252;
    const std::vector<WheelContact>& wheels = model.wheels();
    EXPECT_NEAR((wheels[1].normal_force - wheels[0].normal_force) / shift, 1.0,
                kLoadTolerance);  // measured 5.3e-6
  }
}

TEST(PlanarCoulombModel, SkidSteerSpinHasTheEffectiveTrackOfCoulombFriction) {
  // Spin in place under wheel speeds (-omega, +omega), even load, contacts at
  // p = (+-L/2, +-B/2) from the centre, which stays still by symmetry. Each contact slips
  // at s = W e_z x p - r omega_side e_x, W the yaw rate, and its friction
  // F = -mu N s/|s| gives the moment p x F = -(mu N/|s|) (p x s). With
  // p x s = p_x s_y - p_y s_x = W (p_x^2 + p_y^2) + p_y r omega_side, and
  // p_y omega_side = -B omega/2 on all four wheels (left: p_y = B/2, omega_side = -omega;
  // right: p_y = -B/2, omega_side = +omega), every wheel gives the same moment, so the
  // steady spin, with zero total moment, needs p x s = 0: each slip parallel to its
  // contact's position vector, W (L^2 + B^2)/4 = B r omega/2. Hence
  //   chi = r (omega_R - omega_L) / (B W) = 2 r omega / (B W) = (L^2 + B^2)/B^2
  //       = 1 + (L/B)^2.
  // The spin converges at a rate 4 mu N |p| B/(I W L), about 50 /s here: 3 s is plenty.
  const double r = 0.1;
  const double omega = 5.0;
  struct Geometry {
    double wheelbase, track;
  };
  for (const Geometry& g : {Geometry{0.24, 0.44}, Geometry{0.30, 0.36}}) {
    SCOPED_TRACE(testing::Message() << "L " << g.wheelbase << ", B " << g.track);
    PlanarCoulombModel model(skid_steer(0.8, g.wheelbase, g.track, 0.0), {0.0, 0.0, 0.3},
                             {0.0, 0.0, 0.0});
    run(model, 3.0, 1e-4, -omega, omega);
    const double chi = 2.0 * r * omega / (g.track * model.velocity().w);
    const double expected = 1.0 + std::pow(g.wheelbase / g.track, 2);  // 1.298, 1.694
    EXPECT_NEAR(chi / expected, 1.0, kLoadTolerance);                  // measured 1.8e-14
    EXPECT_NEAR(model.pose().x, 0.0, 1e-9);
    EXPECT_NEAR(model.pose().y, 0.0, 1e-9);
    for (const WheelContact& wheel : model.wheels()) {
      EXPECT_NEAR(wheel.normal_force / (15.2 * kG / 4), 1.0, 1e-9);
    }
  }
}

TEST(PlanarCoulombModel, LockedWheelsSlideWithMuAlongAndMu2Across) {
  // Friction ellipse mu along the wheels, mu2 = a mu across them. Locked wheels sliding
  // along the body (slip (v, 0)) feel F = -mu N e_x: the robot decelerates at mu g; sliding
  // across it (slip (0, v)), F = -mu N a^2 v / (a v) e_y = -a mu N e_y: at a mu g.
  // Obliquely, at slip s = (c, s') |s|, maximum dissipation gives F = -mu N A^2 s / |A s|:
  // a deceleration along the slip of mu g (c^2 + a^2 s'^2) / sqrt(c^2 + a^2 s'^2) at the
  // first instant, and a force turned from -s towards the wheels' rolling direction.
  const double mu = 0.6, a = 0.4, dt = 1e-4;
  struct Case {
    double v, v_lat, expected_ratio;  // deceleration / (mu g) at the start
  };
  const double c = std::cos(30.0 * kDeg), sn = std::sin(30.0 * kDeg);
  const double oblique = (c * c + a * a * sn * sn) / std::sqrt(c * c + a * a * sn * sn);
  for (const Case& k : {Case{3.0, 0.0, 1.0}, Case{0.0, 3.0, a}, Case{3.0 * c, 3.0 * sn, oblique}}) {
    SCOPED_TRACE(testing::Message() << "v " << k.v << ", v_lat " << k.v_lat);
    PlanarRobot robot = skid_steer(mu, 0.24, 0.44, 0.0);
    robot.lateral_ratio = a;
    PlanarCoulombModel model(robot, {0.0, 0.0, 0.0}, {k.v, k.v_lat, 0.0});
    model.step(dt, 0.0, 0.0);
    Eigen::Vector2d force = Eigen::Vector2d::Zero();
    for (const WheelContact& wheel : model.wheels()) force += wheel.friction_force;
    const Eigen::Vector2d along = Eigen::Vector2d(k.v, k.v_lat).normalized();
    EXPECT_NEAR(-force.dot(along) / (robot.mass * mu * kG), k.expected_ratio, kRateTolerance);
    // The force's direction: A^2 s, i.e. (c, a^2 s') for the oblique case.
    const Eigen::Vector2d direction(along.x(), a * a * along.y());
    EXPECT_NEAR(angle_between(-force, direction), 0.0, kAngleTolerance);
  }
}

TEST(PlanarCoulombModel, SkidSteerSpinWithLowerLateralFrictionHasTheShorterEffectiveTrack) {
  // As below with the ellipse F = -mu N A^2 s / |A s|, A = diag(1, a): the moment
  // p x F = -(mu N / |A s|) (p_x a^2 s_y - p_y s_x), and with s = (-W p_y - r omega_side,
  // W p_x) the steady spin needs W (a^2 p_x^2 + p_y^2) + p_y r omega_side = 0 on every
  // wheel: W (a^2 L^2 + B^2) / 4 = B r omega / 2, hence
  //   chi = 2 r omega / (B W) = 1 + a^2 (L/B)^2   (a = 1: the isotropic 1 + (L/B)^2).
  const double r = 0.1, omega = 5.0, wheelbase = 0.30, track = 0.36;
  for (const double a : {0.5, 0.25}) {
    SCOPED_TRACE(a);
    PlanarRobot robot = skid_steer(0.8, wheelbase, track, 0.0);
    robot.lateral_ratio = a;
    PlanarCoulombModel model(robot, {0.0, 0.0, 0.3}, {0.0, 0.0, 0.0});
    run(model, 3.0, 1e-4, -omega, omega);
    const double chi = 2.0 * r * omega / (track * model.velocity().w);
    const double expected = 1.0 + a * a * std::pow(wheelbase / track, 2);  // 1.174, 1.043
    EXPECT_NEAR(chi / expected, 1.0, kLoadTolerance);
  }
}

// The paper robot driven with the wheel speeds of (1.5 m/s, 1.5 rad/s) on mu = 0.3, as in
// scenarios/high_speed_circle.yaml: it needs v w = 2.25 m/s^2 and skids out.
PlanarPose high_speed_skid(double dt, double eps, double heading) {
  PlanarRobot robot = paper_robot(0.3);
  robot.slip_regularisation = eps;
  const double r = 0.085;
  const double b = 0.504;
  PlanarCoulombModel model(robot, {0.0, 0.0, heading}, {1.5, 0.0, 1.5});
  run(model, 12.0, dt, (1.5 - 1.5 * b / 2) / r, (1.5 + 1.5 * b / 2) / r);
  return model.pose();
}

TEST(PlanarCoulombModel, HighSpeedSkidConvergesInTheStep) {
  // First order in dt: the final position moves less than 1 mm when dt and eps halve,
  // and about half as much as it moved from the doubled step.
  const PlanarPose coarse = high_speed_skid(2e-4, 2e-8, 0.0);
  const PlanarPose nominal = high_speed_skid(1e-4, 1e-8, 0.0);
  const PlanarPose fine = high_speed_skid(5e-5, 5e-9, 0.0);
  const double change = std::hypot(fine.x - nominal.x, fine.y - nominal.y);
  const double coarse_change = std::hypot(nominal.x - coarse.x, nominal.y - coarse.y);
  EXPECT_LT(change, kConvergenceTolerance);       // measured 1.85e-4 m
  EXPECT_NEAR(change / coarse_change, 0.5, 0.1);  // measured 0.500
  // The robot did skid: 0.43 m off the 1 m kinematic circle after 12 s.
  EXPECT_GT(std::hypot(nominal.x, nominal.y - 1.0) - 1.0, 0.3);
}

TEST(PlanarCoulombModel, AWholeRunIsIndependentOfTheStartHeading) {
  // The same skid started at 137 deg is the 0 deg run turned by 137 deg about the start.
  const double heading = 137.0 * kDeg;
  const PlanarPose straight = high_speed_skid(1e-4, 1e-8, 0.0);
  const PlanarPose turned = high_speed_skid(1e-4, 1e-8, heading);
  const double c = std::cos(heading);
  const double s = std::sin(heading);
  // Measured 1.5e-12 m and 6e-13 rad.
  EXPECT_NEAR(turned.x, c * straight.x - s * straight.y, 1e-9);
  EXPECT_NEAR(turned.y, s * straight.x + c * straight.y, 1e-9);
  EXPECT_NEAR(turned.theta, straight.theta + heading, 1e-9);
}

TEST(PlanarCoulombModel, CoarseStepsStayStable) {
  // The implicit step has no stability bound on dt: at dt = 10 ms (100 times the usual)
  // a locked skid steer still loses exactly mu g dt of speed a step, and the rolling
  // circle, held by the sticking contacts and moved along exact arcs, is still exact.
  const double dt = 0.01;
  {
    PlanarCoulombModel model(skid_steer(0.5, 0.24, 0.44, 0.124), {0.0, 0.0, 0.0}, {3.0, 0.0, 0.0});
    run(model, 0.4, dt, 0.0, 0.0);
    EXPECT_NEAR((3.0 - model.velocity().v) / 0.4 / (0.5 * kG), 1.0, kRateTolerance);  // 2e-15
    run(model, 1.6, dt, 0.0, 0.0);
    EXPECT_NEAR(model.velocity().v, 0.0, 1e-9);  // measured 0
  }
  {
    const double r = 0.085;
    const double b = 0.504;
    PlanarCoulombModel model(paper_robot(1.0), {0.0, 0.0, 0.0}, {1.0, 0.0, 1.0});
    run(model, 6.0, dt, (1.0 - b / 2) / r, (1.0 + b / 2) / r);
    const Eigen::Vector2d expected = circle_point(1.0, 1.0, 6.0);
    EXPECT_LT(std::hypot(model.pose().x - expected.x(), model.pose().y - expected.y()),
              kCircleTolerance);  // measured 2.8e-8 m
  }
}

TEST(PlanarCoulombModel, RejectsBadParameters) {
  const auto make = [](PlanarRobot robot) {
    return PlanarCoulombModel(robot, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0});
  };
  const auto expect_message = [&](const PlanarRobot& robot, const std::string& pattern) {
    try {
      make(robot);
      ADD_FAILURE() << "no throw, expected " << pattern;
    } catch (const std::invalid_argument& e) {
      EXPECT_TRUE(std::regex_match(e.what(), std::regex(pattern))) << e.what();
    }
  };
  PlanarRobot robot = paper_robot(0.3);
  robot.mass = -2.0;
  expect_message(robot, "planar Coulomb model: mass must be > 0 \\(got -2\\)");
  robot = paper_robot(0.3);
  robot.mu = std::nan("");
  expect_message(robot, "planar Coulomb model: mu must be finite \\(got nan\\)");
  robot = paper_robot(0.3);
  robot.wheels[1].radius = 0.0;
  expect_message(robot, "planar Coulomb model: wheel 1 radius must be > 0 \\(got 0\\)");
  robot = paper_robot(0.3);
  robot.casters.clear();
  expect_message(robot,
                 "planar Coulomb model: needs at least 3 support points, wheels and casters "
                 "\\(got 2\\)");
  robot = paper_robot(0.3);
  robot.casters = {{0.32, 0.0}, {0.64, 0.0}};  // with the wheel: all on the x axis
  robot.wheels = {{0.0, 0.0, 0.085, WheelSide::kLeft}};
  expect_message(robot, "planar Coulomb model: the support points lie on one line");
  robot = paper_robot(0.3);
  robot.com_x = 0.4;  // ahead of the caster: the wheels would have to pull down
  expect_message(robot,
                 "planar Coulomb model: the COM \\(0.4, 0\\) is outside the supports: wheel 0 "
                 "would carry a static load of -[0-9.e+-]+ N");
  PlanarCoulombModel model(paper_robot(0.3), {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0});
  EXPECT_THROW(model.step(0.0, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(model.step(1e-3, std::numeric_limits<double>::infinity(), 1.0),
               std::invalid_argument);
}

}  // namespace
}  // namespace wmr::validation
