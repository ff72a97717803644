#include "controller/sampled_trajectory.h"

#include <stdexcept>
#include <string>

namespace wmr {
namespace {

double first_time(const std::vector<double>& times, std::size_t x_size, std::size_t y_size) {
  if (times.size() != x_size || times.size() != y_size) {
    throw std::invalid_argument("sampled trajectory: " + std::to_string(times.size()) + " times, " +
                                std::to_string(x_size) + " x and " + std::to_string(y_size) +
                                " y values");
  }
  if (times.size() < 4) {
    throw std::invalid_argument("sampled trajectory: needs at least 4 samples, got " +
                                std::to_string(times.size()));
  }
  return times.front();
}

}  // namespace

SampledTrajectory::SampledTrajectory(std::vector<double> times, std::vector<double> x,
                                     std::vector<double> y)
    : start_time_(first_time(times, x.size(), y.size())),
      x_(times, std::move(x), SplineEnds::kNotAKnot),
      y_(std::move(times), std::move(y), SplineEnds::kNotAKnot) {}

PathDerivatives SampledTrajectory::path_at(double t) const {
  const double time = start_time_ + t;
  const std::size_t piece = x_.piece_of(time);
  const CubicSpline::Derivatives x = x_.on_piece(piece, time);
  const CubicSpline::Derivatives y = y_.on_piece(piece, time);
  return {{x.value, y.value}, {x.first, y.first}, {x.second, y.second}};
}

double SampledTrajectory::end_time() const { return x_.knots().back() - start_time_; }

SampledTrajectory::Slowest SampledTrajectory::slowest(int per_interval) const {
  const std::vector<double>& knots = x_.knots();
  Slowest slowest{path_at(end_time()).velocity.norm(), end_time(), knots.size() - 1};
  for (std::size_t i = 0; i + 1 < knots.size(); ++i) {
    const double h = knots[i + 1] - knots[i];
    for (int k = 0; k < per_interval; ++k) {
      const double time = knots[i] + h * k / per_interval;
      const double speed =
          Eigen::Vector2d(x_.on_piece(i, time).first, y_.on_piece(i, time).first).norm();
      if (speed < slowest.speed) slowest = {speed, time - start_time_, i};
    }
  }
  return slowest;
}

}  // namespace wmr
