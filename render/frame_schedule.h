#pragma once

namespace wmr {

/// When frames are taken, in simulated time (never wall time).
///
/// Frame k (k = 0, 1, ...) shows the run at t_k = k / fps; the frames cover
/// [0, duration): frame 0 is the initial state, the state at t = duration is not a
/// frame. So there are N = ceil(duration fps) frames (duration fps rounded to
/// the nearest integer first when within 1e-9 of it): 3 s at 30 fps gives 90 frames,
/// t = 0 ... 89/30 s, and a video of N frames at fps lasts exactly `duration`.
/// Each frame shows the physics record nearest to t_k: step round(t_k / dt).
long frame_count(double duration, double fps);  // duration [s] >= 0, fps [1/s] > 0

/// t_k [s].
double frame_time(long k, double fps);

/// The physics step whose record frame k shows: round(t_k / dt).
long frame_step(long k, double fps, double dt);

}  // namespace wmr
