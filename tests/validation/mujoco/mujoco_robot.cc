#include "tests/validation/mujoco/mujoco_robot.h"

#include <algorithm>
#include <sstream>

namespace mujoco_twin {
namespace {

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

}  // namespace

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

RootFrame root_frame(const mjData* d, const RobotLayout& robot) {
  RootFrame frame;
  frame.origin = vec(d->qpos + robot.root_qpos);
  mju_quat2Mat(frame.R.data(), d->qpos + robot.root_qpos + 3);
  return frame;
}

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

}  // namespace mujoco_twin
