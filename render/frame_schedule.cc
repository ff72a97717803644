#include "render/frame_schedule.h"

#include <algorithm>
#include <cmath>

namespace wmr {

long frame_count(double duration, double fps) {
  const double frames = duration * fps;
  const double nearest = std::round(frames);
  if (std::abs(frames - nearest) < 1e-9 * std::max(1.0, nearest)) return std::lround(nearest);
  return std::lround(std::ceil(frames));
}

double frame_time(long k, double fps) { return static_cast<double>(k) / fps; }

long frame_step(long k, double fps, double dt) { return std::lround(frame_time(k, fps) / dt); }

}  // namespace wmr
