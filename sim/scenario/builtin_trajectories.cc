// The built-in reference paths: one registration each. A new path is its file pair in
// controller/ and one add() here.
#include <cmath>
#include <numbers>
#include <string>

#include "controller/angle.h"
#include "controller/circle_trajectory.h"
#include "controller/lemniscate_trajectory.h"
#include "controller/line_trajectory.h"
#include "controller/sampled_trajectory.h"
#include "controller/waypoint_trajectory.h"
#include "sim/io/input_error.h"
#include "sim/io/number_text.h"
#include "sim/scenario/trajectory_registry.h"

namespace wmr {
namespace {

// Below this speed a reference has no dependable heading (eq. 9 divides by the speed,
// eq. 10 by its square): 1 cm/s, slower than any motion a robot of this size tracks.
constexpr double kStopSpeed = 0.01;  // [m/s]
// Points per sample interval at which the speed of a sampled path is checked.
constexpr int kSpeedChecksPerInterval = 32;

const std::vector<double>& column(const SampleTable& table, const char* name) {
  return table.values[*table.column_index(name)];
}

SampledTrajectory sampled_path(const PathParameters& p) {
  const SampleTable& table = p.samples("file");
  return SampledTrajectory(column(table, "t"), column(table, "x"), column(table, "y"));
}

[[noreturn]] void sample_error(const SampleTable& table, std::size_t row, const std::string& what,
                               const std::string& got) {
  throw InputError(table.source + ":" + std::to_string(table.lines[row]) + ": " + what + " (got " +
                   got + ")");
}

/// A reference drives forward and never stops: the samples' path must keep its speed
/// above kStopSpeed, must not turn by pi/2 or more at a sample, and must not run against
/// its theta column (when there is one).
void check_sampled_path(const PathParameters& p) {
  const SampleTable& table = p.samples("file");
  const std::vector<double>& t = column(table, "t");
  const std::vector<double>& x = column(table, "x");
  const std::vector<double>& y = column(table, "y");
  const auto position = [&](std::size_t i) { return Eigen::Vector2d(x[i], y[i]); };
  for (std::size_t i = 1; i < table.rows(); ++i) {
    if (position(i) == position(i - 1)) {
      sample_error(table, i,
                   "the path stops: this sample repeats the position of the one before it",
                   "x = " + readable_text(x[i]) + ", y = " + readable_text(y[i]));
    }
  }
  const SampledTrajectory path = sampled_path(p);
  const SampledTrajectory::Slowest slowest = path.slowest(kSpeedChecksPerInterval);
  if (slowest.speed < kStopSpeed) {
    sample_error(table, slowest.sample,
                 "the path stops: its speed falls below " + readable_text(kStopSpeed) +
                     " m/s at t = " + readable_text(t.front() + slowest.time) +
                     " s, from this sample on",
                 readable_text(slowest.speed) + " m/s");
  }
  for (std::size_t i = 1; i + 1 < table.rows(); ++i) {
    const Eigen::Vector2d in = position(i) - position(i - 1);
    const Eigen::Vector2d out = position(i + 1) - position(i);
    if (in.dot(out) <= 0.0) {
      const double turn = std::abs(std::atan2(in.x() * out.y() - in.y() * out.x(), in.dot(out)));
      sample_error(table, i,
                   "the path reverses: its direction turns by pi/2 or more at this sample",
                   readable_text(turn) + " rad");
    }
  }
  if (const auto theta = table.column_index("theta")) {
    for (std::size_t i = 0; i < table.rows(); ++i) {
      const double heading = path.sample(t[i] - t.front()).pose.theta;
      const double given = table.values[*theta][i];
      if (std::abs(wrap_angle(given - heading)) > std::numbers::pi / 2.0) {
        sample_error(table, i,
                     "the path runs backward: theta is more than pi/2 from its direction of "
                     "travel, " +
                         readable_text(heading) + " rad",
                     readable_text(given));
      }
    }
  }
}

}  // namespace

TrajectoryRegistry& trajectory_registry() {
  static TrajectoryRegistry registry = [] {
    TrajectoryRegistry r;
    r.add({"line",
           "a straight line from start at constant speed",
           {{"speed", "m/s", Bound::kPositive, std::nullopt, "reference speed"}},
           [](const Pose2& start, const PathParameters& p) {
             return std::make_unique<LineTrajectory>(start, p.number("speed"));
           },
           // Its speeds never change: one control period will do.
           [](const PathParameters&) { return 0.0; }});
    r.add({"circle",
           "a circle of radius speed / angular_speed through start, turning left for w > 0",
           {{"speed", "m/s", Bound::kPositive, std::nullopt, "reference speed"},
            {"angular_speed", "rad/s", Bound::kNonZero, std::nullopt, "reference turn rate"}},
           [](const Pose2& start, const PathParameters& p) {
             return std::make_unique<CircleTrajectory>(start, p.number("speed"),
                                                       p.number("angular_speed"));
           },
           [](const PathParameters& p) {
             return 2.0 * std::numbers::pi / std::abs(p.number("angular_speed"));
           }});
    r.add({"figure_eight",
           "Gerono's lemniscate whose crossing point is start",
           {{"half_width", "m", Bound::kPositive, std::nullopt, "half-width A of the figure"},
            {"period", "s", Bound::kPositive, std::nullopt, "time per loop"}},
           [](const Pose2& start, const PathParameters& p) {
             return std::make_unique<LemniscateTrajectory>(start, p.number("half_width"),
                                                           p.number("period"));
           },
           [](const PathParameters& p) { return p.number("period"); }});
    const auto sampled_end = [](const PathParameters& p) { return sampled_path(p).end_time(); };
    r.add(
        {.name = "csv",
         .doc = "timed samples of a path read from a CSV file, joined by not-a-knot cubic "
                "splines x(t), y(t) (C²); the reference starts at the first sample and must "
                "keep driving forward: speed >= 0.01 m/s throughout, no turn of pi/2 or more "
                "at a sample",
         .parameters = {sample_file_parameter(
             "file", {{"t", "x", "y"}, {"theta"}, 4},
             "the samples: t [s], x, y [m] and optionally theta [rad], which is only checked "
             "against the direction of travel (to within pi/2): the heading comes from the "
             "path (eq. 9)")},
         .make = [](const Pose2&, const PathParameters& p) -> std::unique_ptr<ReferenceTrajectory> {
           return std::make_unique<SampledTrajectory>(sampled_path(p));
         },
         .repeat_period = sampled_end,
         .end_time = sampled_end,
         .end_key = "file",
         .check = check_sampled_path,
         .uses_start = false});
    const auto waypoint_path = [](const PathParameters& p) {
      return WaypointTrajectory(p.points("points"), p.number("speed"));
    };
    const auto waypoint_end = [waypoint_path](const PathParameters& p) {
      return waypoint_path(p).end_time();
    };
    r.add({.name = "waypoints",
           .doc = "a natural cubic spline (C²) through points over their chord length, driven "
                  "from the first point at constant speed (reparameterised by arc length: "
                  "exact to rounding)",
           .parameters = {points_parameter("points", "m", 2,
                                           "the points [x, y] the path passes through, in order"),
                          {"speed", "m/s", Bound::kPositive, std::nullopt,
                           "reference speed along the path"}},
           .make = [waypoint_path](const Pose2&, const PathParameters& p)
               -> std::unique_ptr<ReferenceTrajectory> {
             return std::make_unique<WaypointTrajectory>(waypoint_path(p));
           },
           .repeat_period = waypoint_end,
           .end_time = waypoint_end,
           .end_key = "points",
           .uses_start = false});
    return r;
  }();
  return registry;
}

}  // namespace wmr
