#pragma once

#include <vector>

namespace wmr {

/// A path on the ground as a polyline, thinned as it grows: a point is kept when it
/// lies at least `spacing` from the last one kept, so a long run stays small while
/// curves stay smooth at any zoom a frame uses.
class GroundTrail {
 public:
  explicit GroundTrail(double spacing = 0.02) : spacing_(spacing) {}  // spacing [m]

  void add(double x, double y);
  const std::vector<float>& points() const { return points_; }  // x, y pairs [m]
  bool empty() const { return points_.empty(); }

 private:
  double spacing_;  // [m]
  std::vector<float> points_;
  double last_x_{0.0};
  double last_y_{0.0};
};

}  // namespace wmr
