// The built-in reference paths: one registration each. A new path is its file pair in
// controller/ and one add() here.
#include <cmath>
#include <numbers>

#include "controller/circle_trajectory.h"
#include "controller/lemniscate_trajectory.h"
#include "controller/line_trajectory.h"
#include "sim/scenario/trajectory_registry.h"

namespace wmr {

TrajectoryRegistry& trajectory_registry() {
  static TrajectoryRegistry registry = [] {
    TrajectoryRegistry r;
    r.add({"line",
           "a straight line from start at constant speed",
           {{"speed", "m/s", Bound::kPositive, std::nullopt, "reference speed"}},
           [](const Pose2& start, const ParameterValues& p) {
             return std::make_unique<LineTrajectory>(start, p.number("speed"));
           },
           // Its speeds never change: one control period will do.
           [](const ParameterValues&) { return 0.0; }});
    r.add({"circle",
           "a circle of radius speed / angular_speed through start, turning left for w > 0",
           {{"speed", "m/s", Bound::kPositive, std::nullopt, "reference speed"},
            {"angular_speed", "rad/s", Bound::kNonZero, std::nullopt, "reference turn rate"}},
           [](const Pose2& start, const ParameterValues& p) {
             return std::make_unique<CircleTrajectory>(start, p.number("speed"),
                                                       p.number("angular_speed"));
           },
           [](const ParameterValues& p) {
             return 2.0 * std::numbers::pi / std::abs(p.number("angular_speed"));
           }});
    r.add({"figure_eight",
           "Gerono's lemniscate whose crossing point is start",
           {{"half_width", "m", Bound::kPositive, std::nullopt, "half-width A of the figure"},
            {"period", "s", Bound::kPositive, std::nullopt, "time per loop"}},
           [](const Pose2& start, const ParameterValues& p) {
             return std::make_unique<LemniscateTrajectory>(start, p.number("half_width"),
                                                           p.number("period"));
           },
           [](const ParameterValues& p) { return p.number("period"); }});
    return r;
  }();
  return registry;
}

}  // namespace wmr
