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
#include "render/video_encoder.h"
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
/// The work overlaps on up to four threads: the loop thread only records trails and
/// copies a small state per frame (a job); a render thread draws each frame into an
/// image from a small pool; a PNG thread writes the frames and a video thread feeds the
/// encoder (opened as the recorder starts, while the scene is still loading), each image
/// going back to the pool when both are done with it. A bounded number of frames waits at each
/// hand-over (a producer blocks when a consumer falls behind: 512 jobs of a few hundred
/// bytes, 3 images), so memory stays bounded whatever the run's length.
/// Old numbered frames in OUT/frames are removed when the first frame is written.
///
/// Usage: construct, pass to execute_run() as an extra observer, then call finish().
/// A run that stops early (interrupted, diverged) keeps the frames taken so far.
class RunRenderer final : public FrameRecording {
 public:
  /// Starts the threads; the render thread creates the GL context while a helper loads
  /// the robot's visual meshes, both while the run begins, and a failure there (InputError: a bad
  /// mesh; RenderError: no GL, no font) is rethrown by the next on_step() that queues a frame, at
  /// the latest by the final record's, which waits for the scene. Nothing is written under a final
  /// name until the first frame.
  RunRenderer(const Scenario& scenario, std::filesystem::path out, FrameOutputs outputs);
  /// Stops the threads; a video not finished is removed (its temporary only).
  ~RunRenderer() override;
  RunRenderer(const RunRenderer&) = delete;
  RunRenderer& operator=(const RunRenderer&) = delete;

  /// Records trails; queues a frame when one is due. Rethrows a failure of the
  /// render, PNG or video thread (OutputError: disk full; RenderError) so that the run
  /// stops.
  /// The final record waits until the scene has loaded (or failed to).
  void on_step(const StepRecord& record) override;

  /// Waits for every queued frame, finishes the video and renames it into place.
  /// Rethrows a failure of the render, PNG or video thread. Call once, after the run.
  void finish() override;

  long frames_written() const;                               // frames rendered and written so far
  long frames_expected() const { return frames_expected_; }  // of a complete run

 private:
  struct Job {
    FrameState state;
    std::vector<float> truth;  // trail points (x, y) added since the previous job [m]
    std::vector<float> odometry;
  };
  /// One output of the frames: PNG files or the video, with its queue and thread.
  enum class Sink { kPng, kVideo };
  struct SinkQueue {
    std::deque<std::shared_ptr<RgbImage>> images;  // from the render thread, in frame order
    long done{0};                                  // images this sink has written
    std::thread thread;
  };
  SinkQueue& sink(Sink which);
  const SinkQueue& sink(Sink which) const;
  bool wanted(Sink which) const;
  void render_loop();
  void sink_loop(Sink which);
  void write_png(const RgbImage& image, long index);
  bool sinks_full() const;  // a wanted sink's queue is full; REQUIRES: mutex_ held
  void stop_threads();      // drops what waits and joins every thread
  void join_threads();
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

  std::unique_ptr<SceneRenderer> renderer_;  // render thread only
  std::unique_ptr<VideoEncoder> video_;      // video thread only

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> jobs_;          // loop -> render thread
  SinkQueue sinks_[2];            // by Sink; a sink not asked for gets no thread
  std::vector<RgbImage> spares_;  // images every sink is done with
  bool scene_loaded_{false};      // the render thread has its renderer
  bool closing_{false};           // no more jobs will come (finish)
  bool rendering_done_{false};    // the render thread has queued its last image
  bool aborting_{false};          // the destructor runs: drop what waits
  std::exception_ptr failure_;
  std::thread render_thread_;
};

}  // namespace wmr
