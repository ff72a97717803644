#include "controller/reference_limits_check.h"

#include <algorithm>
#include <cmath>

namespace wmr {

ReferencePeaks reference_peaks(const ReferenceTrajectory& reference, double duration, double step) {
  ReferencePeaks peaks;
  // A peak moves only for a value larger by more than round-off, so that the time reported
  // is the first at which a constant speed (or turn rate) is reached.
  constexpr double kRoundOff = 1e-12;
  const auto samples = static_cast<long>(std::ceil(duration / step));
  for (long i = 0; i <= samples; ++i) {
    const double t = std::min(duration, static_cast<double>(i) * step);
    const ReferenceSample s = reference.sample(t);
    if (std::abs(s.u_r) > peaks.u_r_max * (1.0 + kRoundOff)) {
      peaks.u_r_max = std::abs(s.u_r);
      peaks.t_u_max = t;
    }
    if (std::abs(s.w_r) > peaks.w_r_max * (1.0 + kRoundOff)) {
      peaks.w_r_max = std::abs(s.w_r);
      peaks.t_w_max = t;
    }
  }
  return peaks;
}

bool reference_within_limits(const ReferencePeaks& peaks, const CommandLimits& limits) {
  // A relative slack of 1e-9 lets a reference that sits exactly on a limit pass.
  return peaks.u_r_max <= limits.v_max * (1.0 + 1e-9) &&
         peaks.w_r_max <= limits.w_max * (1.0 + 1e-9);
}

}  // namespace wmr
