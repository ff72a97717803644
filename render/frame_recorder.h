#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "render/ground_trail.h"
#include "render/scene_renderer.h"
#include "sim/run/simulation.h"
#include "sim/scenario/scenario.h"

namespace wmr {

/// What a FrameRecorder writes.
struct FrameOutputs {
  bool frames{false};  // OUT/frames/000000.png, 000001.png, ...
  bool video{false};   // OUT/video.mp4
};

/// A RunObserver that renders the run (SceneRenderer) at render.fps of simulated time
/// (render/frame_schedule.h: frame k shows step round(k / fps / dt), frames cover
/// [0, duration)) and writes PNG frames and/or an MP4 video, each file atomically.
///
/// The loop thread only records trails and copies a small state per frame; a worker
/// thread renders and encodes, so simulation and rendering overlap. At most a few
/// frames wait in between (the loop blocks when the worker falls behind).
/// Old numbered frames in OUT/frames are removed when the first frame is written.
///
/// Usage: construct, pass to execute_run() as an extra observer, then call finish().
/// A run that stops early (interrupted, diverged) keeps the frames taken so far.
class FrameRecorder final : public RunObserver {
 public:
  /// Loads the robot's visual meshes and creates the GL context (on the calling
  /// thread, so that errors surface before the run). Nothing is written until the
  /// first frame. Throws RenderError (bad mesh, no GL, no font).
  FrameRecorder(const Scenario& scenario, std::filesystem::path out, FrameOutputs outputs);
  /// Stops the worker; a video not finished is removed (its temporary only).
  ~FrameRecorder() override;
  FrameRecorder(const FrameRecorder&) = delete;
  FrameRecorder& operator=(const FrameRecorder&) = delete;

  /// Records trails; queues a frame when one is due. Rethrows a failure of the
  /// worker (OutputError: disk full; RenderError) so that the run stops.
  void on_step(const StepRecord& record) override;

  /// Waits for every queued frame, finishes the video and renames it into place.
  /// Rethrows a failure of the worker. Call once, after the run.
  void finish();

  long frames_written() const;                               // frames rendered and written so far
  long frames_expected() const { return frames_expected_; }  // of a complete run

 private:
  struct Job {
    FrameState state;
    std::vector<float> truth;  // trail points (x, y) added since the previous job [m]
    std::vector<float> odometry;
  };
  void worker_loop();
  void write_frame(const Job& job);
  void rethrow_worker_failure();

  const Scenario& scenario_;
  std::filesystem::path out_;
  FrameOutputs outputs_;
  long frames_expected_;
  long next_frame_{0};  // index of the next frame to queue
  GroundTrail truth_;   // loop-thread copies, to find the points each job adds
  GroundTrail odometry_;
  std::size_t truth_sent_{0};  // floats of each trail already sent
  std::size_t odometry_sent_{0};

  std::unique_ptr<SceneRenderer> renderer_;  // used by the worker only, after construction
  struct Outputs;
  std::unique_ptr<Outputs> files_;  // worker side: trails, video, counters

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> queue_;
  bool closing_{false};
  long written_{0};
  std::exception_ptr failure_;
  std::thread worker_;
};

}  // namespace wmr
