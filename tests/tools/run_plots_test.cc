// Tests `wmrsim run --plots` and report.md: every figure is a non-empty PNG of the
// documented pixel size, and the report holds the metrics, verdicts and plot links.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/tools/cli_test_support.h"
#include "tools/cli/plot_script.h"

namespace wmr {
namespace {

using wmr::testing::CliTest;
using wmr::testing::png_size;
using wmr::testing::slurp;

// tools/plots/plot_run.py FIG_WIDTH_PX x FIG_HEIGHT_PX.
constexpr std::uint32_t kPlotWidth = 1200;
constexpr std::uint32_t kPlotHeight = 750;

class RunPlots : public CliTest {};

TEST_F(RunPlots, WritesEveryFigureAtItsSizeAndAReportLinkingThem) {
  circle_scenario("circle.yaml", 4.0,
                  "{rms_position_error_m: {max: 1.0}, final_position_error_m: {max: 0.001}}");
  const auto r = wmrsim("run circle.yaml --out o --plots --quiet");
  EXPECT_EQ(r.exit_code, 1) << r.err;  // the tight final error misses; plots are still made
  const std::string report = slurp(dir_ / "o/report.md");
  for (const std::string& name : run_plot_names()) {
    const auto file = dir_ / "o/plots" / name;
    ASSERT_TRUE(std::filesystem::is_regular_file(file)) << name << "\n" << r.err;
    EXPECT_GT(std::filesystem::file_size(file), 10000u) << name;
    EXPECT_EQ(png_size(file), std::make_pair(kPlotWidth, kPlotHeight)) << name;
    EXPECT_NE(report.find("](plots/" + name + ")"), std::string::npos) << name;
  }
  EXPECT_NE(report.find("# circle\n"), std::string::npos) << report;
  EXPECT_NE(report.find("| `rms_position_error_m` | "), std::string::npos) << report;
  EXPECT_NE(report.find("<= 1 | pass |"), std::string::npos) << report;
  EXPECT_NE(report.find("<= 0.001 | **FAIL** |"), std::string::npos) << report;
  EXPECT_EQ(report.find("video.mp4"), std::string::npos) << report;
  // No temporary left behind.
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir_ / "o")) {
    EXPECT_EQ(entry.path().filename().string().rfind(".", 0), std::string::npos) << entry.path();
  }
}

TEST_F(RunPlots, SummaryNamesEveryFileWritten) {
  // 2 s at render.fps 30 (the default): ceil(2 * 30) = 60 frames (render/frame_schedule.h).
  circle_scenario("circle.yaml", 2.0, "");
  const auto r = wmrsim("run circle.yaml --out o --plots --frames --video");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\n  wrote o: log.csv, summary.json, frames/ (60 PNG), video.mp4, plots/ (" +
                       std::to_string(run_plot_names().size()) + " PNG) and report.md\n"),
            std::string::npos)
      << r.out;
  // A plain run names only what it wrote.
  const auto plain = wmrsim("run circle.yaml --out o");
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_NE(plain.out.find("\n  wrote o: log.csv, summary.json and report.md\n"), std::string::npos)
      << plain.out;
}

TEST_F(RunPlots, ReportWithoutPlotsHasNoPlotSectionAndNoStaleVideo) {
  // A video an earlier run left is this run's no more: removed, and not linked.
  circle_scenario("circle.yaml", 2.0, "");
  std::filesystem::create_directories(dir_ / "o");
  std::ofstream(dir_ / "o/video.mp4") << "stand-in";
  const auto r = wmrsim("run circle.yaml --out o --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const std::string report = slurp(dir_ / "o/report.md");
  EXPECT_EQ(report.find("## Plots"), std::string::npos) << report;
  EXPECT_EQ(report.find("video.mp4"), std::string::npos) << report;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "o/video.mp4"));
}

TEST_F(RunPlots, PlotFailureNamesTheBadLogLine) {
  // A log the script cannot read: it names the file and exits 2 (bad input).
  std::filesystem::create_directories(dir_ / "broken");
  std::ofstream(dir_ / "broken/log.csv") << "t,x\n0,oops\n";
  EXPECT_THROW(write_run_plots(dir_ / "broken"), PlotError);
  try {
    write_run_plots(dir_ / "broken");
  } catch (const PlotError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("plots: ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("log.csv:2: x: not a number"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace wmr
