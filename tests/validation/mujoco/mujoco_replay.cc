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
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/validation/mujoco/mujoco_robot.h"

namespace {

using namespace mujoco_twin;

constexpr int kBadInput = 2;
constexpr int kBadSimulation = 3;

double parse_number(const std::string& text, const std::string& what) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) {
    throw InputError(what + ": not a number (got '" + text + "')");
  }
  return value;
}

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
