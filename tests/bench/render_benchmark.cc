// Benchmark of off-screen rendering (a command, not a test; see render/README.md):
//   1. render + readback of one 640x480 frame (SceneRenderer, llvmpipe on one thread
//      unless LP_NUM_THREADS is set), PNG encoding alone;
//   2. wall time of a 60 s scenario headless, with PNG frames and with video at 30 fps,
//      printed as ratios to the headless run measured in the same process.
// Usage: render_benchmark [SCENARIO.yaml] [--mode kinematic|physics] [--frames N]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "render/frame_recorder.h"
#include "render/gl_context.h"
#include "render/png_writer.h"
#include "render/scene_renderer.h"
#include "sim/execution/run_execution.h"
#include "sim/scenario/scenario_loader.h"

namespace {

double thread_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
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
  std::unique_ptr<wmr::FrameRecorder> recorder;
  if (outputs.frames || outputs.video) {
    recorder = std::make_unique<wmr::FrameRecorder>(scenario, out, outputs);
    observers.push_back(recorder.get());
  }
  wmr::execute_run(scenario, out, observers);
  if (recorder) recorder->finish();
  return seconds_since(start);
}

}  // namespace

int main(int argc, char** argv) {
  setenv("LP_NUM_THREADS", "1", 0);
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // "one core" unless the caller says otherwise
  std::filesystem::path scenario_file =
      std::filesystem::path(WMRSIM_SOURCE_DIR) / "scenarios" / "paper_circle.yaml";
  std::string mode = "kinematic";
  int frames = 600;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--mode") == 0 && i + 1 < argc) {
      mode = argv[++i];
    } else if (std::strcmp(argv[i], "--frames") == 0 && i + 1 < argc) {
      frames = std::atoi(argv[++i]);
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
  {
    wmr::SceneRenderer renderer(scenario, wmr::make_offscreen_gl_context(640, 480));
    for (int i = 0; i < 20; ++i) renderer.render(state, truth, odometry);
    auto start = std::chrono::steady_clock::now();
    const double cpu_start = thread_cpu_seconds();
    for (int i = 0; i < frames; ++i) {
      state.wheel_angle_l = 0.01 * i;
      renderer.render(state, truth, odometry);
    }
    render_fps = frames / seconds_since(start);
    render_cpu_fps = frames / (thread_cpu_seconds() - cpu_start);
    const wmr::RgbImage& image = renderer.render(state, truth, odometry);
    start = std::chrono::steady_clock::now();
    for (int i = 0; i < 50; ++i) wmr::encode_png(image);
    png_ms = 1000 * seconds_since(start) / 50;
  }
  std::printf(
      "render + readback + overlay 640x480 (%s camera, 12k-point trails): %.0f frames/s "
      "wall, %.0f frames/s of CPU time; PNG encode %.2f ms\n",
      scenario.render.camera == wmr::CameraMode::kTop     ? "top"
      : scenario.render.camera == wmr::CameraMode::kFixed ? "fixed"
                                                          : "follow",
      render_fps, render_cpu_fps, png_ms);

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
