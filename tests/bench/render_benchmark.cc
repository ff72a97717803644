// Benchmark of off-screen rendering (a command, not a test; see render/README.md):
//   1. render + readback of one 640x480 frame (SceneRenderer, llvmpipe on one thread
//      unless LP_NUM_THREADS is set), PNG encoding alone;
//   2. wall time of a 60 s scenario headless, with PNG frames and with video at 30 fps,
//      printed as ratios to the headless run measured in the same process.
// Usage: render_benchmark [SCENARIO.yaml] [--mode kinematic|physics] [--frames N]
//                         [--frame-rate-only]   (1. alone: tools/dev/bench heavy_mesh)
//
// With --serial-limit SCENARIO.yaml it prints instead the serial limit of that
// scenario's `--frames --video` (tools/dev/bench frames): its frames rendered bare, one
// after another (SceneRenderer into images, llvmpipe with its default threads, as
// `wmrsim run` has it), then x264 veryfast encoding them (VideoEncoder), then FFmpeg's
// PNG encoder at compression level 1 writing them to files, each stage timed alone.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

extern "C" {
#include <libavcodec/avcodec.h>
}

#include <fstream>

#include "render/frame_schedule.h"
#include "render/gl_context.h"
#include "render/png_writer.h"
#include "render/run_renderer.h"
#include "render/scene_renderer.h"
#include "render/video_encoder.h"
#include "sim/execution/run_execution.h"
#include "sim/scenario/scenario_loader.h"

namespace {

double thread_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

// CPU time of the whole process, all threads (llvmpipe's and x264's included) [s].
double process_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double timed_run(const wmr::Scenario& scenario, const std::filesystem::path& out,
                 wmr::FrameOutputs outputs) {
  std::filesystem::remove_all(out);
  const auto start = std::chrono::steady_clock::now();
  std::vector<wmr::RunObserver*> observers;
  std::unique_ptr<wmr::RunRenderer> recorder;
  if (outputs.frames || outputs.video) {
    recorder = std::make_unique<wmr::RunRenderer>(scenario, out, outputs);
    observers.push_back(recorder.get());
  }
  wmr::execute_run(scenario, out, observers);
  if (recorder) recorder->finish();
  return seconds_since(start);
}

/// A run's frame states and every step's trail points, as RunRenderer sees them.
class FrameStates final : public wmr::RunObserver {
 public:
  explicit FrameStates(const wmr::Scenario& scenario) : scenario_(scenario) {}
  void on_step(const wmr::StepRecord& record) override {
    const wmr::PlantState& plant = *record.plant;
    truth.push_back({plant.pose.x, plant.pose.y});
    odometry.push_back({record.odometry.x, record.odometry.y});
    const long count = wmr::frame_count(scenario_.duration, scenario_.render.fps);
    while (static_cast<long>(frames.size()) < count &&
           wmr::frame_step(static_cast<long>(frames.size()), scenario_.render.fps,
                           scenario_.physics.dt) <= record.step) {
      frames.push_back(wmr::frame_state(record));
      points_at_frame.push_back(truth.size());
    }
  }
  std::vector<wmr::FrameState> frames;
  std::vector<std::size_t> points_at_frame;  // trail points recorded up to each frame
  std::vector<std::pair<double, double>> truth, odometry;

 private:
  const wmr::Scenario& scenario_;
};

// Serial limit of `--frames --video` for one scenario (see the top of this file).
int serial_limit(const std::filesystem::path& scenario_file) {
  const wmr::Scenario scenario = wmr::load_scenario(scenario_file);
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / "wmrsim_render_bench_serial";
  std::filesystem::remove_all(out);
  std::filesystem::create_directories(out);
  FrameStates states(scenario);
  {
    std::vector<wmr::RunObserver*> observers{&states};
    wmr::execute_run(scenario, out, observers);
  }
  const std::size_t count = states.frames.size();
  const int width = scenario.render.width, height = scenario.render.height;

  // 1. Render every frame into its own image.
  std::vector<wmr::RgbImage> images(count);
  double render_s = 0.0;
  double cpu = process_cpu_seconds();
  double render_cpu = 0.0;
  {
    wmr::SceneRenderer renderer(scenario, wmr::make_offscreen_gl_context(width, height));
    wmr::GroundTrail truth, odometry;
    std::size_t added = 0;
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t k = 0; k < count; ++k) {
      for (; added < states.points_at_frame[k]; ++added) {
        truth.add(states.truth[added].first, states.truth[added].second);
        odometry.add(states.odometry[added].first, states.odometry[added].second);
      }
      renderer.render(states.frames[k], truth, odometry, images[k]);
    }
    render_s = seconds_since(start);
    render_cpu = process_cpu_seconds() - cpu;
  }

  // 2. x264 veryfast (VideoEncoder: RGB to yuv420p, libx264 with its default threads).
  auto start = std::chrono::steady_clock::now();
  cpu = process_cpu_seconds();
  {
    wmr::VideoEncoder video(out / "video.mp4", width, height, scenario.render.fps);
    for (const wmr::RgbImage& image : images) video.add_frame(image);
    video.finish();
  }
  const double video_s = seconds_since(start);
  const double video_cpu = process_cpu_seconds() - cpu;
  cpu = process_cpu_seconds();

  // 3. FFmpeg's PNG encoder at compression level 1, one file per frame.
  start = std::chrono::steady_clock::now();
  {
    const AVCodec* codec = avcodec_find_encoder(AV_CODEC_ID_PNG);
    AVCodecContext* context = avcodec_alloc_context3(codec);
    context->width = width;
    context->height = height;
    context->pix_fmt = AV_PIX_FMT_RGB24;
    context->time_base = {1, 30};
    context->compression_level = 1;
    if (avcodec_open2(context, codec, nullptr) < 0) {
      std::fprintf(stderr, "render_benchmark: cannot open FFmpeg's PNG encoder\n");
      return 4;
    }
    AVFrame* frame = av_frame_alloc();
    AVPacket* packet = av_packet_alloc();
    frame->format = AV_PIX_FMT_RGB24;
    frame->width = width;
    frame->height = height;
    frame->linesize[0] = width * 3;
    for (std::size_t k = 0; k < count; ++k) {
      frame->data[0] = images[k].pixels.data();
      frame->pts = static_cast<long>(k);
      avcodec_send_frame(context, frame);
      while (avcodec_receive_packet(context, packet) == 0) {
        char name[32];
        std::snprintf(name, sizeof name, "%06zu.png", k);
        std::ofstream(out / name, std::ios::binary)
            .write(reinterpret_cast<const char*>(packet->data), packet->size);
        av_packet_unref(packet);
      }
    }
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&context);
  }
  const double png_s = seconds_since(start);
  const double png_cpu = process_cpu_seconds() - cpu;
  std::filesystem::remove_all(out);
  std::printf(
      "%zu frames %dx%d, wall (CPU) seconds: render %.3f (%.3f), x264 veryfast %.3f (%.3f), "
      "FFmpeg PNG level 1 %.3f (%.3f)\n",
      count, width, height, render_s, render_cpu, video_s, video_cpu, png_s, png_cpu);
  std::printf("serial limit %.3f s wall, %.3f s CPU\n", render_s + video_s + png_s,
              render_cpu + video_cpu + png_cpu);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::strcmp(argv[1], "--serial-limit") == 0) return serial_limit(argv[2]);
  setenv("LP_NUM_THREADS", "1", 0);
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // "one core" unless the caller says otherwise
  std::filesystem::path scenario_file =
      std::filesystem::path(WMRSIM_SOURCE_DIR) / "scenarios" / "paper_circle.yaml";
  std::string mode = "kinematic";
  int frames = 600;
  bool frame_rate_only = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--mode") == 0 && i + 1 < argc) {
      mode = argv[++i];
    } else if (std::strcmp(argv[i], "--frames") == 0 && i + 1 < argc) {
      frames = std::atoi(argv[++i]);
    } else if (std::strcmp(argv[i], "--frame-rate-only") == 0) {
      frame_rate_only = true;
    } else {
      scenario_file = argv[i];
    }
  }
  wmr::ScenarioLoadOptions load;
  load.mode_override = mode == "physics" ? wmr::PlantMode::kPhysics : wmr::PlantMode::kKinematic;
  wmr::Scenario scenario = wmr::load_scenario(scenario_file, load);
  scenario.render.width = 640;
  scenario.render.height = 480;
  scenario.render.fps = 30.0;

  // 1. One frame, render + readback + overlay, after a warm-up.
  wmr::GroundTrail truth, odometry;
  // Trails of a 60 s run at 1 m/s round the paper's 1 m circle.
  for (int i = 0; i <= 60000; ++i) {
    const double a = i * 0.001;
    truth.add(std::sin(a), 1 - std::cos(a));
    odometry.add(std::sin(a) + 0.01, 1 - std::cos(a));
  }
  wmr::FrameState state;
  state.t = 10.0;
  state.pose = {std::sin(10.0), 1 - std::cos(10.0), 10.0};
  state.reference = state.pose;
  state.v = 1.0;
  state.w = 1.0;
  double render_fps = 0.0, render_cpu_fps = 0.0, png_ms = 0.0;
  double process_cpu_ms = 0.0;  // a frame's CPU time on every thread, llvmpipe's included
  {
    wmr::SceneRenderer renderer(scenario, wmr::make_offscreen_gl_context(640, 480));
    for (int i = 0; i < 20; ++i) renderer.render(state, truth, odometry);
    auto start = std::chrono::steady_clock::now();
    const double cpu_start = thread_cpu_seconds();
    const double process_cpu_start = process_cpu_seconds();
    for (int i = 0; i < frames; ++i) {
      state.wheel_angle_l = 0.01 * i;
      renderer.render(state, truth, odometry);
    }
    render_fps = frames / seconds_since(start);
    render_cpu_fps = frames / (thread_cpu_seconds() - cpu_start);
    process_cpu_ms = 1000 * (process_cpu_seconds() - process_cpu_start) / frames;
    const wmr::RgbImage& image = renderer.render(state, truth, odometry);
    start = std::chrono::steady_clock::now();
    for (int i = 0; i < 50; ++i) wmr::encode_png(image);
    png_ms = 1000 * seconds_since(start) / 50;
  }
  std::printf(
      "render + readback + overlay 640x480 (%s camera, 12k-point trails): %.1f frames/s "
      "wall, %.0f frames/s of CPU time (%.3f ms of process CPU a frame); PNG encode %.2f ms\n",
      scenario.render.camera == wmr::CameraMode::kTop     ? "top"
      : scenario.render.camera == wmr::CameraMode::kFixed ? "fixed"
                                                          : "follow",
      render_fps, render_cpu_fps, process_cpu_ms, png_ms);
  if (frame_rate_only) return 0;

  // 2. A 60 s run, three ways.
  scenario.duration = 60.0;
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "wmrsim_render_bench";
  const double headless = timed_run(scenario, out, {});
  const double with_frames = timed_run(scenario, out, {true, false});
  const double with_video = timed_run(scenario, out, {false, true});
  std::filesystem::remove_all(out);
  std::printf(
      "60 s %s run at 30 fps (1800 frames): headless %.3f s, PNG frames %.3f s (x%.2f), "
      "video %.3f s (x%.2f)\n",
      mode.c_str(), headless, with_frames, with_frames / headless, with_video,
      with_video / headless);
  return 0;
}
