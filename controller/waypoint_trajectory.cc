#include "controller/waypoint_trajectory.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace wmr {
namespace {

// 5-point Gauss-Legendre on [-1, 1]: exact for polynomials up to degree 9.
constexpr std::array<double, 5> kNodes = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                          0.5384693101056831, 0.9061798459386640};
constexpr std::array<double, 5> kWeights = {0.2369268850561891, 0.4786286704993665,
                                            0.5688888888888889, 0.4786286704993665,
                                            0.2369268850561891};
constexpr int kSubintervals = 8;         // per waypoint interval
constexpr double kArcTolerance = 1e-12;  // [m]

/// s_i: the cumulative chord length at each point.
std::vector<double> chord_parameters(const std::vector<Eigen::Vector2d>& points, double speed) {
  if (!(std::isfinite(speed) && speed > 0.0)) {
    throw std::invalid_argument("waypoint trajectory: speed must be > 0, got " +
                                std::to_string(speed));
  }
  if (points.size() < 2) {
    throw std::invalid_argument("waypoint trajectory: needs at least 2 points, got " +
                                std::to_string(points.size()));
  }
  std::vector<double> s{0.0};
  for (std::size_t i = 1; i < points.size(); ++i) {
    if (!points[i].allFinite() || !points[i - 1].allFinite()) {
      throw std::invalid_argument("waypoint trajectory: point " + std::to_string(i) +
                                  " is not finite");
    }
    // hypot: no underflow to 0 for points that differ, no overflow short of the range.
    const double chord =
        std::hypot(points[i].x() - points[i - 1].x(), points[i].y() - points[i - 1].y());
    if (!(chord > 0.0)) {
      throw std::invalid_argument("waypoint trajectory: point " + std::to_string(i) +
                                  " repeats the one before it");
    }
    s.push_back(s.back() + chord);
    if (!std::isfinite(s.back())) {
      throw std::invalid_argument("waypoint trajectory: the points up to " + std::to_string(i) +
                                  " span more than the range of a double");
    }
  }
  return s;
}

std::vector<double> coordinate(const std::vector<Eigen::Vector2d>& points, int axis) {
  std::vector<double> out;
  for (const Eigen::Vector2d& p : points) out.push_back(p[axis]);
  return out;
}

}  // namespace

WaypointTrajectory::WaypointTrajectory(const std::vector<Eigen::Vector2d>& points, double speed)
    : speed_(speed),
      x_(chord_parameters(points, speed), coordinate(points, 0), SplineEnds::kNatural),
      y_(x_.knots(), coordinate(points, 1), SplineEnds::kNatural) {
  arc_at_point_.push_back(0.0);
  arc_at_panel_.push_back(0.0);
  const std::vector<double>& s = x_.knots();
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    const double width = (s[i + 1] - s[i]) / kSubintervals;
    for (int k = 0; k < kSubintervals; ++k) {
      const double to = k + 1 == kSubintervals ? s[i + 1] : s[i] + (k + 1) * width;
      arc_at_panel_.push_back(arc_at_panel_.back() + arc_on_piece(i, s[i] + k * width, to, 1));
    }
    arc_at_point_.push_back(arc_at_panel_.back());
  }
}

WaypointTrajectory::Geometry WaypointTrajectory::geometry(std::size_t piece, double s) const {
  const CubicSpline::Derivatives x = x_.on_piece(piece, s);
  const CubicSpline::Derivatives y = y_.on_piece(piece, s);
  return {{x.value, y.value}, {x.first, y.first}, {x.second, y.second}};
}

double WaypointTrajectory::arc_on_piece(std::size_t piece, double from, double to,
                                        int subintervals) const {
  const double width = (to - from) / subintervals;
  double arc = 0.0;
  for (int k = 0; k < subintervals; ++k) {
    const double centre = from + (k + 0.5) * width;
    for (std::size_t q = 0; q < kNodes.size(); ++q) {
      arc += kWeights[q] * geometry(piece, centre + 0.5 * width * kNodes[q]).first.norm();
    }
  }
  return 0.5 * width * arc;
}

double WaypointTrajectory::parameter_at(double arc) const {
  const auto after = std::upper_bound(arc_at_point_.begin(), arc_at_point_.end(), arc);
  const std::size_t piece =
      std::min<std::size_t>(static_cast<std::size_t>(std::max<std::ptrdiff_t>(
                                0, std::distance(arc_at_point_.begin(), after) - 1)),
                            arc_at_point_.size() - 2);
  const std::vector<double>& s = x_.knots();
  // Newton on sigma(s) = arc, kept inside a bracket that bisection shrinks.
  double low = s[piece];
  double high = s[piece + 1];
  const double piece_width = high - low;
  const double a0 = arc_at_point_[piece];
  const double a1 = arc_at_point_[piece + 1];
  double guess = low + (high - low) * (arc - a0) / (a1 - a0);
  // sigma(guess): the table up to the panel that holds it, then the part of that panel.
  const int panel = std::clamp(static_cast<int>((guess - low) / piece_width * kSubintervals), 0,
                               kSubintervals - 1);
  const double panel_start = low + panel * (piece_width / kSubintervals);  // as in the table
  double arc_at_guess = arc_at_panel_[piece * kSubintervals + static_cast<std::size_t>(panel)] +
                        arc_on_piece(piece, panel_start, guess, 1);
  for (int iteration = 0; iteration < 100; ++iteration) {
    const double residual = arc_at_guess - arc;
    if (std::abs(residual) <= kArcTolerance) break;
    (residual > 0.0 ? high : low) = guess;
    const double slope = geometry(piece, guess).first.norm();
    const double proposed = guess - residual / slope;
    const double next =
        slope > 0.0 && proposed > low && proposed < high ? proposed : 0.5 * (low + high);
    // sigma(next) from sigma(guess): the step's own arc, on subintervals no wider than
    // those of a whole piece (a Newton step near the root is one Gauss-Legendre panel,
    // not a fresh integral from the knot).
    const int panels = std::clamp(
        static_cast<int>(std::ceil(kSubintervals * std::abs(next - guess) / piece_width)), 1,
        kSubintervals);
    arc_at_guess += arc_on_piece(piece, guess, next, panels);
    guess = next;
    if (high - low <= 1e-15 * std::max(1.0, high)) break;
  }
  return guess;
}

PathDerivatives WaypointTrajectory::path_at(double t) const {
  const double arc = speed_ * t;
  const std::vector<double>& s = x_.knots();
  // Past either end: straight on along the end tangent (the natural ends have P'' = 0).
  if (arc <= 0.0 || arc >= length()) {
    const bool before = arc <= 0.0;
    const std::size_t piece = before ? 0 : s.size() - 2;
    const Geometry end = geometry(piece, before ? s.front() : s.back());
    const Eigen::Vector2d tangent = end.first.normalized();
    const double beyond = before ? arc : arc - length();
    return {end.position + beyond * tangent, speed_ * tangent, Eigen::Vector2d::Zero()};
  }
  const double parameter = parameter_at(arc);
  const Geometry g = geometry(x_.piece_of(parameter), parameter);
  const double norm = g.first.norm();
  const double rate = speed_ / norm;  // s'
  const double rate_dot = -speed_ * speed_ * g.first.dot(g.second) / (norm * norm * norm * norm);
  return {g.position, g.first * rate, g.second * rate * rate + g.first * rate_dot};
}

}  // namespace wmr
