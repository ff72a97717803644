// Tests render/run_renderer.h through a whole run: frames/ holds duration x fps
// PNGs, video.mp4 has as many frames (ffprobe), nothing temporary is left behind.
#include "render/run_renderer.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <string>

#include "render/png_writer.h"
#include "sim/execution/run_execution.h"
#include "tests/render/render_test_support.h"

namespace wmr {
namespace {

std::string command_output(const std::string& command) {
  std::string output;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return output;
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, pipe.get()) != nullptr) output += buffer;
  return output;
}

class RunRendererTest : public ::testing::Test {
 protected:
  void SetUp() override {
    out_ = std::filesystem::temp_directory_path() /
           ("wmrsim_frame_recorder_" +
            std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(out_);
  }
  void TearDown() override { std::filesystem::remove_all(out_); }
  std::filesystem::path out_;
};

TEST_F(RunRendererTest, ThreeSecondsAtThirtyFpsGiveNinetyFramesAndANinetyFrameVideo) {
  const Scenario scenario = testing::short_circle_scenario(3.0, CameraMode::kFollow, 160, 120);
  RunRenderer recorder(scenario, out_, {true, true});
  RunObserver* observers[] = {&recorder};
  const RunOutcome outcome = execute_run(scenario, out_, observers);
  recorder.finish();
  ASSERT_EQ(outcome.result.status, RunStatus::kOk);
  EXPECT_EQ(recorder.frames_expected(), 90);
  EXPECT_EQ(recorder.frames_written(), 90);

  int pngs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(out_ / "frames")) {
    EXPECT_EQ(entry.path().extension(), ".png") << entry.path();
    ++pngs;
  }
  EXPECT_EQ(pngs, 90);
  EXPECT_TRUE(std::filesystem::exists(out_ / "frames" / "000089.png"));
  EXPECT_FALSE(std::filesystem::exists(out_ / "frames" / "000090.png"));
  const RgbImage first = read_png(out_ / "frames" / "000000.png");
  EXPECT_EQ(first.width, 160);
  EXPECT_EQ(first.height, 120);
  for (const auto& entry : std::filesystem::directory_iterator(out_)) {
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
  }

  const std::string probe = command_output(
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=nb_read_frames,codec_name,pix_fmt -of default=noprint_wrappers=1 '" +
      (out_ / "video.mp4").string() + "'");
  EXPECT_NE(probe.find("nb_read_frames=90"), std::string::npos) << probe;
  EXPECT_NE(probe.find("codec_name=h264"), std::string::npos) << probe;
  EXPECT_NE(probe.find("pix_fmt=yuv420p"), std::string::npos) << probe;
}

TEST_F(RunRendererTest, AnUnfinishedVideoLeavesNoFile) {
  const Scenario scenario = testing::short_circle_scenario(0.5, CameraMode::kTop, 64, 48);
  {
    RunRenderer recorder(scenario, out_, {false, true});
    RunObserver* observers[] = {&recorder};
    execute_run(scenario, out_, observers);
    // No finish(): as when the run throws.
  }
  EXPECT_FALSE(std::filesystem::exists(out_ / "video.mp4"));
  EXPECT_FALSE(std::filesystem::exists(out_ / ".video.mp4.tmp"));
}

}  // namespace
}  // namespace wmr
