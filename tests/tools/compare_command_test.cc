// Tests `wmrsim compare`: one row per controller in the order asked, the CSV and
// markdown tables, the overlaid plots, default gains, and bad --controllers.
#include "tools/cli/compare_command.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "sim/io/input_error.h"
#include "sim/scenario/scenario_loader.h"
#include "tests/support/registered_names.h"
#include "tests/tools/cli_test_support.h"
#include "tools/cli/comparison_table.h"

namespace wmr {
namespace {

using wmr::testing::CliTest;
using wmr::testing::kSource;
using wmr::testing::png_size;
using wmr::testing::slurp;

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string line; std::getline(s, line);) out.push_back(line);
  return out;
}

class CompareCommand : public CliTest {};

TEST_F(CompareCommand, OneRowPerControllerAndOverlaidPlots) {
  circle_scenario("circle.yaml", 6.0, "{rms_position_error_m: {max: 0.0001}}");
  const auto r =
      wmrsim("compare circle.yaml --controllers kanayama,improved_smc,classic_smc --out c");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;  // expect: is not applied by compare
  const auto csv = lines(slurp(dir_ / "c/comparison.csv"));
  ASSERT_EQ(csv.size(), 4u);
  EXPECT_EQ(csv[0],
            "controller,status,rms_position_error_m,max_position_error_m,rms_heading_error_rad,"
            "max_heading_error_rad,settling_time_s,control_total_variation,"
            "max_lateral_velocity_mps");
  EXPECT_EQ(csv[1].rfind("kanayama,ok,", 0), 0u) << csv[1];
  EXPECT_EQ(csv[2].rfind("improved_smc,ok,", 0), 0u) << csv[2];
  EXPECT_EQ(csv[3].rfind("classic_smc,ok,", 0), 0u) << csv[3];
  const std::string md = slurp(dir_ / "c/comparison.md");
  EXPECT_NE(md.find("| improved_smc | ok |"), std::string::npos) << md;
  EXPECT_NE(md.find("RMS position error [m]"), std::string::npos) << md;
  for (const char* plot : {"compare_trajectory.png", "compare_error.png"}) {
    EXPECT_EQ(png_size(dir_ / "c/plots" / plot), std::make_pair(1200u, 750u)) << plot;
    EXPECT_NE(md.find(std::string("](plots/") + plot + ")"), std::string::npos) << md;
  }
  EXPECT_TRUE(std::filesystem::is_regular_file(dir_ / "c/kanayama/log.csv"));
  // index.html: the same rows in order, one drawn path per controller over the
  // reference, and the plots (tests/tools/report_browser_test.cc opens such pages).
  const std::string html = slurp(dir_ / "c/index.html");
  const std::size_t kanayama = html.find(">kanayama</a>");
  const std::size_t improved = html.find(">improved_smc</a>");
  EXPECT_TRUE(kanayama != std::string::npos && improved != std::string::npos && kanayama < improved)
      << html;
  std::size_t paths = 0;
  for (std::size_t at = html.find("<polyline"); at != std::string::npos;
       at = html.find("<polyline", at + 1)) {
    ++paths;
  }
  EXPECT_EQ(paths, 4u);  // the reference and three controllers
  EXPECT_NE(html.find("src=\"plots/compare_trajectory.png\""), std::string::npos);
  // Each controller links a page a browser shows, not raw Markdown: check's per-run page
  // with its metrics and its path over the reference (two polylines).
  EXPECT_EQ(html.find("/report.md\""), std::string::npos) << html;
  for (const char* law : {"kanayama", "improved_smc", "classic_smc"}) {
    EXPECT_NE(html.find(std::string("href=\"") + law + "/report.html\">" + law + "</a>"),
              std::string::npos)
        << law;
    const std::string page = slurp(dir_ / "c" / law / "report.html");
    EXPECT_NE(page.find("<a href=\"../index.html\">← the comparison</a>"), std::string::npos)
        << law;
    EXPECT_NE(page.find("<dt>controller</dt><dd>" + std::string(law) + "</dd>"), std::string::npos)
        << page;
    EXPECT_NE(page.find("<code>rms_position_error_m</code>"), std::string::npos) << law;
    std::size_t lines_drawn = 0;
    for (std::size_t at = page.find("<polyline"); at != std::string::npos;
         at = page.find("<polyline", at + 1)) {
      ++lines_drawn;
    }
    EXPECT_EQ(lines_drawn, 2u) << law;  // reference and this run; no baseline
  }
}

TEST_F(CompareCommand, UnknownControllerIsBadInputAndWritesNothing) {
  circle_scenario("circle.yaml", 2.0, "");
  const auto r = wmrsim("compare circle.yaml --controllers improved_smc,pid --out c");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "wmrsim: error: --controllers: unknown controller, expected a comma-separated list "
            "of " +
                testing::joined(controller_registry().names()) + " (got \"pid\")\n");
  EXPECT_FALSE(std::filesystem::exists(dir_ / "c"));
}

TEST(ComparisonController, KeepsTheScenariosGainsForItsOwnLawAndDefaultsOthers) {
  Scenario s;
  s.controller.type = "improved_smc";
  s.controller.gains.set("c", 1.5);
  s.controller.period = 0.05;
  const ControllerConfig own = comparison_controller(s, "improved_smc");
  EXPECT_DOUBLE_EQ(own.gains.number("c"), 1.5);
  const ControllerConfig kanayama = comparison_controller(s, "kanayama");
  EXPECT_EQ(kanayama.type, "kanayama");
  EXPECT_DOUBLE_EQ(kanayama.period, 0.05);
  EXPECT_DOUBLE_EQ(kanayama.gains.number("ktheta"), 2.0);  // 2 sqrt(ky): critically damped
}

// --gains LAW.GAIN=VALUE sets a compared law's gain through its schema; the others keep
// theirs, and the page says where each law's gains came from.
TEST(ComparisonController, GainsSetALawsGainThroughItsSchema) {
  const Scenario s = load_scenario(kSource / "scenarios/paper_circle_kinematic.yaml");
  const auto gains = parse_gain_settings({"kanayama.kx=2.5", "improved_smc.c=0.5"});
  const ControllerConfig kanayama = comparison_controller(s, "kanayama", gains);
  EXPECT_EQ(kanayama.gains.number("kx"), 2.5);
  EXPECT_EQ(kanayama.gains.number("ky"), 1.0);  // its default
  const ControllerConfig own = comparison_controller(s, "improved_smc", gains);
  EXPECT_EQ(own.gains.number("c"), 0.5);
  EXPECT_EQ(own.gains.number("k"), s.controller.gains.number("k"));  // the scenario's
  EXPECT_EQ(comparison_controller(s, "classic_smc", gains).gains.number("h1"), 1.0);

  const auto error_of = [&](const std::string& setting) -> std::string {
    try {
      comparison_controller(s, "kanayama", parse_gain_settings({setting}));
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_EQ(error_of("kanayama.kx=-2"), "--gains: kanayama.kx: must be >= 0 (got -2)");
  EXPECT_EQ(error_of("kanayama.kq=2"),
            "--gains: kanayama.kq: unknown key, expected one of ktheta, kx, ky (got kq)");
  EXPECT_EQ(error_of("kx=2"), "--gains: expected LAW.GAIN=VALUE, e.g. kanayama.kx=2 (got kx=2)");
  EXPECT_EQ(error_of("pid.kp=2").rfind("--gains: pid is no registered law", 0), 0u);
}

TEST(ComparisonTable, RowsInOrderWithShortestNumbers) {
  Metrics m;
  m.rms_position_error_m = 0.125;
  const std::string csv =
      comparison_csv({{"kanayama", RunStatus::kOk, m}, {"classic_smc", RunStatus::kDiverged, {}}});
  const auto rows = lines(csv);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1], "kanayama,ok,0.125,0,0,0,0,0,0");
  EXPECT_EQ(rows[2], "classic_smc,diverged,0,0,0,0,0,0,0");
  EXPECT_EQ(lines(comparison_markdown({{"kanayama", RunStatus::kOk, m}})).size(), 3u);
}

}  // namespace
}  // namespace wmr
