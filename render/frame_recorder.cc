#include "render/frame_recorder.h"

#include <cmath>
#include <cstdio>
#include <regex>

#include "render/frame_schedule.h"
#include "render/png_writer.h"
#include "render/video_encoder.h"
#include "sim/io/atomic_file.h"
#include "sim/io/output_folder.h"

namespace wmr {
namespace {

// Frames waiting at each hand-over: enough to absorb a slow frame, few enough that a
// 640x480 run holds a handful of images.
constexpr std::size_t kMaxQueuedJobs = 4;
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

struct FrameRecorder::Outputs {
  std::unique_ptr<VideoEncoder> video;
  bool started{false};
  long index{0};
};

FrameRecorder::FrameRecorder(const Scenario& scenario, std::filesystem::path out,
                             FrameOutputs outputs)
    : scenario_(scenario),
      out_(std::move(out)),
      outputs_(outputs),
      frames_expected_(frame_count(scenario.duration, scenario.render.fps)),
      renderer_(std::make_unique<SceneRenderer>(
          scenario, make_offscreen_gl_context(scenario.render.width, scenario.render.height))),
      files_(std::make_unique<Outputs>()) {
  renderer_->context().release();
  render_thread_ = std::thread([this] { render_loop(); });
  encode_thread_ = std::thread([this] { encode_loop(); });
}

FrameRecorder::~FrameRecorder() {
  {
    std::lock_guard lock(mutex_);
    aborting_ = true;
    jobs_.clear();
    images_.clear();
  }
  changed_.notify_all();
  if (render_thread_.joinable()) render_thread_.join();
  if (encode_thread_.joinable()) encode_thread_.join();
}

long FrameRecorder::frames_written() const {
  std::lock_guard lock(mutex_);
  return written_;
}

void FrameRecorder::record_failure() {
  {
    std::lock_guard lock(mutex_);
    if (!failure_) failure_ = std::current_exception();
  }
  changed_.notify_all();
}

void FrameRecorder::rethrow_failure() {
  std::lock_guard lock(mutex_);
  if (failure_) std::rethrow_exception(failure_);
}

void FrameRecorder::on_step(const StepRecord& record) {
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
}

void FrameRecorder::finish() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  if (render_thread_.joinable()) render_thread_.join();
  if (encode_thread_.joinable()) encode_thread_.join();
  rethrow_failure();
  if (files_->video) files_->video->finish();
}

void FrameRecorder::render_loop() {
  try {
    renderer_->context().make_current();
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
        changed_.wait(
            lock, [this] { return images_.size() < kMaxQueuedImages || aborting_ || failure_; });
        if (aborting_ || failure_) break;
        images_.push_back(std::move(image));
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

void FrameRecorder::encode_loop() {
  try {
    for (;;) {
      RgbImage image;
      {
        std::unique_lock lock(mutex_);
        changed_.wait(
            lock, [this] { return !images_.empty() || rendering_done_ || aborting_ || failure_; });
        if (aborting_ || failure_ || images_.empty()) break;
        image = std::move(images_.front());
        images_.pop_front();
      }
      changed_.notify_all();  // room for the render thread
      encode(image);
      {
        std::lock_guard lock(mutex_);
        ++written_;
        spares_.push_back(std::move(image));
      }
      changed_.notify_all();
    }
  } catch (...) {
    record_failure();
  }
}

void FrameRecorder::encode(const RgbImage& image) {
  Outputs& files = *files_;
  if (!files.started) {
    create_output_folder(out_);
    if (outputs_.frames) {
      create_output_folder(out_ / "frames");
      remove_numbered_frames(out_ / "frames");
    }
    if (outputs_.video) {
      files.video = std::make_unique<VideoEncoder>(out_ / "video.mp4", scenario_.render.width,
                                                   scenario_.render.height, scenario_.render.fps);
    }
    files.started = true;
  }
  if (outputs_.frames) write_png_atomically(out_ / "frames" / frame_name(files.index), image);
  if (files.video) files.video->add_frame(image);
  ++files.index;
}

}  // namespace wmr
