#include "render/camera.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace wmr {
namespace {

constexpr double kFieldOfView = 50.0 * std::numbers::pi / 180.0;  // vertical [rad]

Eigen::Matrix4d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                        const Eigen::Vector3d& up) {
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4d perspective(double fov_y, double aspect, double near, double far) {
  const double f = 1.0 / std::tan(fov_y / 2);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (far + near) / (near - far);
  m(2, 3) = 2 * far * near / (near - far);
  m(3, 2) = -1;
  return m;
}

Eigen::Matrix4d orthographic(double left, double right, double bottom, double top, double near,
                             double far) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = 2 / (right - left);
  m(1, 1) = 2 / (top - bottom);
  m(2, 2) = -2 / (far - near);
  m(0, 3) = -(right + left) / (right - left);
  m(1, 3) = -(top + bottom) / (top - bottom);
  m(2, 3) = -(far + near) / (far - near);
  return m;
}

}  // namespace

Eigen::Vector2d CameraView::project(const Eigen::Vector3d& world, int width, int height) const {
  const Eigen::Vector4d clip = projection * view * world.homogeneous();
  const Eigen::Vector2d ndc = clip.head<2>() / clip.w();
  return {(ndc.x() + 1) / 2 * width, (1 - ndc.y()) / 2 * height};
}

CameraView look_at_camera(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, double fov_y,
                          double aspect) {
  return {look_at(eye, target, Eigen::Vector3d::UnitZ()), perspective(fov_y, aspect, 0.05, 200.0)};
}

CameraView follow_camera(const Pose2& robot, double aspect, double scale) {
  const Eigen::Vector3d position(robot.x, robot.y, 0.0);
  const Eigen::Vector3d heading(std::cos(robot.theta), std::sin(robot.theta), 0.0);
  const Eigen::Vector3d right(std::sin(robot.theta), -std::cos(robot.theta), 0.0);
  // Behind and to the right: the right wheel's spokes and marker stay in view.
  return look_at_camera(position - (2.4 * scale) * heading + (1.2 * scale) * right +
                            Eigen::Vector3d(0, 0, 1.6 * scale),
                        position + (0.8 * scale) * heading + Eigen::Vector3d(0, 0, 0.1 * scale),
                        kFieldOfView, aspect);
}

CameraView top_camera(const GroundBounds& bounds, double aspect) {
  const double cx = (bounds.x_min + bounds.x_max) / 2;
  const double cy = (bounds.y_min + bounds.y_max) / 2;
  double half_w = std::max((bounds.x_max - bounds.x_min) / 2, 0.5);
  double half_h = std::max((bounds.y_max - bounds.y_min) / 2, 0.5);
  if (half_w / half_h < aspect) {
    half_w = half_h * aspect;
  } else {
    half_h = half_w / aspect;
  }
  // Eye above the centre looking down -z with world y as the image's up.
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view(0, 3) = -cx;
  view(1, 3) = -cy;
  view(2, 3) = -50.0;
  return {view, orthographic(-half_w, half_w, -half_h, half_h, 1.0, 100.0)};
}

CameraView fixed_camera(const std::array<double, 3>& eye, const std::array<double, 3>& target,
                        double aspect) {
  return look_at_camera(Eigen::Vector3d(eye[0], eye[1], eye[2]),
                        Eigen::Vector3d(target[0], target[1], target[2]), kFieldOfView, aspect);
}

}  // namespace wmr
