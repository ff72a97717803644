// Tests tools/cli/render_module.h through the wmrsim binary: a headless run maps no
// rendering library, --frames loads wmrsim-render.so from beside the executable and
// draws the reference pixels, and a missing module is a one-line error (exit 2).
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <string>

#include "render/png_writer.h"
#include "tests/tools/cli_test_support.h"

namespace wmr::testing {
namespace {

const fs::path kReference = kSource / "tests/data/frames";

// The libraries only rendering needs (render/CMakeLists.txt) and the module itself.
bool is_render_library(const std::string& name) {
  static const std::regex kRender(
      R"(lib(OSMesa|GL|gallium|LLVM|avcodec|avformat|avutil|swscale|x264|png16|freetype|fontconfig)[-.].*|wmrsim-render\.so)");
  return std::regex_match(name, kRender);
}

using RenderModuleTest = CliTest;

TEST_F(RenderModuleTest, AHeadlessRunLoadsNoRenderLibraryAndAFramesRunLoadsTheModule) {
  const fs::path scenario = kReference / "reference_frames.yaml";
  // `wmrsim run SCENARIO --quiet ARGS` under LD_DEBUG=files: the objects it loaded.
  const auto traced_run = [&](const std::string& name, const std::string& args) {
    fs::create_directories(dir_ / name);
    const CommandResult run =
        wmrsim_with_env("LD_DEBUG=files LD_DEBUG_OUTPUT=" + (dir_ / name / "ld").string(),
                        "run " + scenario.string() + " --quiet " + args);
    EXPECT_EQ(run.exit_code, 0) << run.err;
    return loaded_objects(dir_ / name);
  };
  const std::set<std::string> headless = traced_run("headless", "--out headless_out");
  ASSERT_GT(headless.size(), 3u);  // the trace works: Bullet, yaml-cpp, libstdc++ ...
  for (const std::string& object : headless) {
    EXPECT_FALSE(is_render_library(object)) << object << " mapped by a headless run";
  }
  const std::set<std::string> frames = traced_run("frames", "--frames --out frames_out");
  EXPECT_EQ(frames.count("wmrsim-render.so"), 1u);
  EXPECT_EQ(frames.count("libOSMesa.so.8"), 1u);
}

// The reference PNGs were written by wmrsim before rendering moved into the module and
// onto separate render and encode threads, and before the PNG encoder changed its zlib
// level and filter: decoded, today's frames must hold the same pixels, every byte.
TEST_F(RenderModuleTest, FramesHoldTheReferencePixels) {
  const CommandResult run = wmrsim("run " + (kReference / "reference_frames.yaml").string() +
                                   " --quiet --frames --out out");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  for (const char* name : {"000000.png", "000001.png", "000002.png"}) {
    const RgbImage expected = read_png(kReference / name);
    const RgbImage actual = read_png(dir_ / "out/frames" / name);
    ASSERT_EQ(actual.width, 320) << name;
    ASSERT_EQ(actual.height, 240) << name;
    ASSERT_EQ(actual.width, expected.width) << name;
    ASSERT_EQ(actual.height, expected.height) << name;
    std::size_t differing = 0;
    for (std::size_t i = 0; i < actual.pixels.size(); ++i) {
      differing += actual.pixels[i] != expected.pixels[i];
    }
    EXPECT_EQ(differing, 0u) << name << ": bytes that differ from the reference";
  }
  EXPECT_FALSE(fs::exists(dir_ / "out/frames/000003.png"));  // 1 s at 3 fps: 3 frames
}

// The module's OutputError crosses into wmrsim (same type by name, RTLD_LOCAL or not)
// and keeps its exit code (5: an output could not be written) and one-line message.
TEST_F(RenderModuleTest, AnOutputErrorInsideTheModuleKeepsItsExitCodeAndMessage) {
  fs::create_directories(dir_ / "out");
  std::ofstream(dir_ / "out/frames") << "a file where the frames folder goes";
  const CommandResult run = wmrsim("run " + (kReference / "reference_frames.yaml").string() +
                                   " --quiet --frames --out out");
  EXPECT_EQ(run.exit_code, 5);
  EXPECT_EQ(run.err,
            "wmrsim: error: out/frames: cannot create the output folder (Not a directory)\n");
}

// The scene loads on the render thread while the run begins: a visual mesh that assimp
// cannot read is still bad input that stops the run before it writes its outputs, even
// a run shorter than the load.
TEST_F(RenderModuleTest, AnUnreadableVisualMeshStopsTheRunBeforeItWritesAnything) {
  fs::copy(kSource / "robots/paper_wmr", dir_ / "robot", fs::copy_options::recursive);
  std::ofstream(dir_ / "robot/meshes/heading_arrow.obj") << "not a mesh\n";
  std::string scenario;
  {
    std::ifstream in(kReference / "reference_frames.yaml");
    scenario.assign(std::istreambuf_iterator<char>(in), {});
  }
  scenario.replace(scenario.find("../../../robots/paper_wmr"), 25, (dir_ / "robot").string());
  scenario.replace(scenario.find("duration: 1.0"), 13, "duration: 0.4");
  std::ofstream(dir_ / "bad_mesh.yaml") << scenario;
  for (const char* outputs : {"--frames", "--video", "--frames --video"}) {
    const CommandResult run =
        wmrsim("run " + (dir_ / "bad_mesh.yaml").string() + " --quiet " + outputs + " --out out");
    EXPECT_EQ(run.exit_code, 2) << outputs << ": " << run.err;
    EXPECT_NE(run.err.find("heading_arrow.obj: cannot read the mesh (not a mesh assimp can read)"),
              std::string::npos)
        << run.err;
    EXPECT_FALSE(fs::exists(dir_ / "out/log.csv")) << outputs;
    EXPECT_FALSE(fs::exists(dir_ / "out/summary.json")) << outputs;
    EXPECT_FALSE(fs::exists(dir_ / "out/video.mp4")) << outputs;
  }
}

TEST_F(RenderModuleTest, AMissingModuleIsABadInputErrorAndHeadlessRunsStillWork) {
  // The executable alone, as an installation that lost wmrsim-render.so would have it.
  fs::create_directories(dir_ / "bin");
  fs::copy_file(WMRSIM_BINARY, dir_ / "bin/wmrsim");
  const fs::path scenario = kReference / "reference_frames.yaml";
  const CommandResult frames =
      run_binary(dir_ / "bin/wmrsim", "run " + scenario.string() + " --frames --out frames");
  EXPECT_EQ(frames.exit_code, 2);
  EXPECT_EQ(frames.err, "wmrsim: error: --frames/--video: cannot load the render module " +
                            (dir_ / "bin/wmrsim-render.so").string() + " (" +
                            (dir_ / "bin/wmrsim-render.so").string() +
                            ": cannot open shared object file: No such file or directory); it "
                            "is built and installed next to the wmrsim executable\n");
  EXPECT_FALSE(fs::exists(dir_ / "frames/log.csv"));  // refused before the run

  const CommandResult headless =
      run_binary(dir_ / "bin/wmrsim", "run " + scenario.string() + " --quiet --out headless");
  EXPECT_EQ(headless.exit_code, 0) << headless.err;
  EXPECT_TRUE(fs::exists(dir_ / "headless/log.csv"));
}

}  // namespace
}  // namespace wmr::testing
