#include "render/run_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <future>
#include <regex>

#include "render/frame_schedule.h"
#include "render/png_writer.h"
#include "sim/io/atomic_file.h"
#include "sim/io/output_folder.h"

namespace wmr {
namespace {

// Frames waiting at each hand-over: jobs (a few hundred bytes each) enough for the run to
// go on while the scene loads, images enough to absorb a slow frame and few enough that
// a 640x480 run holds a handful.
constexpr std::size_t kMaxQueuedJobs = 512;
constexpr std::size_t kMaxQueuedImages = 3;

std::string frame_name(long index) {
  char name[32];
  std::snprintf(name, sizeof name, "%06ld.png", index);
  return name;
}

// Frames of an earlier, longer run would otherwise sit after this run's last frame.
void remove_numbered_frames(const std::filesystem::path& folder) {
  static const std::regex kFrame("[0-9]{6}\\.png");
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    if (std::regex_match(entry.path().filename().string(), kFrame)) {
      std::filesystem::remove(entry.path(), ec);
    }
  }
}

}  // namespace

FrameState frame_state(const StepRecord& record) {
  const PlantState& plant = *record.plant;
  FrameState state;
  state.t = record.t;
  state.pose = plant.pose;
  state.wheel_angle_l = plant.wheel_angle_l;
  state.wheel_angle_r = plant.wheel_angle_r;
  state.reference = record.reference().pose;
  state.position_error = std::hypot(record.reference().pose.x - plant.pose.x,
                                    record.reference().pose.y - plant.pose.y);
  state.v = plant.v;
  state.w = plant.w;
  state.z = plant.z;
  state.roll = plant.roll;
  state.pitch = plant.pitch;
  return state;
}

RunRenderer::RunRenderer(const Scenario& scenario, std::filesystem::path out, FrameOutputs outputs)
    : scenario_(scenario),
      out_(std::move(out)),
      outputs_(outputs),
      frames_expected_(frame_count(scenario.duration, scenario.render.fps)) {
  // Each output opens on its own thread (x264 starts its threads) while the render
  // thread loads the scene and the run begins: errors surface at the next step.
  for (Sink which : {Sink::kPng, Sink::kVideo}) {
    if (wanted(which)) sink(which).thread = std::thread([this, which] { sink_loop(which); });
  }
  render_thread_ = std::thread([this] { render_loop(); });
}

RunRenderer::~RunRenderer() { stop_threads(); }

void RunRenderer::stop_threads() {
  {
    std::lock_guard lock(mutex_);
    aborting_ = true;
    jobs_.clear();
    for (SinkQueue& queue : sinks_) queue.images.clear();
  }
  changed_.notify_all();
  join_threads();
}

void RunRenderer::join_threads() {
  if (render_thread_.joinable()) render_thread_.join();
  for (SinkQueue& queue : sinks_) {
    if (queue.thread.joinable()) queue.thread.join();
  }
}

RunRenderer::SinkQueue& RunRenderer::sink(Sink which) {
  return sinks_[static_cast<std::size_t>(which)];
}

const RunRenderer::SinkQueue& RunRenderer::sink(Sink which) const {
  return sinks_[static_cast<std::size_t>(which)];
}

bool RunRenderer::wanted(Sink which) const {
  return which == Sink::kPng ? outputs_.frames : outputs_.video;
}

long RunRenderer::frames_written() const {
  std::lock_guard lock(mutex_);
  long written = frames_expected_;
  for (Sink which : {Sink::kPng, Sink::kVideo}) {
    if (wanted(which)) written = std::min(written, sink(which).done);
  }
  return written;
}

void RunRenderer::record_failure() {
  {
    std::lock_guard lock(mutex_);
    if (!failure_) failure_ = std::current_exception();
  }
  changed_.notify_all();
}

void RunRenderer::rethrow_failure() {
  std::lock_guard lock(mutex_);
  if (failure_) std::rethrow_exception(failure_);
}

void RunRenderer::on_step(const StepRecord& record) {
  const PlantState& plant = *record.plant;
  truth_.add(plant.pose.x, plant.pose.y);
  odometry_.add(record.odometry.x, record.odometry.y);
  while (next_frame_ < frames_expected_ &&
         frame_step(next_frame_, scenario_.render.fps, scenario_.physics.dt) <= record.step) {
    Job job;
    job.state = frame_state(record);
    job.truth.assign(truth_.points().begin() + static_cast<std::ptrdiff_t>(truth_sent_),
                     truth_.points().end());
    job.odometry.assign(odometry_.points().begin() + static_cast<std::ptrdiff_t>(odometry_sent_),
                        odometry_.points().end());
    truth_sent_ = truth_.points().size();
    odometry_sent_ = odometry_.points().size();
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [this] { return jobs_.size() < kMaxQueuedJobs || failure_; });
      if (failure_) std::rethrow_exception(failure_);
      jobs_.push_back(std::move(job));
    }
    changed_.notify_all();
    ++next_frame_;
  }
  if (record.final) {
    // The run commits its outputs after this record: a scene that cannot load (a bad
    // mesh is bad input) must stop it first.
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [this] { return scene_loaded_ || failure_; });
    if (failure_) std::rethrow_exception(failure_);
  }
}

void RunRenderer::finish() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  join_threads();
  rethrow_failure();
  if (video_) video_->finish();
}

void RunRenderer::render_loop() {
  try {
    // The meshes load on another thread while this one creates the GL context.
    std::future<RobotVisuals> visuals =
        std::async(std::launch::async, [this] { return RobotVisuals(scenario_.robot); });
    std::unique_ptr<OffscreenGlContext> context =
        make_offscreen_gl_context(scenario_.render.width, scenario_.render.height);
    renderer_ = std::make_unique<SceneRenderer>(scenario_, std::move(context), visuals.get());
    {
      std::lock_guard lock(mutex_);
      scene_loaded_ = true;
    }
    changed_.notify_all();
    // The render thread owns these; each job brings the points added since the last.
    GroundTrail truth;
    GroundTrail odometry;
    for (;;) {
      Job job;
      RgbImage image;
      {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [this] { return !jobs_.empty() || closing_ || aborting_ || failure_; });
        if (aborting_ || failure_ || jobs_.empty()) break;
        // Taken off the queue under the lock: the destructor may clear the queue.
        job = std::move(jobs_.front());
        jobs_.pop_front();
        if (!spares_.empty()) {
          image = std::move(spares_.back());
          spares_.pop_back();
        }
      }
      changed_.notify_all();  // room for the loop thread
      for (std::size_t i = 0; i + 1 < job.truth.size(); i += 2) {
        truth.add(job.truth[i], job.truth[i + 1]);
      }
      for (std::size_t i = 0; i + 1 < job.odometry.size(); i += 2) {
        odometry.add(job.odometry[i], job.odometry[i + 1]);
      }
      renderer_->render(job.state, truth, odometry, image);
      {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [this] { return !sinks_full() || aborting_ || failure_; });
        if (aborting_ || failure_) break;
        // Shared by the sinks; created and dropped under the lock only, so that its use
        // count tells the last sink done with it.
        auto shared = std::make_shared<RgbImage>(std::move(image));
        for (Sink which : {Sink::kPng, Sink::kVideo}) {
          if (wanted(which)) sink(which).images.push_back(shared);
        }
      }
      changed_.notify_all();
    }
    renderer_->context().release();
  } catch (...) {
    record_failure();
  }
  {
    std::lock_guard lock(mutex_);
    rendering_done_ = true;
  }
  changed_.notify_all();
}

bool RunRenderer::sinks_full() const {
  for (Sink which : {Sink::kPng, Sink::kVideo}) {
    if (wanted(which) && sink(which).images.size() >= kMaxQueuedImages) return true;
  }
  return false;
}

void RunRenderer::sink_loop(Sink which) {
  try {
    SinkQueue& queue = sink(which);
    if (which == Sink::kVideo) {
      create_output_folder(out_);
      video_ = std::make_unique<VideoEncoder>(out_ / "video.mp4", scenario_.render.width,
                                              scenario_.render.height, scenario_.render.fps);
    }
    for (;;) {
      std::shared_ptr<RgbImage> image;
      long index = 0;
      {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [&] {
          return !queue.images.empty() || rendering_done_ || aborting_ || failure_;
        });
        if (aborting_ || failure_ || queue.images.empty()) break;
        image = std::move(queue.images.front());
        queue.images.pop_front();
        index = queue.done;
      }
      changed_.notify_all();  // room for the render thread
      if (which == Sink::kPng) {
        write_png(*image, index);
      } else {
        video_->add_frame(*image);
      }
      {
        std::lock_guard lock(mutex_);
        ++queue.done;
        if (image.use_count() == 1) spares_.push_back(std::move(*image));  // the last sink
        image.reset();
      }
      changed_.notify_all();
    }
  } catch (...) {
    record_failure();
  }
}

void RunRenderer::write_png(const RgbImage& image, long index) {
  if (index == 0) {
    create_output_folder(out_ / "frames");
    remove_numbered_frames(out_ / "frames");
  }
  write_png_atomically(out_ / "frames" / frame_name(index), image);
}

}  // namespace wmr
