#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "controller/classic_sliding_mode_controller.h"
#include "controller/command_limits.h"
#include "controller/improved_sliding_mode_controller.h"
#include "controller/kanayama_controller.h"
#include "controller/pose.h"
#include "sim/robot_model.h"

namespace wmr {

/// A scenario, as loaded and validated from YAML (see README.md for the keys).
/// Plain data: every field has its default and its unit.

enum class PlantMode { kKinematic, kPhysics };
enum class FeedbackSource { kGroundTruth, kOdometry };
enum class TrajectoryType { kLine, kCircle, kFigureEight };
enum class ControllerType { kImprovedSmc, kClassicSmc, kKanayama };
enum class LogRate { kControl, kPhysics };
enum class CameraMode { kFollow, kTop, kFixed };

/// An axis-aligned rectangle of the ground with its own friction coefficient.
struct FrictionPatch {
  double x_min{0.0};     // [m]
  double x_max{0.0};     // [m]
  double y_min{0.0};     // [m]
  double y_max{0.0};     // [m]
  double friction{0.8};  // Coulomb coefficient of the ground there [-], >= 0
};

struct PhysicsConfig {
  double dt{0.001};                             // physics step [s], > 0
  double ground_friction{0.8};                  // Coulomb coefficient of the ground [-], >= 0
  std::vector<FrictionPatch> friction_patches;  // later entries win where they overlap
};

/// A DC motor with gearbox and its wheel-speed PI driver (one per drive wheel); the
/// equations are in sim/dc_motor.h and sim/wheel_speed_driver.h.
///
/// Defaults: a 24 V gearmotor of about 200 W for the paper robot (34 kg, r = 0.085 m).
/// - Top speed: no-load wheel speed V / (k_e N) = 24 rad/s (2.04 m/s) against the
///   paper's 1.5 m/s = 17.65 rad/s; holding 17.65 rad/s takes 17.6 V of back-EMF, so
///   6.4 V (27 %) stay for acceleration and load: at 1.5 m/s the motor can still give
///   the full current-limited 10 N m per wheel (tests: physics_wheel_speed_driver_test).
/// - Current limit 10 A: 10 N m per wheel, about 70 N at the contact once the
///   wheel's own inertia is fed, just under the 75 N that mu = 0.8 (the default ground)
///   carries on a drive wheel's 94 N. A full set-point step from rest therefore
///   accelerates at ~4 m/s^2 without spinning the wheels on default ground; at 20 A every
///   step the controller makes at start-up would spin them.
/// - Driver gains kp = 5, ki = 50: the driven wheel sees
///   J w' = (N k_t / R) V - B w with B = N^2 k_t k_e / R = 2 N m s/rad and J ~ 0.2 kg m^2
///   (wheel + half the robot's mass at r^2); the PI zero ki / kp = 10 rad/s sits on the
///   open-loop pole B / J, leaving a closed loop of time constant
///   J / (B + kp N k_t / R) ~ 0.017 s, well inside the paper's 0.1 s
///   control period; at 1 kHz the fastest pole (a wheel in the air, J = 0.08) stays at
///   0.14 rad per sample.
struct MotorConfig {
  double resistance{0.5};          // armature resistance R [ohm], > 0
  double inductance{0.0};          // armature inductance L [H], >= 0 (0: current is static)
  double torque_constant{0.05};    // k_t [N m / A], > 0
  double back_emf_constant{0.05};  // k_e [V s / rad], > 0
  double gear_ratio{20.0};         // motor turns per wheel turn [-], > 0
  double supply_voltage{24.0};     // |V| limit [V], > 0
  double current_limit{10.0};      // |I| limit [A], > 0 (sized to traction, see above)
  double viscous_friction{0.01};   // at the wheel [N m s / rad], >= 0
  double coulomb_friction{0.1};    // at the wheel [N m], >= 0
  double driver_rate{1000.0};      // PI driver update rate [Hz], > 0
  double driver_kp{5.0};           // proportional gain [V / (rad/s) of wheel speed], >= 0
  double driver_ki{50.0};          // integral gain [V / rad of wheel angle], >= 0
};

/// Extra mass rigidly attached to the chassis.
struct PayloadConfig {
  double mass{0.0};                  // [kg], > 0 when present
  std::array<double, 3> position{};  // of its centre of mass in base_link [m]
  std::array<double, 3> inertia{};   // principal moments about its COM, ixx iyy izz [kg m^2]
};

struct TrajectoryConfig {
  TrajectoryType type{TrajectoryType::kCircle};
  Pose2 start;                // reference pose at t = 0 (figure eight: its crossing point)
  double speed{0.0};          // line, circle: reference speed [m/s], > 0
  double angular_speed{0.0};  // circle: reference turn rate [rad/s], != 0
  double half_width{0.0};     // figure eight: half-width A [m], > 0
  double period{0.0};         // figure eight: time per loop [s], > 0
};

struct ControllerConfig {
  ControllerType type{ControllerType::kImprovedSmc};
  double period{0.1};  // control period h [s], a positive multiple of physics.dt (paper: 0.1)
  ImprovedSlidingModeGains improved_smc;
  ClassicSlidingModeGains classic_smc;
  KanayamaGains kanayama;
  CommandLimits limits;                     // paper section 3: 1.5 m/s, 1.5 rad/s
  std::optional<double> wheel_speed_limit;  // [rad/s]; unset: none (the paper limits only v, w)
};

struct EncoderConfig {
  int pulses_per_revolution{500};        // paper section 3: 500 ppr
  bool quadrature{true};                 // x4 decoding: 4 counts per pulse
  double noise_counts{0.0};              // std. dev. of Gaussian count noise [counts], >= 0
  double missed_count_probability{0.0};  // chance that one count step is missed [-], [0, 1)
};

struct LogConfig {
  LogRate rate{LogRate::kControl};  // one row per control period, or per physics step
};

struct RenderConfig {
  int width{640};    // [px], > 0
  int height{480};   // [px], > 0
  double fps{30.0};  // frames per simulated second, > 0
  CameraMode camera{CameraMode::kFollow};
  std::array<double, 3> camera_position{0.0, -4.0, 3.0};  // fixed camera eye [m]
  std::array<double, 3> camera_target{0.0, 0.0, 0.0};     // fixed camera target [m]
};

struct MetricsConfig {
  double settling_tolerance{0.05};  // position error that counts as settled [m], > 0
};

/// One `expect:` entry: bounds on a summary metric (either or both set).
struct MetricExpectation {
  std::string metric;
  std::optional<double> max;
  std::optional<double> min;
};

struct Scenario {
  std::filesystem::path source;  // the YAML file
  std::string name;
  std::filesystem::path robot_file;  // resolved against the scenario's folder
  DriveJointNames drive_joints;
  RobotModel robot;
  PlantMode mode{PlantMode::kPhysics};
  double duration{0.0};   // simulated time [s], > 0
  std::uint64_t seed{0};  // seeds every random source of the run
  PhysicsConfig physics;
  MotorConfig motors;
  std::optional<PayloadConfig> payload;
  TrajectoryConfig trajectory;
  Pose2 initial_pose;             // robot pose at t = 0 [m, m, rad]
  BodyVelocity initial_velocity;  // robot body velocity at t = 0 [m/s, rad/s]
  ControllerConfig controller;
  FeedbackSource feedback{FeedbackSource::kOdometry};
  EncoderConfig encoders;
  LogConfig log;
  RenderConfig render;
  MetricsConfig metrics;
  std::vector<MetricExpectation> expect;
};

}  // namespace wmr
