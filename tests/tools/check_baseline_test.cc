// Tests `wmrsim check --baseline`: a check run twice, the second against a baseline in
// which one scenario was made better than it is (so that the same run now reads as a
// regression); the regression is reported with its metric and change in the summary,
// JUnit, check.md and index.html, --fail-on-regression exits 1, and new and missing
// scenarios are listed; bad --baseline input is exit 2 with nothing written.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "sim/run/metrics.h"
#include "tests/tools/cli_test_support.h"
#include "tests/tools/junit_file.h"
#include "tools/report/metric_direction.h"

namespace wmr {
namespace {

namespace fs = std::filesystem;
using wmr::testing::CliTest;
using wmr::testing::slurp;

class CheckBaseline : public CliTest {
 protected:
  // The baseline check: alpha, gone and a scenario whose name needs escaping; then
  // alpha's RMS position error in the baseline is halved, so that the unchanged run
  // reads as (x - x/2) / (x/2) = +100 % worse.
  void SetUp() override {
    CliTest::SetUp();
    for (const char* suite : {"base_suite", "now_suite"}) {
      circle_scenario(std::string(suite) + "/alpha.yaml", 3.0,
                      "{rms_position_error_m: {max: 1.0}}");
      circle_scenario(std::string(suite) + "/odd<&\"'.yaml", 3.0, "");
    }
    circle_scenario("base_suite/gone.yaml", 3.0, "");
    circle_scenario("now_suite/fresh.yaml", 3.0, "");
    const auto r = wmrsim("check base_suite --out base");
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    ASSERT_TRUE(fs::is_regular_file(dir_ / "base/check.json"));
    const fs::path summary = dir_ / "base/alpha/summary.json";
    nlohmann::json doc = nlohmann::json::parse(slurp(summary));
    rms_ = doc["metrics"]["rms_position_error_m"].get<double>();
    ASSERT_GT(rms_, 0.01);  // the robot starts 0.5 m off the circle
    doc["metrics"]["rms_position_error_m"] = rms_ / 2;
    std::ofstream(summary) << doc.dump(2);
  }
  double rms_{0.0};
};

TEST_F(CheckBaseline, RegressionIsReportedEverywhereAndFailsTheCheck) {
  const auto r =
      wmrsim("check now_suite --out now --baseline base --fail-on-regression 5 --junit junit.xml");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  // Terminal: the metric, both values, the change and the verdict; new and missing.
  EXPECT_NE(r.out.find("against the baseline base: 1 worse (1 beyond 5 %)"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("new: fresh; missing: gone"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("rms_position_error_m"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("+100 %  worse  REGRESSION"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("3 scenarios: 2 passed, 1 failed"), std::string::npos) << r.out;
  // alpha's own line says it failed, and why (it was compared before its line was printed).
  EXPECT_NE(r.out.find("  FAIL     alpha "), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("  pass     alpha "), std::string::npos) << r.out;

  // JUnit: alpha fails as a regression naming metric and change; every metric is a property.
  const wmr::testing::JunitFile junit(dir_ / "junit.xml");
  ASSERT_TRUE(junit.loaded());
  const auto* c = junit.first_case();
  ASSERT_NE(c, nullptr);
  ASSERT_STREQ(c->Attribute("name"), "alpha");
  const auto* failure = c->FirstChildElement("failure");
  ASSERT_NE(failure, nullptr);
  EXPECT_STREQ(failure->Attribute("type"), "regression");
  const std::string message = failure->Attribute("message");
  EXPECT_EQ(message.rfind("regression beyond 5 %: rms_position_error_m = ", 0), 0u) << message;
  EXPECT_NE(message.find("(+100 %)"), std::string::npos) << message;
  int properties = 0;
  for (const auto* p = c->FirstChildElement("properties")->FirstChildElement("property");
       p != nullptr; p = p->NextSiblingElement("property")) {
    ++properties;
    if (std::string(p->Attribute("name")) == "rms_position_error_m") {
      EXPECT_NE(std::string(p->Attribute("value")).find("+100 %, worse"), std::string::npos);
    }
  }
  EXPECT_EQ(properties, static_cast<int>(metric_names().size()));  // every metric
  EXPECT_NE(std::string(c->FirstChildElement("system-out")->GetText()).find("REGRESSION"),
            std::string::npos);

  // check.md: the regression row, the new and the missing scenario.
  const std::string md = slurp(dir_ / "now/check.md");
  EXPECT_NE(md.find("### Regressions beyond 5 %"), std::string::npos) << md;
  EXPECT_NE(md.find("| alpha | `rms_position_error_m` |"), std::string::npos) << md;
  EXPECT_NE(md.find("| +100 % |"), std::string::npos) << md;
  EXPECT_NE(md.find("new: fresh"), std::string::npos) << md;
  EXPECT_NE(md.find("- gone ("), std::string::npos) << md;
  // Both reports state the floors a regression must also pass.
  EXPECT_NE(md.find(std::string("and by at least ") + regression_floors_text() + "."),
            std::string::npos)
      << md;

  // index.html: regression badge, escaped names, links to every scenario's page.
  const std::string index = slurp(dir_ / "now/index.html");
  EXPECT_NE(index.find("badge regression"), std::string::npos);
  EXPECT_NE(index.find(std::string("and by at least ") + regression_floors_text() + "."),
            std::string::npos);
  EXPECT_NE(index.find("2 steps for counts, 1 mm for lengths, 1 mrad for angles, 0.1 s"),
            std::string::npos);
  EXPECT_NE(index.find("regression beyond 5 %: rms_position_error_m = "), std::string::npos);
  EXPECT_NE(index.find("odd&lt;&amp;&quot;&#39;"), std::string::npos);
  EXPECT_EQ(index.find("odd<"), std::string::npos);
  EXPECT_NE(index.find("href=\"odd%3C%26%22%27/report.html\""), std::string::npos);
  const std::string page = slurp(dir_ / "now/alpha/report.html");
  EXPECT_NE(page.find("worse (regression)"), std::string::npos);
  EXPECT_NE(page.find("the baseline's run (orange, dashed)"), std::string::npos);
  EXPECT_TRUE(fs::is_regular_file(dir_ / "now/odd<&\"'/report.html"));
}

// A FIFO (or a device) in place of a baseline file must not block the check: check.json
// and summary.json are read only as regular files of bounded size (bad input, exit 2);
// a log.csv that is no regular file only leaves the baseline's path out of the pages.
TEST_F(CheckBaseline, AFifoInTheBaselineNeverBlocks) {
  const std::string check =
      std::string("20 ") + WMRSIM_BINARY + " check now_suite --out now " + "--baseline base";
  fs::remove(dir_ / "base/alpha/log.csv");
  ASSERT_EQ(mkfifo((dir_ / "base/alpha/log.csv").c_str(), 0600), 0);
  const auto with_fifo_log = run_binary("timeout", check);
  EXPECT_EQ(with_fifo_log.exit_code, 0) << with_fifo_log.out << with_fifo_log.err;

  for (const char* file : {"base/alpha/summary.json", "base/check.json"}) {
    const fs::path path = dir_ / file;
    fs::remove(path);
    ASSERT_EQ(mkfifo(path.c_str(), 0600), 0);
    const auto r = run_binary("timeout", check);
    EXPECT_EQ(r.exit_code, 2) << file << r.out << r.err;  // 124: it blocked
    EXPECT_NE(r.err.find("is a FIFO, expected a regular file"), std::string::npos) << r.err;
  }
}

TEST_F(CheckBaseline, WithoutFailOnRegressionItIsReportedButPasses) {
  const auto r = wmrsim("check now_suite --out now --baseline base");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("1 worse, 0 better"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("+100 %  worse\n"), std::string::npos) << r.out;
  // A tolerance above the change makes it the same.
  const auto same = wmrsim("check now_suite --out now --baseline base --same-within 150");
  EXPECT_EQ(same.exit_code, 0);
  EXPECT_NE(same.out.find("0 worse, 0 better"), std::string::npos) << same.out;
}

TEST_F(CheckBaseline, AFolderWithoutCheckJsonIsReadByItsSummaries) {
  fs::remove(dir_ / "base/check.json");
  const auto r =
      wmrsim("check now_suite/alpha.yaml --out now --baseline base --fail-on-regression 50");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("missing: gone, odd<&\"'"), std::string::npos) << r.out;
}

TEST_F(CheckBaseline, BadBaselineArgumentsAreBadInputAndWriteNothing) {
  auto r = wmrsim("check now_suite --out now --baseline nowhere --junit junit.xml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "wmrsim: error: nowhere: --baseline needs an earlier check's output folder (got no "
            "such folder)\n");
  r = wmrsim("check now_suite --out now --fail-on-regression 5");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--fail-on-regression: needs --baseline"), std::string::npos) << r.err;
  std::ofstream(dir_ / "base/alpha/summary.json")
      << "{\"status\": \"ok\", \"metrics\": {\"x\": \"a\"}}";
  r = wmrsim("check now_suite --out now --baseline base");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "wmrsim: error: base/alpha/summary.json: metrics.x: expected a number (got \"a\")\n");
  EXPECT_FALSE(fs::exists(dir_ / "now"));
  EXPECT_FALSE(fs::exists(dir_ / "junit.xml"));
}

}  // namespace
}  // namespace wmr
