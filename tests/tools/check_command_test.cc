// Tests the CI gate: expect: evaluation, the exit-code precedence of `wmrsim check`,
// and its run end to end (lines, JUnit read back with tinyxml2, folder expansion).
#include "tools/cli/check_command.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <utility>

#include "sim/io/input_error.h"
#include "sim/run/expectations.h"
#include "sim/run/metrics.h"
#include "sim/run/run_status.h"
#include "tests/tools/cli_test_support.h"
#include "tests/tools/junit_file.h"

namespace wmr {
namespace {

using wmr::testing::CliTest;
using wmr::testing::kSource;
using wmr::testing::slurp;

TEST(Expectations, BoundsAreInclusiveAndNanFails) {
  Metrics m;
  m.rms_position_error_m = 0.1;
  m.settling_time_s = 2.0;
  const std::vector<MetricExpectation> expect{
      {"rms_position_error_m", 0.1, std::nullopt},  // value == max: passes
      {"rms_position_error_m", 0.09, std::nullopt},
      {"settling_time_s", 3.0, 2.0},  // value == min: passes
      {"settling_time_s", std::nullopt, 2.5}};
  const auto results = evaluate_expectations(expect, m);
  ASSERT_EQ(results.size(), 4u);
  EXPECT_TRUE(results[0].passed);
  EXPECT_FALSE(results[1].passed);
  EXPECT_DOUBLE_EQ(results[1].value, 0.1);
  EXPECT_TRUE(results[2].passed);
  EXPECT_FALSE(results[3].passed);
  EXPECT_FALSE(all_passed(results));

  m.rms_position_error_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(evaluate_expectations({{"rms_position_error_m", 1.0, std::nullopt}}, m)[0].passed);
}

class CheckCommand : public CliTest {};

// A report that cannot be written is an output failure (exit 5, as tools/cli/README.md and
// the command guard say), not bad input: the scenarios themselves were fine.
TEST_F(CheckCommand, AnUnwritableReportExitsFive) {
  circle_scenario("easy.yaml", 2.0, "{final_position_error_m: {max: 10}}");
  std::filesystem::create_directories(dir_ / "out/index.html/taken");
  const auto r = wmrsim("check easy.yaml --out out");
  EXPECT_EQ(r.exit_code, 5) << r.out << r.err;
  EXPECT_NE(r.err.find("index.html"), std::string::npos) << r.err;
}

// The CI recipe (tools/report/README.md) on a fresh clone: --junit into a folder that does not
// exist yet (out/ is made by --out, or not at all) gets it made; a folder in the file's place is
// bad input.
TEST_F(CheckCommand, JunitFolderIsMadeWhenMissing) {
  circle_scenario("easy.yaml", 2.0, "{final_position_error_m: {max: 10}}");
  const auto made = wmrsim("check easy.yaml --out out/check --junit out/check/junit.xml");
  EXPECT_EQ(made.exit_code, 0) << made.out << made.err;
  EXPECT_TRUE(std::filesystem::is_regular_file(dir_ / "out/check/junit.xml"));
  const auto elsewhere = wmrsim("check easy.yaml --out o --junit reports/ci/junit.xml");
  EXPECT_EQ(elsewhere.exit_code, 0) << elsewhere.err;
  EXPECT_TRUE(std::filesystem::is_regular_file(dir_ / "reports/ci/junit.xml"));
  std::filesystem::create_directories(dir_ / "taken");
  const auto folder = wmrsim("check easy.yaml --out o --junit taken");
  EXPECT_EQ(folder.exit_code, 2);
  EXPECT_NE(folder.err.find("taken: --junit needs a file, not a folder"), std::string::npos)
      << folder.err;
}

TEST_F(CheckCommand, MissedThresholdExitsOneWithJunitFailure) {
  circle_scenario("tight.yaml", 5.0,
                  "{rms_position_error_m: {max: 0.001}, final_position_error_m: {max: 10}}");
  const auto r = wmrsim("check tight.yaml --junit junit.xml --out o");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("FAIL"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 scenarios: 0 passed, 1 failed"), std::string::npos) << r.out;

  const wmr::testing::JunitFile junit(dir_ / "junit.xml");
  ASSERT_TRUE(junit.loaded());
  EXPECT_EQ(junit.total("tests"), 1);
  EXPECT_EQ(junit.total("failures"), 1);
  const auto* test_case = junit.first_case();
  ASSERT_NE(test_case, nullptr);
  EXPECT_STREQ(test_case->Attribute("name"), "tight");
  EXPECT_GT(test_case->DoubleAttribute("time"), 0.0);
  const auto* failure = test_case->FirstChildElement("failure");
  ASSERT_NE(failure, nullptr);
  // Names the metric, its value and the limit; only the missed one.
  const std::string message = failure->Attribute("message");
  EXPECT_EQ(message.rfind("rms_position_error_m = 0.", 0), 0u) << message;
  EXPECT_NE(message.find("> max 0.001"), std::string::npos) << message;
  EXPECT_EQ(message.find("final_position_error_m"), std::string::npos) << message;
  EXPECT_TRUE(std::filesystem::is_regular_file(dir_ / "o/tight/summary.json"));
  EXPECT_TRUE(std::filesystem::is_regular_file(dir_ / "o/tight/report.md"));
}

TEST_F(CheckCommand, FolderRunsItsYamlSortedAndBadInputOutranksAMiss) {
  circle_scenario("suite/b_pass.yaml", 3.0, "{rms_position_error_m: {max: 1.0}}");
  circle_scenario("suite/a_miss.yaml", 3.0, "{rms_position_error_m: {max: 0.001}}");
  std::ofstream(dir_ / "suite/c_bad.yaml") << "name: c_bad\nduration: -1\n";
  std::ofstream(dir_ / "suite/notes.txt") << "not a scenario\n";
  const auto r = wmrsim("check suite --junit junit.xml --out o");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("wmrsim: error: suite/c_bad.yaml:"), std::string::npos) << r.err;

  const wmr::testing::JunitFile junit(dir_ / "junit.xml");
  ASSERT_TRUE(junit.loaded());
  EXPECT_EQ(junit.total("tests"), 3);
  EXPECT_EQ(junit.total("failures"), 1);
  EXPECT_EQ(junit.total("errors"), 1);
  const auto* c = junit.first_case();
  ASSERT_NE(c, nullptr);
  EXPECT_STREQ(c->Attribute("name"), "a_miss");
  EXPECT_NE(c->FirstChildElement("failure"), nullptr);
  c = c->NextSiblingElement("testcase");
  EXPECT_STREQ(c->Attribute("name"), "b_pass");
  EXPECT_EQ(c->FirstChildElement(), nullptr);
  c = c->NextSiblingElement("testcase");
  EXPECT_STREQ(c->Attribute("name"), "c_bad");
  const auto* error = c->FirstChildElement("error");
  ASSERT_NE(error, nullptr);
  EXPECT_STREQ(error->Attribute("type"), "bad_input");
}

TEST_F(CheckCommand, IndexAndCheckMdListFailuresThenErrorsThenPassesEachInTheOrderChecked) {
  // Checked in name order: a_pass, b_bad, c_miss, d_pass, e_miss.
  circle_scenario("suite/a_pass.yaml", 2.0, "{rms_position_error_m: {max: 1.0}}");
  std::ofstream(dir_ / "suite/b_bad.yaml") << "name: b_bad\nduration: -1\n";
  circle_scenario("suite/c_miss.yaml", 2.0, "{rms_position_error_m: {max: 0.001}}");
  circle_scenario("suite/d_pass.yaml", 2.0, "{rms_position_error_m: {max: 1.0}}");
  circle_scenario("suite/e_miss.yaml", 2.0, "{rms_position_error_m: {max: 0.001}}");
  const auto r = wmrsim("check suite --out o");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  const std::string index = slurp(dir_ / "o/index.html");
  std::vector<std::size_t> rows;
  for (const std::string name : {"c_miss", "e_miss", "b_bad", "a_pass", "d_pass"}) {
    const std::string cell =
        "<td class=\"name\">" +
        (name == "b_bad" ? name  // it did not run: no page to link
                         : "<a href=\"" + name + "/report.html\">" + name + "</a>") +
        "<br>";
    rows.push_back(index.find(cell));
    EXPECT_NE(rows.back(), std::string::npos) << cell << "\n" << index;
  }
  EXPECT_TRUE(std::is_sorted(rows.begin(), rows.end())) << index;
  // check.md, the page a CI job posts, in the same order.
  const std::string markdown = slurp(dir_ / "o/check.md");
  std::vector<std::size_t> lines;
  for (const std::string name : {"c_miss", "e_miss", "b_bad", "a_pass", "d_pass"}) {
    std::string shown = name;  // Markdown escapes the underscore
    shown.insert(shown.find('_'), "\\");
    const std::string cell =
        "\n| " + (name == "b_bad" ? shown : "[" + shown + "](" + name + "/report.md)") + " |";
    lines.push_back(markdown.find(cell));
    EXPECT_NE(lines.back(), std::string::npos) << cell << "\n" << markdown;
  }
  EXPECT_TRUE(std::is_sorted(lines.begin(), lines.end())) << markdown;
}

// A stable law too weak to close a 0.5 m start error: its error stays at about 0.45 m on a
// 20 m path, above half its start (PathProgressObserver). It lost its path, a tracking
// failure with whole-run metrics, not a numerical divergence: JUnit <failure
// type="lost_path">, exit 3 as documented.
TEST_F(CheckCommand, AStableLawThatNeverReachesItsPathLostItsPathAndDidNotDiverge) {
  std::string text = slurp(circle_scenario("lost.yaml", 20.0, ""));
  const std::string law = "  type: improved_smc\n  period: 0.1\n";
  text = text.substr(0, text.find(law)) + "  type: kanayama\n  period: 0.1\n" +
         "  gains: {kx: 0.01, ky: 0.01, ktheta: 0.01}\n";
  std::ofstream(dir_ / "lost.yaml") << text;
  const auto r = wmrsim("check lost.yaml --out o --junit o/junit.xml");
  EXPECT_EQ(r.exit_code, 3) << r.out << r.err;
  EXPECT_NE(r.out.find("lost its path: the robot never reached its path"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("1 scenarios: 0 passed, 1 failed, 0 diverged, 0 errors"), std::string::npos)
      << r.out;
  const wmr::testing::JunitFile junit(dir_ / "o/junit.xml");
  ASSERT_TRUE(junit.loaded());
  const auto* c = junit.first_case();
  ASSERT_NE(c, nullptr);
  ASSERT_NE(c->FirstChildElement("failure"), nullptr);
  EXPECT_STREQ(c->FirstChildElement("failure")->Attribute("type"), "lost_path");
  EXPECT_NE(slurp(dir_ / "o/check.md").find("1 lost their path, 0 regressed, 0 diverged"),
            std::string::npos);
  EXPECT_NE(slurp(dir_ / "o/lost/summary.json").find("\"status\": \"lost_path\""),
            std::string::npos);
}

TEST_F(CheckCommand, AllPassingExitsZero) {
  circle_scenario("ok.yaml", 3.0, "{rms_position_error_m: {max: 1.0}}");
  const auto r = wmrsim("check ok.yaml --out o");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("1 scenarios: 1 passed, 0 failed, 0 diverged, 0 errors"), std::string::npos)
      << r.out;
}

TEST_F(CheckCommand, APercentOutOfRangeSaysTheRange) {
  circle_scenario("ok.yaml", 3.0, "{rms_position_error_m: {max: 1.0}}");
  for (const char* option : {"--fail-on-regression", "--same-within"}) {
    const auto r = wmrsim(std::string("check ok.yaml --out o ") + option + " -5");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(
        r.err.find(std::string(option) + ": Value -5 not in range 0.000000 to 1000000.000000"),
        std::string::npos)
        << r.err;
    EXPECT_LT(r.err.size(), 200u) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "o"));
  }
}

TEST_F(CheckCommand, FolderWithoutScenariosIsBadInputAndWritesNothing) {
  std::filesystem::create_directories(dir_ / "empty");
  const auto r = wmrsim("check empty --junit junit.xml --out o");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "wmrsim: error: empty: no *.yaml scenario in this folder\n");
  EXPECT_FALSE(std::filesystem::exists(dir_ / "junit.xml"));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "o"));
}

TEST_F(CheckCommand, ScenarioNamesNeverShareAnOutputFolder) {
  // Two scenarios named x and one named x_2: the second x once went to x_2, and the
  // scenario named x_2 then wrote over it.
  for (const auto& [file, name] : {std::pair{"a.yaml", "x"}, {"b.yaml", "x"}, {"c.yaml", "x_2"}}) {
    const auto path = circle_scenario(file, 1.0, "{rms_position_error_m: {max: 1.0}}");
    std::string text = wmr::testing::slurp(path);
    text.replace(0, text.find('\n'), std::string("name: ") + name);
    std::ofstream(path) << text;
  }
  const auto r = wmrsim("check a.yaml b.yaml c.yaml --out o");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  std::set<std::string> folders;
  for (const auto& entry : std::filesystem::directory_iterator(dir_ / "o")) {
    if (entry.is_directory()) folders.insert(entry.path().filename().string());
  }
  EXPECT_EQ(folders, (std::set<std::string>{"x", "x_2", "x_2_2"}));
  EXPECT_NE(wmr::testing::slurp(dir_ / "o/x_2_2/summary.json").find("\"scenario\": \"x_2\""),
            std::string::npos);
}

// A scenario named as a file the check writes at its root keeps apart from it: it ran,
// then check failed writing its own report ("out/index.html: is a folder").
TEST_F(CheckCommand, AScenarioNamedAsTheChecksOwnFilesGetsAFolderBeside) {
  for (const char* name : {"index.html", "check.md", "check.json", "junit.xml"}) {
    const auto path =
        circle_scenario(std::string(name) + ".yaml", 1.0, "{rms_position_error_m: {max: 1.0}}");
    std::string text = wmr::testing::slurp(path);
    text.replace(0, text.find('\n'), std::string("name: ") + name);
    std::ofstream(path) << text;
  }
  const auto r = wmrsim(
      "check index.html.yaml check.md.yaml check.json.yaml junit.xml.yaml --out o --junit "
      "o/junit.xml");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  for (const char* file : {"index.html", "check.md", "check.json", "junit.xml"}) {
    EXPECT_TRUE(std::filesystem::is_regular_file(dir_ / "o" / file)) << file;
    EXPECT_TRUE(
        std::filesystem::is_regular_file(dir_ / "o" / (std::string(file) + "_2") / "log.csv"))
        << file;
  }
}

// Scenarios run each in a process of their own, --jobs at once: the lines, the logs and
// check.json are the same for any --jobs (only wall times differ).
TEST_F(CheckCommand, TheOutputsAreTheSameForAnyNumberOfJobs) {
  circle_scenario("suite/a.yaml", 1.0, "{rms_position_error_m: {max: 1.0}}");
  circle_scenario("suite/b.yaml", 2.0, "{rms_position_error_m: {max: 1e-9}}");  // misses
  circle_scenario("suite/c.yaml", 0.5, "{rms_position_error_m: {max: 1.0}}");
  std::ofstream(dir_ / "suite/d.yaml") << "name: d\nduraton: 1\n";  // bad input
  const auto without_times = [](std::string text) {
    std::string kept;
    std::istringstream lines(text);
    // Each scenario's line: verdict and name, then its wall time, then the rest.
    for (std::string line; std::getline(lines, line);) {
      const auto seconds = line.find(" s  ");
      if (line.rfind("  ", 0) == 0 && seconds != std::string::npos) {
        line = line.substr(0, 40) + line.substr(seconds + 4);
      }
      if (line.rfind("wmrsim check:", 0) == 0) line = line.substr(0, line.rfind(" in "));
      if (line.rfind("wrote ", 0) == 0) line = "wrote (the report)";
      kept += line + "\n";
    }
    return kept;
  };
  const auto one = wmrsim("check suite --out o1 --jobs 1");
  const auto three = wmrsim("check suite --out o3 --jobs 3");
  EXPECT_EQ(one.exit_code, 2) << one.out << one.err;  // bad input outranks the miss
  EXPECT_EQ(three.exit_code, one.exit_code);
  EXPECT_EQ(without_times(three.out), without_times(one.out)) << one.out;
  EXPECT_EQ(three.err, one.err);
  EXPECT_NE(one.out.find("4 scenarios: 2 passed, 1 failed, 0 diverged, 1 errors"),
            std::string::npos)
      << one.out;
  for (const char* file : {"a/log.csv", "b/log.csv", "c/log.csv", "check.json"}) {
    EXPECT_EQ(wmr::testing::slurp(dir_ / "o3" / file), wmr::testing::slurp(dir_ / "o1" / file))
        << file;
  }
}

// --set applies to every scenario of a check, name included (its folder follows).
TEST_F(CheckCommand, SetAppliesToEveryScenarioAndItsFolder) {
  circle_scenario("a.yaml", 2.0, "{rms_position_error_m: {max: 1.0}}");
  const auto r = wmrsim("check a.yaml --out o --set name=renamed --set duration=0.5");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const std::string summary = wmr::testing::slurp(dir_ / "o/renamed/summary.json");
  EXPECT_NE(summary.find("\"simulated_time_s\": 0.5"), std::string::npos) << summary;
  const auto bad = wmrsim("check a.yaml --out o2 --set duration=-1");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.out.find("a.yaml: --set duration: must be"), std::string::npos) << bad.out;
}

TEST(ExpandScenarioInputs, KeepsFilesInOrderAndSortsFolders) {
  const auto files = expand_scenario_inputs({(kSource / "scenarios").string(), "x.yaml"});
  ASSERT_GE(files.size(), 3u);
  EXPECT_EQ(files.back(), std::filesystem::path("x.yaml"));
  EXPECT_TRUE(std::is_sorted(files.begin(), files.end() - 1));
  EXPECT_THROW(expand_scenario_inputs({(kSource / "tests/tools").string()}), InputError);
}

}  // namespace
}  // namespace wmr
