#include "render/view_scale.h"

#include <algorithm>
#include <cmath>

namespace wmr {
namespace {

float line_width(float paper_width, float least, double ratio, CameraMode camera) {
  if (camera == CameraMode::kFollow) return paper_width;
  return std::max(least, static_cast<float>(paper_width * ratio));
}

}  // namespace

float ViewScale::reference_path_width(CameraMode camera) const {
  return line_width(3.0f, 2.0f, ratio, camera);
}

float ViewScale::truth_trail_width(CameraMode camera) const {
  return line_width(4.0f, 2.0f, ratio, camera);
}

float ViewScale::odometry_trail_width(CameraMode camera) const {
  return line_width(2.0f, 1.0f, ratio, camera);
}

ViewScale view_scale(double track_width, const Eigen::AlignedBox3d& rest_bounds) {
  const double length = rest_bounds.isEmpty() ? 0.0 : rest_bounds.sizes().x();
  // To the millimetre: float noise in a mesh file must not move the camera.
  const double size = std::round(std::max(track_width, length) * 1000.0) / 1000.0;
  if (!(size > 0.0)) return {};
  return {size, size / kPaperRobotSize};
}

}  // namespace wmr
