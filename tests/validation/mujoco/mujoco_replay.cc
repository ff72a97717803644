// A MuJoCo second opinion on wmrsim's wheel-ground physics (a validation program, not a
// test; tools/dev/validate runs it): replays the drive-wheel speeds of a wmrsim log, written
// per physics step, on an MJCF twin of the robot (paper_wmr.xml, skid_steer.xml) and
// writes the trajectory MuJoCo gives, or holds constant wheel speeds and prints the steady
// turn rate and the skid-steer turn ratio chi = r (w_r - w_l) / (B yaw_rate).
// Usage:
//   mujoco_replay MODEL.xml MU LOG.csv [OUT.csv]
//   mujoco_replay MODEL.xml MU --fixed WL WR SECONDS
// The log needs the columns t, x, y, theta, v, w, v_lat, wheel_w_l, wheel_w_r (found by the
// header's names); OUT.csv (stdout without it) gets t,x,y,theta,v,v_lat,w of the same point
// wmrsim reports: the drive-axle centre on the ground, velocities in the body frame as the
// step began, the heading unwrapped. Exit codes: 0 ok, 2 bad input, 3 the simulation went bad
// (MuJoCo warned), 4 a MuJoCo internal error.
#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kBadInput = 2;
constexpr int kBadSimulation = 3;

/// Thrown for a file, argument or model the program cannot use (exit 2).
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Thrown when MuJoCo warns during a run (exit 3): its automatic reset on a bad state
/// would silently restart the robot at the model's initial pose.
struct SimulationError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

using Vec3 = std::array<double, 3>;

Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 scale(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
/// R v for MuJoCo's row-major 3x3 `R`.
Vec3 rotate(const mjtNum* R, const Vec3& v) {
  return {R[0] * v[0] + R[1] * v[1] + R[2] * v[2], R[3] * v[0] + R[4] * v[1] + R[5] * v[2],
          R[6] * v[0] + R[7] * v[1] + R[8] * v[2]};
}
/// R^T v.
Vec3 rotate_back(const mjtNum* R, const Vec3& v) {
  return {R[0] * v[0] + R[3] * v[1] + R[6] * v[2], R[1] * v[0] + R[4] * v[1] + R[7] * v[2],
          R[2] * v[0] + R[5] * v[1] + R[8] * v[2]};
}
Vec3 vec(const mjtNum* p) { return {p[0], p[1], p[2]}; }

double wrap_angle(double a) { return std::remainder(a, 2.0 * kPi); }

double parse_number(const std::string& text, const std::string& what) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) {
    throw InputError(what + ": not a number (got '" + text + "')");
  }
  return value;
}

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

/// One row of a per-step wmrsim log: the columns the replay reads.
struct LogRow {
  double t{0.0};  // [s]
  AxlePose pose;
  AxleVelocity velocity;
  double wheel_w_l{0.0}, wheel_w_r{0.0};  // mean forward wheel speed of a side [rad/s]
};

std::vector<LogRow> read_log(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the log");
  std::string line;
  if (!std::getline(in, line)) throw InputError(path + ": empty log (no header row)");
  std::map<std::string, std::size_t> index;
  {
    std::stringstream header(line);
    std::string name;
    for (std::size_t i = 0; std::getline(header, name, ','); ++i) index[name] = i;
  }
  const std::array<const char*, 9> names{"t", "x",     "y",         "theta",    "v",
                                         "w", "v_lat", "wheel_w_l", "wheel_w_r"};
  std::array<std::size_t, 9> column{};
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto found = index.find(names[i]);
    if (found == index.end()) {
      throw InputError(path + ": the header has no column '" + names[i] + "'");
    }
    column[i] = found->second;
  }
  std::vector<LogRow> rows;
  std::vector<std::string> cells;
  for (long number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    cells.clear();
    std::stringstream row(line);
    std::string cell;
    while (std::getline(row, cell, ',')) cells.push_back(cell);
    double value[9];
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (column[i] >= cells.size()) {
        throw InputError(path + ":" + std::to_string(number) + ": too few cells (" +
                         std::to_string(cells.size()) + ")");
      }
      value[i] = parse_number(cells[column[i]],
                              path + ":" + std::to_string(number) + ": column " + names[i]);
    }
    rows.push_back({value[0],
                    {value[1], value[2], value[3]},
                    {value[4], value[6], value[5]},
                    value[7],
                    value[8]});
  }
  if (rows.size() < 2) throw InputError(path + ": fewer than two rows");
  return rows;
}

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

std::vector<std::string> custom_words(const mjModel* m, const char* name) {
  const int id = mj_name2id(m, mjOBJ_TEXT, name);
  if (id < 0) return {};
  std::stringstream text(std::string(m->text_data + m->text_adr[id]));
  std::vector<std::string> words;
  for (std::string word; text >> word;) words.push_back(word);
  return words;
}

double sphere_radius_of_body(const mjModel* m, int body) {
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] == body && m->geom_type[g] == mjGEOM_SPHERE) return m->geom_size[3 * g];
  }
  return 0.0;
}

RobotLayout inspect(const mjModel* m, mjData* d, const std::string& model_path) {
  RobotLayout robot;
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] == mjJNT_FREE) {
      robot.root_body = m->jnt_bodyid[j];
      robot.root_qpos = m->jnt_qposadr[j];
      robot.root_qvel = m->jnt_dofadr[j];
      break;
    }
  }
  if (robot.root_body < 0) throw InputError(model_path + ": no free joint (the robot's root)");
  robot.total_mass = mj_getTotalmass(m);

  // Root at the origin, unturned: world positions are then root-frame positions.
  mj_resetData(m, d);
  for (int i = 0; i < 3; ++i) d->qpos[robot.root_qpos + i] = 0.0;
  d->qpos[robot.root_qpos + 3] = 1.0;
  for (int i = 4; i < 7; ++i) d->qpos[robot.root_qpos + i] = 0.0;
  mj_kinematics(m, d);

  Vec3 side_sum[2]{};
  int side_count[2]{0, 0};
  double x_range[2][2]{{1e300, -1e300}, {1e300, -1e300}};
  std::vector<int> drive_joints;
  for (const bool left : {true, false}) {
    const char* field = left ? "drive_left" : "drive_right";
    const std::vector<std::string> names = custom_words(m, field);
    if (names.empty()) {
      throw InputError(model_path + ": no custom text '" + field + "' naming the drive joints");
    }
    for (const std::string& name : names) {
      const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
      if (j < 0 || m->jnt_type[j] != mjJNT_HINGE) {
        throw InputError(model_path + ": " + field + " names '" + name + "', not a hinge joint");
      }
      const Vec3 axis = vec(d->xaxis + 3 * j);
      if (std::abs(axis[1]) < 0.99) {
        throw InputError(model_path + ": drive joint '" + name + "' does not turn about y");
      }
      const double radius = sphere_radius_of_body(m, m->jnt_bodyid[j]);
      if (!(radius > 0.0)) {
        throw InputError(model_path + ": drive joint '" + name + "' carries no sphere geom");
      }
      if (robot.wheel_radius > 0.0 && std::abs(radius - robot.wheel_radius) > 1e-9) {
        throw InputError(model_path + ": drive wheels of different radii");
      }
      robot.wheel_radius = radius;
      robot.drives.push_back({m->jnt_dofadr[j], axis[1] > 0.0 ? 1.0 : -1.0, left});
      drive_joints.push_back(j);
      const Vec3 pivot = vec(d->xanchor + 3 * j);
      const int s = left ? 0 : 1;
      side_sum[s] = add(side_sum[s], pivot);
      ++side_count[s];
      x_range[s][0] = std::min(x_range[s][0], pivot[0]);
      x_range[s][1] = std::max(x_range[s][1], pivot[0]);
    }
  }
  const Vec3 left_centre = scale(side_sum[0], 1.0 / side_count[0]);
  const Vec3 right_centre = scale(side_sum[1], 1.0 / side_count[1]);
  robot.axle = scale(add(left_centre, right_centre), 0.5);
  robot.axle[2] -= robot.wheel_radius;
  robot.track = left_centre[1] - right_centre[1];
  robot.wheelbase = std::max(x_range[0][1] - x_range[0][0], x_range[1][1] - x_range[1][0]);
  if (!(robot.track > 0.0)) {
    throw InputError(model_path + ": drive_left is not left of drive_right");
  }

  for (int j = 0; j < m->njnt; ++j) {
    const int body = m->jnt_bodyid[j];
    if (m->jnt_type[j] != mjJNT_HINGE || m->body_parentid[body] != robot.root_body) continue;
    if (std::find(drive_joints.begin(), drive_joints.end(), j) != drive_joints.end()) continue;
    const Vec3 axis = vec(d->xaxis + 3 * j);
    if (std::abs(axis[2]) < 0.99) continue;
    Swivel swivel{m->jnt_qposadr[j], axis[2] > 0.0 ? 1.0 : -1.0, vec(d->xanchor + 3 * j), body};
    for (int k = 0; k < m->njnt; ++k) {
      if (m->jnt_type[k] != mjJNT_HINGE || m->body_parentid[m->jnt_bodyid[k]] != body) continue;
      const Vec3 wheel_axis = vec(d->xaxis + 3 * k);
      const double radius = sphere_radius_of_body(m, m->jnt_bodyid[k]);
      if (std::abs(wheel_axis[1]) < 0.99 || !(radius > 0.0)) continue;
      swivel.wheel_dof = m->jnt_dofadr[k];
      swivel.wheel_sign = wheel_axis[1] > 0.0 ? 1.0 : -1.0;
      swivel.wheel_radius = radius;
    }
    robot.swivels.push_back(swivel);
  }
  return robot;
}

/// The drive joints impose their speeds as ideal velocity sources. Before every step the
/// program sets each drive joint's qvel to its logged speed, and at load time each drive
/// joint gets an armature A = kArmatureScale m r^2 (m the robot's mass): inside the step's
/// contact solve the wheel's spin then weighs as much as kArmatureScale robots, so ground
/// friction changes it by about tau dt / A ~ mu g dt / (kArmatureScale r) ~ 1e-6 rad/s
/// and the contact sees the wheel speed as given (measured on tools/dev/validate's cases: the
/// realised speeds stay within 1e-4 rad/s, 0.01 %, of the log's). Armature is inertia about
/// the joint axis alone, with no gyroscopic effect, and the wheel's own inertia no longer
/// matters: wmrsim's motors set the speeds, the log holds their outcome. Why not a velocity
/// servo: under the Euler integrator its torque kv (w_set - w) comes from the speed at the
/// start of the step, stable only for kv dt / I < 2; a skid-steer wheel (I = 0.004 kg m^2)
/// then allows kv < 8 N m s/rad, and a 3 N m friction torque would hold it 0.4 rad/s (20 %)
/// off its set-point. MuJoCo has no velocity equality constraint.
constexpr double kArmatureScale = 1e4;

void impose_drive_armature(mjModel* m, const RobotLayout& robot) {
  const double armature =
      kArmatureScale * robot.total_mass * robot.wheel_radius * robot.wheel_radius;
  for (const DriveJoint& drive : robot.drives) m->dof_armature[drive.dof] = armature;
}

void set_ground_friction(mjModel* m, double mu, const std::string& model_path) {
  int changed = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] == 0) {  // the world body's geoms: the ground
      m->geom_friction[3 * g] = mu;
      ++changed;
    }
  }
  if (changed == 0) throw InputError(model_path + ": no ground geom on the world body");
}

void set_drive_speeds(mjData* d, const RobotLayout& robot, double left, double right) {
  for (const DriveJoint& drive : robot.drives) {
    d->qvel[drive.dof] = drive.sign * (drive.left ? left : right);
  }
}

/// The root body's pose from its free joint's qpos (after mj_step, d->xpos and d->xmat
/// still hold the kinematics of the step's start).
struct RootFrame {
  Vec3 origin{};              // [m]
  std::array<mjtNum, 9> R{};  // row-major rotation, world from root
};

RootFrame root_frame(const mjData* d, const RobotLayout& robot) {
  RootFrame frame;
  frame.origin = vec(d->qpos + robot.root_qpos);
  mju_quat2Mat(frame.R.data(), d->qpos + robot.root_qpos + 3);
  return frame;
}

/// The axle centre's pose and body-frame velocity, as wmrsim's PhysicsPlant reports them
/// (theta wrapped; the caller unwraps).
struct AxleState {
  AxlePose pose;
  AxleVelocity velocity;
};

/// The pose in the root's current frame; the velocity, the step's outcome, in `solved`, the
/// frame as the step began, where MuJoCo built its contact rows (Euler then moved the pose
/// with the new velocities). Measured in the end pose, a robot rolling without slip would
/// show a lateral velocity of |v w| dt, a turn of the frame, not a slip (1 mm/s on the
/// paper circle at 1 ms); wmrsim's PhysicsPlant reports its velocities the same way.
AxleState axle_state(const mjData* d, const RobotLayout& robot, const RootFrame& solved) {
  const RootFrame frame = root_frame(d, robot);
  const mjtNum* R = frame.R.data();
  const Vec3 axle = add(frame.origin, rotate(R, robot.axle));
  const Vec3 x_axis{R[0], R[3], R[6]};
  const mjtNum* S = solved.R.data();
  // Free joint: linear velocity of the body origin in the world frame, angular in the body's
  // (the same in either frame: the step turned the body about it).
  const Vec3 origin_velocity = vec(d->qvel + robot.root_qvel);
  const Vec3 omega = rotate(S, vec(d->qvel + robot.root_qvel + 3));
  const Vec3 axle_velocity = add(origin_velocity, cross(omega, rotate(S, robot.axle)));
  const Vec3 solved_x{S[0], S[3], S[6]}, solved_y{S[1], S[4], S[7]}, solved_z{S[2], S[5], S[8]};
  return {{axle[0], axle[1], std::atan2(x_axis[1], x_axis[0])},
          {dot(axle_velocity, solved_x), dot(axle_velocity, solved_y), dot(omega, solved_z)}};
}

/// The state where no step has just run (a robot just placed): all in its current frame.
AxleState axle_state(const mjData* d, const RobotLayout& robot) {
  return axle_state(d, robot, root_frame(d, robot));
}

void check_warnings(const mjData* d, double t) {
  for (int i = 0; i < mjNWARNING; ++i) {
    if (d->warning[i].number > 0) {
      throw SimulationError("MuJoCo warning " + std::to_string(i) +
                            " (mjtWarning) at t = " + std::to_string(t) + " s, info " +
                            std::to_string(d->warning[i].lastinfo));
    }
  }
}

void set_yaw_pose(mjData* d, const RobotLayout& robot, const Vec3& origin, double yaw,
                  const mjtNum* tilt_quat) {
  // quat = q_z(yaw) * tilt
  const mjtNum turn[4] = {std::cos(yaw / 2), 0, 0, std::sin(yaw / 2)};
  mjtNum quat[4];
  mju_mulQuat(quat, turn, tilt_quat);
  mju_normalize4(quat);
  for (int i = 0; i < 3; ++i) d->qpos[robot.root_qpos + i] = origin[static_cast<std::size_t>(i)];
  for (int i = 0; i < 4; ++i) d->qpos[robot.root_qpos + 3 + i] = quat[i];
}

/// Places the robot with its axle centre at `pose` and the body velocity `velocity`, the
/// drive wheels at (left, right) and each caster trailing along its pivot's velocity, the
/// way wmrsim's PhysicsPlant starts a run: first it settles on its contacts at rest (wheels
/// held), then is moved back to the pose in x, y and heading, keeping the height, roll
/// and pitch it settled at.
void place(const mjModel* m, mjData* d, const RobotLayout& robot, const AxlePose& pose,
           const AxleVelocity& velocity, double left, double right) {
  mj_resetData(m, d);
  const mjtNum upright[4] = {1, 0, 0, 0};
  const Vec3 start_origin{
      pose.x - std::cos(pose.theta) * robot.axle[0] + std::sin(pose.theta) * robot.axle[1],
      pose.y - std::sin(pose.theta) * robot.axle[0] - std::cos(pose.theta) * robot.axle[1],
      -robot.axle[2]};
  set_yaw_pose(d, robot, start_origin, pose.theta, upright);
  for (const Swivel& swivel : robot.swivels) {
    // Body-frame velocity of the pivot: (v - w p_y, v_lat + w p_x).
    const double vx = velocity.v - velocity.w * (swivel.pivot[1] - robot.axle[1]);
    const double vy = velocity.v_lat + velocity.w * (swivel.pivot[0] - robot.axle[0]);
    d->qpos[swivel.qpos] = std::hypot(vx, vy) > 1e-9 ? swivel.sign * std::atan2(vy, vx) : 0.0;
  }

  constexpr double kMaxSettleTime = 1.0;  // [s]
  constexpr int kQuietSteps = 50;
  constexpr double kSettleSpeed = 1e-4;  // [m/s]
  constexpr double kSettleRate = 1e-3;   // [rad/s]
  const long max_steps = std::lround(kMaxSettleTime / m->opt.timestep);
  int quiet = 0;
  for (long step = 0; step < max_steps && quiet < kQuietSteps; ++step) {
    set_drive_speeds(d, robot, 0.0, 0.0);
    mj_step(m, d);
    check_warnings(d, 0.0);
    const Vec3 linear = vec(d->qvel + robot.root_qvel);
    const Vec3 angular = vec(d->qvel + robot.root_qvel + 3);
    const bool still = std::sqrt(dot(linear, linear)) < kSettleSpeed &&
                       std::sqrt(dot(angular, angular)) < kSettleRate;
    quiet = still ? quiet + 1 : 0;
  }

  // Keep the settled tilt, turn to the heading, move the axle centre onto (x, y).
  const AxleState settled = axle_state(d, robot);
  const mjtNum* settled_quat = d->qpos + robot.root_qpos + 3;
  const mjtNum unturn[4] = {std::cos(-settled.pose.theta / 2), 0, 0,
                            std::sin(-settled.pose.theta / 2)};
  mjtNum tilt[4];
  mju_mulQuat(tilt, unturn, settled_quat);
  const RootFrame settled_frame = root_frame(d, robot);
  const double axle_height =
      settled_frame.origin[2] + rotate(settled_frame.R.data(), robot.axle)[2];
  set_yaw_pose(d, robot, {0, 0, 0}, pose.theta, tilt);
  const Vec3 axle_offset = rotate(root_frame(d, robot).R.data(), robot.axle);
  set_yaw_pose(d, robot, sub(Vec3{pose.x, pose.y, axle_height}, axle_offset), pose.theta, tilt);
  mju_zero(d->qvel, m->nv);

  const RootFrame frame = root_frame(d, robot);
  const mjtNum* R = frame.R.data();
  const Vec3 x_axis{R[0], R[3], R[6]}, y_axis{R[1], R[4], R[7]};
  const Vec3 omega{0, 0, velocity.w};
  const Vec3 axle_velocity = add(scale(x_axis, velocity.v), scale(y_axis, velocity.v_lat));
  const Vec3 origin_velocity = add(axle_velocity, cross(omega, scale(axle_offset, -1.0)));
  const Vec3 local_omega = rotate_back(R, omega);
  for (int i = 0; i < 3; ++i) {
    d->qvel[robot.root_qvel + i] = origin_velocity[static_cast<std::size_t>(i)];
    d->qvel[robot.root_qvel + 3 + i] = local_omega[static_cast<std::size_t>(i)];
  }
  set_drive_speeds(d, robot, left, right);
  // Caster wheels roll at their centre's forward speed along the fork.
  mj_forward(m, d);
  for (const Swivel& swivel : robot.swivels) {
    if (swivel.wheel_dof < 0) continue;
    const int wheel_body = m->dof_bodyid[swivel.wheel_dof];
    mjtNum motion[6];
    mj_objectVelocity(m, d, mjOBJ_BODY, wheel_body, motion, 0);
    const mjtNum* fork = d->xmat + 9 * swivel.fork_body;
    const double forward = motion[3] * fork[0] + motion[4] * fork[3] + motion[5] * fork[6];
    d->qvel[swivel.wheel_dof] = swivel.wheel_sign * forward / swivel.wheel_radius;
  }
  mj_forward(m, d);
  mju_zero(d->qacc_warmstart, m->nv);
  d->time = 0.0;
}

/// How closely the realised drive speeds (after each step) follow the imposed ones.
struct TrackingError {
  double max_abs{0.0};                           // [rad/s]
  double max_relative{0.0};                      // of |imposed|, where |imposed| >= kRelativeFloor
  static constexpr double kRelativeFloor = 0.1;  // [rad/s]
  void add(const mjData* d, const RobotLayout& robot, double left, double right) {
    for (const DriveJoint& drive : robot.drives) {
      const double imposed = drive.left ? left : right;
      const double error = std::abs(drive.sign * d->qvel[drive.dof] - imposed);
      max_abs = std::max(max_abs, error);
      if (std::abs(imposed) >= kRelativeFloor) {
        max_relative = std::max(max_relative, error / std::abs(imposed));
      }
    }
  }
};

int replay(mjModel* m, mjData* d, const RobotLayout& robot, const std::string& log_path,
           const char* out_path) {
  const std::vector<LogRow> rows = read_log(log_path);
  const double dt = (rows.back().t - rows.front().t) / static_cast<double>(rows.size() - 1);
  if (!(dt > 0.0)) throw InputError(log_path + ": time does not increase");
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const double step = rows[k].t - rows[k - 1].t;
    if (std::abs(step - dt) > 1e-6 * dt + 1e-12) {
      throw InputError(log_path + ": data rows " + std::to_string(k) + " and " +
                       std::to_string(k + 1) + " are " + std::to_string(step) +
                       " s apart, not the mean step " + std::to_string(dt) +
                       " s: log every physics step (log: {rate: physics})");
    }
  }
  m->opt.timestep = dt;

  // The whole table is written at the end (a temporary name renamed into place), so a run
  // that fails midway leaves no half-written OUT.csv.
  std::string table = "t,x,y,theta,v,v_lat,w\n";
  const auto write = [&](double t, const AxlePose& pose, const AxleVelocity& velocity) {
    char line[256];
    std::snprintf(line, sizeof line, "%.9g,%.12g,%.12g,%.12g,%.9g,%.9g,%.9g\n", t, pose.x, pose.y,
                  pose.theta, velocity.v, velocity.v_lat, velocity.w);
    table += line;
  };

  const LogRow& first = rows.front();
  place(m, d, robot, first.pose, first.velocity, first.wheel_w_l, first.wheel_w_r);
  AxleState state = axle_state(d, robot);
  double theta = first.pose.theta;
  double previous_yaw = state.pose.theta;
  write(first.t, {state.pose.x, state.pose.y, theta}, state.velocity);
  TrackingError tracking;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    // The speed logged at the end of a step is the one that turned the wheel during it
    // (wmrsim's Bullet integrates positions with end-of-step velocities, as MuJoCo's Euler).
    set_drive_speeds(d, robot, rows[k].wheel_w_l, rows[k].wheel_w_r);
    const RootFrame solved = root_frame(d, robot);
    mj_step(m, d);
    check_warnings(d, rows[k].t);
    tracking.add(d, robot, rows[k].wheel_w_l, rows[k].wheel_w_r);
    state = axle_state(d, robot, solved);
    theta += wrap_angle(state.pose.theta - previous_yaw);
    previous_yaw = state.pose.theta;
    write(rows[k].t, {state.pose.x, state.pose.y, theta}, state.velocity);
  }
  if (out_path == nullptr) {
    std::fwrite(table.data(), 1, table.size(), stdout);
    std::fflush(stdout);
  } else {
    const std::string temporary = std::string(out_path) + ".partial";
    std::FILE* out = std::fopen(temporary.c_str(), "w");
    const bool written =
        out != nullptr && std::fwrite(table.data(), 1, table.size(), out) == table.size();
    if (out == nullptr || std::fclose(out) != 0 || !written ||
        std::rename(temporary.c_str(), out_path) != 0) {
      std::remove(temporary.c_str());
      throw InputError(std::string(out_path) + ": cannot write");
    }
  }
  std::fprintf(stderr,
               "mujoco_replay: %zu steps of %.6g s; realised drive speeds off the log's by at "
               "most %.3g rad/s (%.3g %% of |w| >= %.1f rad/s)\n",
               rows.size() - 1, dt, tracking.max_abs, 100.0 * tracking.max_relative,
               TrackingError::kRelativeFloor);
  return 0;
}

int fixed(mjModel* m, mjData* d, const RobotLayout& robot, double left, double right,
          double seconds) {
  if (!(seconds > 0.0))
    throw InputError("--fixed: SECONDS must be > 0 (got " + std::to_string(seconds) + ")");
  place(m, d, robot, {}, {}, left, right);
  const long steps = std::lround(seconds / m->opt.timestep);
  // Steady figures: means over the second half, where the start-up transient has died.
  const long from = steps / 2;
  double w_sum = 0.0, w_squares = 0.0, v_sum = 0.0, v_lat_sum = 0.0;
  TrackingError tracking;
  for (long step = 1; step <= steps; ++step) {
    set_drive_speeds(d, robot, left, right);
    const RootFrame solved = root_frame(d, robot);
    mj_step(m, d);
    check_warnings(d, d->time);
    tracking.add(d, robot, left, right);
    if (step <= from) continue;
    const AxleState state = axle_state(d, robot, solved);
    w_sum += state.velocity.w;
    w_squares += state.velocity.w * state.velocity.w;
    v_sum += state.velocity.v;
    v_lat_sum += state.velocity.v_lat;
  }
  const double n = static_cast<double>(steps - from);
  const double yaw_rate = w_sum / n;
  const double spread = std::sqrt(std::max(0.0, w_squares / n - yaw_rate * yaw_rate));
  const double chi = robot.wheel_radius * (right - left) / (robot.track * yaw_rate);
  const double closed = 1.0 + (robot.wheelbase / robot.track) * (robot.wheelbase / robot.track);
  std::printf("yaw_rate %.9g\n", yaw_rate);
  std::printf("yaw_rate_std %.3g\n", spread);
  std::printf("v %.9g\n", v_sum / n);
  std::printf("v_lat %.9g\n", v_lat_sum / n);
  std::printf("chi %.9g\n", chi);
  std::printf("chi_closed_form %.9g\n", closed);
  std::printf("wheel_radius %.9g\ntrack %.9g\nwheelbase %.9g\n", robot.wheel_radius, robot.track,
              robot.wheelbase);
  std::fprintf(stderr,
               "mujoco_replay: wheels held at %.6g, %.6g rad/s for %.6g s: yaw rate %.6g rad/s "
               "(std %.2g over the last half), chi = r (w_r - w_l) / (B yaw_rate) = %.4f "
               "against 1 + (L/B)^2 = %.4f; drive speeds off by at most %.3g rad/s\n",
               left, right, seconds, yaw_rate, spread, chi, closed, tracking.max_abs);
  return 0;
}

void print_warning(const char* message) {
  std::fprintf(stderr, "mujoco_replay: MuJoCo: %s\n", message);
}
void raise_error(const char* message) {
  std::fprintf(stderr, "mujoco_replay: MuJoCo error: %s\n", message);
  std::exit(4);
}

int usage() {
  std::fprintf(stderr,
               "usage: mujoco_replay MODEL.xml MU LOG.csv [OUT.csv]\n"
               "       mujoco_replay MODEL.xml MU --fixed WL WR SECONDS\n");
  return kBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) return usage();
  const bool fixed_mode = std::string(argv[3]) == "--fixed";
  if ((fixed_mode && argc != 7) || (!fixed_mode && argc > 5)) return usage();
  mju_user_warning = print_warning;
  mju_user_error = raise_error;
  mjModel* m = nullptr;
  mjData* d = nullptr;
  int status = 0;
  try {
    const double mu = parse_number(argv[2], "MU");
    if (!(mu >= 0.0) || !std::isfinite(mu))
      throw InputError("MU must be >= 0 (got " + std::string(argv[2]) + ")");
    char error[1000] = "";
    m = mj_loadXML(argv[1], nullptr, error, sizeof error);
    if (m == nullptr) throw InputError(std::string(argv[1]) + ": " + error);
    d = mj_makeData(m);
    const RobotLayout robot = inspect(m, d, argv[1]);
    set_ground_friction(m, mu, argv[1]);
    impose_drive_armature(m, robot);
    if (fixed_mode) {
      status = fixed(m, d, robot, parse_number(argv[4], "WL"), parse_number(argv[5], "WR"),
                     parse_number(argv[6], "SECONDS"));
    } else {
      status = replay(m, d, robot, argv[3], argc == 5 ? argv[4] : nullptr);
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "mujoco_replay: error: %s\n", e.what());
    status = kBadInput;
  } catch (const SimulationError& e) {
    std::fprintf(stderr, "mujoco_replay: error: %s\n", e.what());
    status = kBadSimulation;
  }
  if (d != nullptr) mj_deleteData(d);
  if (m != nullptr) mj_deleteModel(m);
  return status;
}
