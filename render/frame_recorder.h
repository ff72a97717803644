#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "render/frame_recording.h"
#include "render/ground_trail.h"
#include "render/rgb_image.h"
#include "render/scene_renderer.h"
#include "sim/run/simulation.h"
#include "sim/scenario/scenario.h"

namespace wmr {

/// What a frame shows of `record`: the true pose, wheel angles and velocities, the
/// reference and the position error at that step.
FrameState frame_state(const StepRecord& record);

/// A RunObserver that renders the run (SceneRenderer) at render.fps of simulated time
/// (render/frame_schedule.h: frame k shows step round(k / fps / dt), frames cover
/// [0, duration)) and writes PNG frames and/or an MP4 video, each file atomically.
///
/// Three threads overlap: the loop thread only records trails and copies a small state
/// per frame; a render thread draws each frame into an image from a small pool; an
/// encode thread writes the PNG and feeds the video encoder, then hands the image back.
/// At most a few frames wait at each hand-over (a producer blocks when its consumer
/// falls behind), so memory stays bounded whatever the run's length.
/// Old numbered frames in OUT/frames are removed when the first frame is written.
///
/// Usage: construct, pass to execute_run() as an extra observer, then call finish().
/// A run that stops early (interrupted, diverged) keeps the frames taken so far.
class FrameRecorder final : public FrameRecording {
 public:
  /// Loads the robot's visual meshes and creates the GL context (on the calling
  /// thread, so that errors surface before the run). Nothing is written until the
  /// first frame. Throws RenderError (bad mesh, no GL, no font).
  FrameRecorder(const Scenario& scenario, std::filesystem::path out, FrameOutputs outputs);
  /// Stops the threads; a video not finished is removed (its temporary only).
  ~FrameRecorder() override;
  FrameRecorder(const FrameRecorder&) = delete;
  FrameRecorder& operator=(const FrameRecorder&) = delete;

  /// Records trails; queues a frame when one is due. Rethrows a failure of the
  /// render or encode thread (OutputError: disk full; RenderError) so that the run stops.
  void on_step(const StepRecord& record) override;

  /// Waits for every queued frame, finishes the video and renames it into place.
  /// Rethrows a failure of the render or encode thread. Call once, after the run.
  void finish() override;

  long frames_written() const;                               // frames rendered and written so far
  long frames_expected() const { return frames_expected_; }  // of a complete run

 private:
  struct Job {
    FrameState state;
    std::vector<float> truth;  // trail points (x, y) added since the previous job [m]
    std::vector<float> odometry;
  };
  void render_loop();
  void encode_loop();
  void encode(const RgbImage& image);
  void record_failure();
  void rethrow_failure();

  const Scenario& scenario_;
  std::filesystem::path out_;
  FrameOutputs outputs_;
  long frames_expected_;
  long next_frame_{0};  // index of the next frame to queue
  GroundTrail truth_;   // loop-thread copies, to find the points each job adds
  GroundTrail odometry_;
  std::size_t truth_sent_{0};  // floats of each trail already sent
  std::size_t odometry_sent_{0};

  std::unique_ptr<SceneRenderer> renderer_;  // render thread only, after construction
  struct Outputs;
  std::unique_ptr<Outputs> files_;  // encode thread only: video, frame index

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> jobs_;          // loop -> render thread
  std::deque<RgbImage> images_;   // render -> encode thread, in frame order
  std::vector<RgbImage> spares_;  // images the encode thread is done with
  bool closing_{false};           // no more jobs will come (finish)
  bool rendering_done_{false};    // the render thread has queued its last image
  bool aborting_{false};          // the destructor runs: drop what waits
  long written_{0};
  std::exception_ptr failure_;
  std::thread render_thread_;
  std::thread encode_thread_;
};

}  // namespace wmr
