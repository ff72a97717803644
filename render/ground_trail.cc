#include "render/ground_trail.h"

namespace wmr {

void GroundTrail::add(double x, double y) {
  const double dx = x - last_x_, dy = y - last_y_;
  if (!points_.empty() && dx * dx + dy * dy < spacing_ * spacing_) return;
  points_.push_back(static_cast<float>(x));
  points_.push_back(static_cast<float>(y));
  last_x_ = x;
  last_y_ = y;
}

}  // namespace wmr
