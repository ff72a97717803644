#pragma once
// An MJCF twin of a wmrsim robot as MuJoCo steps it: what mujoco_replay (the validation's
// replay of a wmrsim log) and the accuracy benchmark's MuJoCo plant (tests/bench) both need
// to know of it: its layout, where wmrsim's axle-centre state lies in MuJoCo's state, and
// how a run is started the way wmrsim's PhysicsPlant starts one.
#include <mujoco/mujoco.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace mujoco_twin {

inline constexpr double kPi = 3.14159265358979323846;

/// Thrown for a file, argument or model a program cannot use (its exit 2).
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Thrown when MuJoCo warns during a run (a program's exit 3): its automatic reset on a bad state
/// would silently restart the robot at the model's initial pose.
struct SimulationError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

using Vec3 = std::array<double, 3>;

inline Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 scale(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
/// R v for MuJoCo's row-major 3x3 `R`.
inline Vec3 rotate(const mjtNum* R, const Vec3& v) {
  return {R[0] * v[0] + R[1] * v[1] + R[2] * v[2], R[3] * v[0] + R[4] * v[1] + R[5] * v[2],
          R[6] * v[0] + R[7] * v[1] + R[8] * v[2]};
}
/// R^T v.
inline Vec3 rotate_back(const mjtNum* R, const Vec3& v) {
  return {R[0] * v[0] + R[3] * v[1] + R[6] * v[2], R[1] * v[0] + R[4] * v[1] + R[7] * v[2],
          R[2] * v[0] + R[5] * v[1] + R[8] * v[2]};
}
inline Vec3 vec(const mjtNum* p) { return {p[0], p[1], p[2]}; }

inline double wrap_angle(double a) { return std::remainder(a, 2.0 * kPi); }

/// A body velocity of the axle centre in the robot's frame (wmrsim's v, v_lat, w).
struct AxleVelocity {
  double v{0.0};      // forward [m/s]
  double v_lat{0.0};  // leftward [m/s]
  double w{0.0};      // yaw rate [rad/s]
};

/// The robot's axle-centre pose on the ground.
struct AxlePose {
  double x{0.0}, y{0.0};  // [m]
  double theta{0.0};      // heading [rad]
};

/// A drive joint: where its speed lives and which way is forward.
struct DriveJoint {
  int dof{-1};       // qvel address
  double sign{1.0};  // +1 when positive joint speed rolls the robot forward
  bool left{true};
};

/// A caster's swivel (a vertical hinge on the root body) and the wheel it carries.
struct Swivel {
  int qpos{-1};
  double sign{1.0};  // +1 when positive angle turns left
  Vec3 pivot{};      // in the root frame [m]
  int fork_body{-1};
  int wheel_dof{-1};  // -1: none
  double wheel_sign{1.0};
  double wheel_radius{0.0};  // [m]
};

/// What the replay needs to know of an MJCF robot: its root (free) joint, drive joints
/// (named by the custom text fields drive_left and drive_right), the axle centre wmrsim
/// reports (the mean of the two sides' mean drive pivots, a wheel radius down), track and
/// wheelbase, and casters.
struct RobotLayout {
  int root_body{-1};
  int root_qpos{-1}, root_qvel{-1};
  std::vector<DriveJoint> drives;
  Vec3 axle{};               // in the root frame [m]
  double wheel_radius{0.0};  // [m]
  double track{0.0};         // B: distance between the sides' mean pivots [m]
  double wheelbase{0.0};     // L: longest fore-aft spread of one side's pivots [m]
  double total_mass{0.0};    // [kg]
  std::vector<Swivel> swivels;
};

/// The root body's pose from its free joint's qpos (after mj_step, d->xpos and d->xmat
/// still hold the kinematics of the step's start).
struct RootFrame {
  Vec3 origin{};              // [m]
  std::array<mjtNum, 9> R{};  // row-major rotation, world from root
};

/// The axle centre's pose and body-frame velocity, as wmrsim's PhysicsPlant reports them
/// (theta wrapped; the caller unwraps).
struct AxleState {
  AxlePose pose;
  AxleVelocity velocity;
};

/// Reads the robot's layout from `m` (it moves `d` to the root's rest pose). Throws
/// InputError naming `model_path` when the model lacks a free joint or the drive joints
/// its custom text fields drive_left and drive_right must name.
RobotLayout inspect(const mjModel* m, mjData* d, const std::string& model_path);

/// Sets the sliding friction of every geom of the world body (the ground) to `mu`.
void set_ground_friction(mjModel* m, double mu, const std::string& model_path);

/// Sets every drive joint's speed to its side's forward speed [rad/s].
void set_drive_speeds(mjData* d, const RobotLayout& robot, double left, double right);

/// The root's frame from its free joint's qpos.
RootFrame root_frame(const mjData* d, const RobotLayout& robot);

/// The pose in the root's current frame; the velocity, the step's outcome, in `solved`, the
/// frame as the step began, where MuJoCo built its contact rows (Euler then moved the pose
/// with the new velocities). Measured in the end pose, a robot rolling without slip would
/// show a lateral velocity of |v w| dt, a turn of the frame, not a slip (1 mm/s on the
/// paper circle at 1 ms); wmrsim's PhysicsPlant reports its velocities the same way.
AxleState axle_state(const mjData* d, const RobotLayout& robot, const RootFrame& solved);

/// The state where no step has just run (a robot just placed): all in its current frame.
AxleState axle_state(const mjData* d, const RobotLayout& robot);

/// Throws SimulationError when MuJoCo warned during a step (`t`, the time, names it).
void check_warnings(const mjData* d, double t);

/// Places the robot with its axle centre at `pose` and the body velocity `velocity`, the
/// drive wheels at (left, right) and each caster trailing along its pivot's velocity, the
/// way wmrsim's PhysicsPlant starts a run: first it settles on its contacts at rest (wheels
/// held), then is moved back to the pose in x, y and heading, keeping the height, roll
/// and pitch it settled at.
void place(const mjModel* m, mjData* d, const RobotLayout& robot, const AxlePose& pose,
           const AxleVelocity& velocity, double left, double right);

}  // namespace mujoco_twin
