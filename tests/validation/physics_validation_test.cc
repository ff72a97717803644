// Validates wmrsim's slip physics against the independent planar Coulomb model: the model
// is driven by the wheel speeds the Bullet robot actually had at every physics step, and
// the two trajectories are compared (a high-speed skid, a braking turn-in, a low-speed
// circle), and a skid steer's effective track against the closed form.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "sim/bullet/caster_mount.h"
#include "sim/bullet/physics_plant.h"
#include "sim/execution/plant_factory.h"
#include "sim/execution/run_execution.h"
#include "sim/robot/robot_model.h"
#include "sim/scenario/scenario_loader.h"
#include "tests/validation/planar_coulomb_model.h"
#include "tests/validation/planar_robots.h"

namespace wmr::validation {
namespace {

const std::filesystem::path kSource = WMRSIM_SOURCE_DIR;
constexpr double kModelStep = 1e-4;  // the planar model's step [s] (its error: 0.4 mm)

/// How far a wmrsim run and the planar model driven by its wheel speeds end up apart.
struct Agreement {
  double rms_distance{0.0};       // [m] over every physics step
  double final_distance{0.0};     // [m]
  double peak_v_lat_wmrsim{0.0};  // [m/s]
  double peak_v_lat_model{0.0};   // [m/s]
  int steps{0};
};

/// Steps the planar model alongside a plant: started from the plant's first state, then at
/// each physics step advanced to the plant's time with the plant's wheel speeds.
class PlanarShadow final : public RunObserver {
 public:
  explicit PlanarShadow(const PlanarRobot& robot) : robot_(robot) {}

  void on_step(const StepRecord& record) override { observe(record.t, *record.plant); }

  void observe(double t, const PlantState& s) {
    if (!model_) {
      model_ = std::make_unique<PlanarCoulombModel>(
          robot_, PlanarPose{s.pose.x, s.pose.y, s.pose.theta}, PlanarVelocity{s.v, s.v_lat, s.w});
      t_ = t;
      return;
    }
    const int substeps = std::max(1, static_cast<int>(std::ceil((t - t_) / kModelStep - 1e-9)));
    for (int i = 0; i < substeps; ++i) {
      model_->step((t - t_) / substeps, s.wheel_w_l, s.wheel_w_r);
    }
    t_ = t;
    const PlanarPose& p = model_->pose();
    const double d = std::hypot(p.x - s.pose.x, p.y - s.pose.y);
    sum_squares_ += d * d;
    a_.final_distance = d;
    a_.peak_v_lat_wmrsim = std::max(a_.peak_v_lat_wmrsim, std::abs(s.v_lat));
    a_.peak_v_lat_model = std::max(a_.peak_v_lat_model, std::abs(model_->velocity().v_lat));
    ++a_.steps;
  }

  Agreement agreement() const {
    Agreement a = a_;
    a.rms_distance = a.steps > 0 ? std::sqrt(sum_squares_ / a.steps) : 0.0;
    return a;
  }

 private:
  PlanarRobot robot_;
  std::unique_ptr<PlanarCoulombModel> model_;
  double t_{0.0};
  double sum_squares_{0.0};
  Agreement a_;
};

/// The paper robot with its caster fixed: an ideal ball caster at the trailing position,
/// the planar model's (a swivel caster's fork carries side force while it realigns: on the
/// skid below it turns the robot 1.4 % faster, 0.27 m in 12 s, in Bullet and MuJoCo alike).
RobotModel paper_robot_on_an_ideal_caster() {
  return load_robot_model(kSource / "tests/data/robots/paper_wmr_ideal_caster.urdf",
                          RobotLoadOptions{});
}

/// The planar model of the paper robot as it stands on its ideal caster's sprung mount
/// (sim/bullet/caster_mount.h): the caster carries N_c = m g c_x / 0.32 = 34 * 9.81 *
/// 0.14 / 0.32 = 145.9 N, 1.96 N of it its own 0.2 kg wheel's weight, so its mount, k =
/// (m g / 3) / 3 mm = 37.06 kN/m, gives q = 143.9 / 37060 = 3.88 mm and the chassis pitches
/// nose down about the axle by p = q / 0.32 = 0.0121 rad (the run settles at 0.0121-0.0123).
/// Every link but the caster wheel turns with it: x += z sin p, z -= x sin p, with z its
/// COM's height above the axle (r = 0.085 m); the COM moves 1.2 mm forward, 1 % more load on
/// the caster, to which the skid's 12 s are sensitive (unpitched: 8 cm RMS apart).
RobotEntry paper_wmr_on_its_caster_mount() {
  constexpr double kAxleHeight = 0.085;  // [m]
  const double pitch = (34.0 * 9.81 * 0.1400003 / 0.32 - 0.2 * 9.81) /
                       (34.0 * 9.81 / 3.0 / kCasterMountDeflection) / 0.32;
  RobotEntry entry = paper_wmr();
  for (Link& link : entry.links) {
    if (std::string(link.name) == "caster_wheel") continue;
    const double x = link.x, z = link.height - kAxleHeight;
    link.x = x * std::cos(pitch) + z * std::sin(pitch);
    link.height = kAxleHeight - x * std::sin(pitch) + z * std::cos(pitch);
  }
  return entry;
}

/// A shipped scenario run closed loop (controller, encoders, motors) with the model alongside.
Agreement run_scenario(const Scenario& scenario, const PlanarRobot& robot) {
  PlanarShadow shadow(robot);
  std::unique_ptr<Simulation> simulation = make_simulation(scenario);
  RunObserver* observers[] = {&shadow};
  const RunResult result = simulation->run(observers);
  EXPECT_NE(result.status, RunStatus::kDiverged) << result.reason;
  return shadow.agreement();
}

void record(const Agreement& a) {
  testing::Test::RecordProperty("rms_distance_m", std::to_string(a.rms_distance));
  testing::Test::RecordProperty("final_distance_m", std::to_string(a.final_distance));
  testing::Test::RecordProperty("peak_v_lat_wmrsim", std::to_string(a.peak_v_lat_wmrsim));
  testing::Test::RecordProperty("peak_v_lat_model", std::to_string(a.peak_v_lat_model));
}

// The high-speed skid (scenarios/high_speed_circle.yaml: 1.5 m/s, 1.5 rad/s, mu 0.3, 12 s):
// the centripetal demand 2.25 m/s^2 exceeds mu g = 2.94 m/s^2 less what the drive wheels
// spend on rolling resistance and the caster's load share, so the robot slides out. The
// model's caster is ideal, so is the run's (a fixed ball caster). Targets: trajectories
// within 5 cm RMS over 12 s (measured 5.3 mm at the end), peak lateral velocities within 10 %.
TEST(PhysicsValidation, HighSpeedSkidFollowsThePlanarCoulombModel) {
  Scenario scenario = load_scenario(kSource / "scenarios/high_speed_circle.yaml");
  scenario.robot = paper_robot_on_an_ideal_caster();
  const Agreement a = run_scenario(scenario, planar_robot(paper_wmr_on_its_caster_mount(), 0.3));
  record(a);
  EXPECT_LT(a.rms_distance, 0.05);
  EXPECT_GT(a.peak_v_lat_model, 0.15);  // a real skid, not a grip run
  EXPECT_NEAR(a.peak_v_lat_wmrsim, a.peak_v_lat_model, 0.1 * a.peak_v_lat_model);
}

// At low speed on grippy ground (scenarios/paper_circle.yaml: 1 m/s, 1 rad/s, mu 0.9, the
// caster as shipped) the wheels roll without slip in both: within 1 cm over 20 s.
TEST(PhysicsValidation, LowSpeedCircleFollowsThePlanarCoulombModel) {
  const Scenario scenario = load_scenario(kSource / "scenarios/paper_circle.yaml");
  const Agreement a = run_scenario(scenario, planar_robot(paper_wmr(), 0.9));
  record(a);
  EXPECT_LT(a.rms_distance, 0.01);
  EXPECT_LT(a.final_distance, 0.01);
}

// Braking turn-in: straight at 1.5 m/s on mu 0.2, then both wheels are asked to slow and
// turn at once (set-points 6 and 18 rad/s: 1.02 m/s at 2.0 rad/s); the centripetal demand
// v w ~ 2-3 m/s^2 exceeds mu g = 1.96 m/s^2, so the wheels slide in combined longitudinal
// and lateral slip while the motors brake them. Trajectories within 5 cm RMS over 3 s,
// peak lateral velocities within 10 %.
TEST(PhysicsValidation, BrakingTurnInFollowsThePlanarCoulombModel) {
  Scenario scenario = load_scenario(kSource / "scenarios/paper_circle.yaml");
  scenario.robot = paper_robot_on_an_ideal_caster();
  scenario.physics.ground_friction = 0.2;
  PhysicsPlantConfig config = physics_plant_config(scenario);
  config.initial_pose = {0.0, 0.0, 0.0};
  config.initial_velocity = {1.5, 0.0};
  PhysicsPlant plant(config);
  PlanarShadow shadow(planar_robot(paper_wmr_on_its_caster_mount(), 0.2));
  shadow.observe(plant.time(), plant.state());
  plant.set_wheel_speed_setpoints({1.5 / 0.085, 1.5 / 0.085});
  for (int i = 0; i < 3500; ++i) {
    if (i == 500) plant.set_wheel_speed_setpoints({6.0, 18.0});
    plant.step();
    shadow.observe(plant.time(), plant.state());
  }
  const Agreement a = shadow.agreement();
  record(a);
  EXPECT_GT(a.peak_v_lat_model, 0.1);  // it does slide sideways
  EXPECT_LT(a.rms_distance, 0.05);
  EXPECT_NEAR(a.peak_v_lat_wmrsim, a.peak_v_lat_model, 0.1 * a.peak_v_lat_model);
}

// A four-wheel skid steer spinning in place under equal and opposite wheel speeds with even
// load (robots/skid_steer: COM over the centre of its four contacts) has the effective track
// ratio chi = r (w_r - w_l) / (B yaw_rate) = 1 + (L/B)^2 (DESIGN.md; the derivation in
// planar_coulomb_model_test.cc): L = 0.30 m, B = 0.36 m give 1.694. Within 10 %.
/// A skid steer spinning in place under wheel speeds (-3, +3) rad/s, 2 s to spin up, then
/// 2 s measured: the effective track ratio r (w_r - w_l) / (B yaw rate), and the yaw rate of
/// the planar model (`robot`) driven by the same wheel speeds from the same state.
struct SpinFigures {
  double chi{0.0};
  double yaw_rate{0.0};        // wmrsim's [rad/s]
  double model_yaw_rate{0.0};  // the planar model's [rad/s]
};

SpinFigures skid_steer_spin(const Scenario& scenario, const PlanarRobot& robot) {
  PhysicsPlant plant(physics_plant_config(scenario));
  plant.set_wheel_speed_setpoints({-3.0, 3.0});
  for (int i = 0; i < 2000; ++i) plant.step();  // spin up, 2 s
  const PlantState& s = plant.state();
  PlanarCoulombModel model(robot, {s.pose.x, s.pose.y, s.pose.theta}, {s.v, s.v_lat, s.w});
  const double yaw_start = s.pose.theta, model_yaw_start = model.pose().theta;
  double wheel_sum = 0.0;
  constexpr int kSteps = 2000;
  for (int i = 0; i < kSteps; ++i) {
    plant.step();
    for (int k = 0; k < 10; ++k) model.step(plant.dt() / 10, s.wheel_w_l, s.wheel_w_r);
    wheel_sum += s.wheel_w_r - s.wheel_w_l;
  }
  SpinFigures f;
  f.yaw_rate = (s.pose.theta - yaw_start) / (kSteps * plant.dt());
  f.model_yaw_rate = (model.pose().theta - model_yaw_start) / (kSteps * plant.dt());
  const double r = 0.1, B = 0.36;
  f.chi = r * (wheel_sum / kSteps) / (B * f.yaw_rate);
  testing::Test::RecordProperty("chi", std::to_string(f.chi));
  testing::Test::RecordProperty("yaw_rate", std::to_string(f.yaw_rate));
  testing::Test::RecordProperty("model_yaw_rate", std::to_string(f.model_yaw_rate));
  return f;
}

constexpr double kSkidSteerMu = 0.8;  // scenarios/skid_steer_circle.yaml's ground (default)

// A four-wheel skid steer spinning in place under equal and opposite wheel speeds with even
// load (robots/skid_steer: COM over the centre of its four contacts) has the effective track
// ratio chi = r (w_r - w_l) / (B yaw_rate) = 1 + (L/B)^2 (DESIGN.md; the derivation in
// planar_coulomb_model_test.cc): L = 0.30 m, B = 0.36 m give 1.694. Within 10 %.
TEST(PhysicsValidation, SkidSteerSpinHasTheCoulombEffectiveTrack) {
  const Scenario scenario = load_scenario(kSource / "scenarios/skid_steer_circle.yaml");
  const SpinFigures f = skid_steer_spin(scenario, planar_robot(skid_steer(), kSkidSteerMu));
  const double L = 0.30, B = 0.36;
  const double closed_form = 1.0 + (L / B) * (L / B);
  EXPECT_NEAR(f.chi, closed_form, 0.1 * closed_form);
  EXPECT_NEAR(f.yaw_rate / f.model_yaw_rate, 1.0, 0.01);  // measured 3e-7
}

// The same skid steer with Gazebo's mu2 = mu1 / 2 on its wheels (<mu1>1</mu1><mu2>0.5</mu2>):
// the wheels resist skidding sideways half as much, so it turns more easily: the friction
// ellipse gives chi = 1 + a^2 (L/B)^2 with a = mu2 / mu1 (planar_coulomb_model_test.cc),
// 1.174 here against 1.694 isotropic. Within 1 % of it (measured 1.173611, 5e-7 off), and
// its yaw rate within 1 % of the planar model's with the same ellipse (measured 1e-6 off).
// Before Gazebo's mu2 was read as mu across the axle the robot took min(mu1, mu2) = 0.5 both
// ways, which gives the isotropic 1.694.
TEST(PhysicsValidation, SkidSteerWithLowerLateralFrictionTurnsAsTheEllipseGives) {
  Scenario scenario = load_scenario(kSource / "scenarios/skid_steer_circle.yaml");
  constexpr double kRatio = 0.5;
  for (const char* wheel :
       {"front_left_wheel", "rear_left_wheel", "front_right_wheel", "rear_right_wheel"}) {
    scenario.robot.link_friction[wheel] = {1.0, kRatio};
  }
  PlanarRobot model = planar_robot(skid_steer(), kSkidSteerMu);
  model.lateral_ratio = kRatio;
  const SpinFigures f = skid_steer_spin(scenario, model);
  const double L = 0.30, B = 0.36;
  const double closed_form = 1.0 + kRatio * kRatio * (L / B) * (L / B);
  EXPECT_NEAR(f.chi, closed_form, 0.01 * closed_form);
  EXPECT_NEAR(f.yaw_rate / f.model_yaw_rate, 1.0, 0.01);
}

}  // namespace
}  // namespace wmr::validation
