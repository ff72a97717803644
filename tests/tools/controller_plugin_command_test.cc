// Tests controller plugins (`controller: {type: plugin, ...}`) through the wmrsim
// command: every broken library or parameter set is exit 2 with its whole one-line
// message and writes nothing; a plugin whose update() throws is exit 4 in run and
// check (a JUnit error, the other scenarios still checked) and one `error` row in a
// sweep; compare runs the plugin beside the registered laws; sweeps set its parameters;
// the plugin guide (tools/examples/README.md) shows the example plugin that CI builds as it is.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/registered_names.h"
#include "tests/tools/cli_test_support.h"
#include "tests/tools/junit_file.h"

namespace {

namespace fs = std::filesystem;

using wmr::testing::kSource;
using wmr::testing::slurp;

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string line; std::getline(s, line);) out.push_back(line);
  return out;
}

class PluginCommand : public wmr::testing::CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    // Copies beside the scenarios, so that they are named relative to them.
    fs::create_directories(dir_ / "plugins");
    for (const char* plugin :
         {WMRSIM_TEST_PLUGIN_kanayama_plugin, WMRSIM_TEST_PLUGIN_throwing_plugin,
          WMRSIM_TEST_PLUGIN_no_entry_plugin, WMRSIM_TEST_PLUGIN_wrong_abi_plugin}) {
      fs::copy_file(plugin, dir_ / "plugins" / fs::path(plugin).filename());
    }
  }
  /// The paper's kinematic circle for 2 s with `controller` (lines indented by two
  /// spaces, `type:` on line 9) as its controller block, written to dir_/name.
  fs::path plugin_scenario(const std::string& name, const std::string& controller,
                           const std::string& expect = "") {
    std::ostringstream text;
    text << "name: " << fs::path(name).stem().string() << "\n"                           // 1
         << "robot: " << (kSource / "robots/paper_wmr/paper_wmr.urdf").string() << "\n"  // 2
         << "mode: kinematic\n"                                                          // 3
         << "duration: 2.0\n"                                                            // 4
         << "physics: {dt: 0.001}\n"                                                     // 5
         << "trajectory: {type: circle, speed: 1.0, angular_speed: 1.0}\n"               // 6
         << "initial_pose: [0.0, -0.5, 0.0]\n"                                           // 7
         << "controller:\n"                                                              // 8
         << controller;                                                                  // 9...
    if (!expect.empty()) text << "expect: " << expect << "\n";
    std::ofstream(dir_ / name) << text.str();
    return dir_ / name;
  }
  static std::string plugin_block(const std::string& library, const std::string& parameters) {
    return "  type: plugin\n  period: 0.1\n  library: " + library + "\n" +    // 9, 10, 11
           (parameters.empty() ? "" : "  parameters: " + parameters + "\n");  // 12
  }
  /// `wmrsim run s.yaml` on a scenario that must not load: exit 2, `message` alone on
  /// stderr, nothing on stdout or under --out.
  void expect_bad_input(const std::string& controller, const std::string& message) {
    plugin_scenario("s.yaml", controller);
    const auto r = wmrsim("run s.yaml --out o");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.err, "wmrsim: error: " + message + "\n");
    EXPECT_EQ(r.out, "");
    EXPECT_FALSE(fs::exists(dir_ / "o"));
  }
};

TEST_F(PluginCommand, AMissingLibraryIsBadInput) {
  expect_bad_input(plugin_block("plugins/libmissing.so", ""),
                   "s.yaml:11:12: controller.library: no such file: plugins/libmissing.so (got "
                   "plugins/libmissing.so)");
}

TEST_F(PluginCommand, AFileThatIsNoLibraryIsBadInput) {
  std::ofstream(dir_ / "plugins/fake.so") << std::string(200, 'x');
  expect_bad_input(
      plugin_block("plugins/fake.so", ""),
      "s.yaml:11:12: controller.library: cannot load it: " + (dir_ / "plugins/fake.so").string() +
          ": invalid ELF header (got plugins/fake.so)");
}

TEST_F(PluginCommand, ALibraryWithoutTheEntrySymbolIsBadInput) {
  expect_bad_input(plugin_block("plugins/libno_entry_plugin.so", ""),
                   "s.yaml:11:12: controller.library: not a wmrsim controller plugin: it has no "
                   "symbol wmrsim_controller_plugin (add WMRSIM_CONTROLLER_PLUGIN(YourLaw) to "
                   "its source) (got plugins/libno_entry_plugin.so)");
}

TEST_F(PluginCommand, AnotherAbiVersionIsBadInput) {
  expect_bad_input(plugin_block("plugins/libwrong_abi_plugin.so", ""),
                   "s.yaml:11:12: controller.library: built for controller plugin ABI version "
                   "999, this wmrsim loads version 1: rebuild it against this wmrsim's "
                   "<wmrsim/controller_plugin.h> (got plugins/libwrong_abi_plugin.so)");
}

TEST_F(PluginCommand, AParameterTheConstructorNeedsIsBadInputWhenMissing) {
  expect_bad_input(plugin_block("plugins/libkanayama_plugin.so", "{kx: 1.0, ktheta: 2.0}"),
                   "s.yaml:12:15: controller.parameters: rejected by libkanayama_plugin.so: "
                   "parameter ky is not set (got {kx: 1.0, ktheta: 2.0})");
  // Without any parameters the error is placed at the controller map.
  expect_bad_input(plugin_block("plugins/libkanayama_plugin.so", ""),
                   "s.yaml:9:3: controller.parameters: rejected by libkanayama_plugin.so: "
                   "parameter kx is not set (got none)");
}

TEST_F(PluginCommand, AParameterTheConstructorRefusesIsBadInput) {
  expect_bad_input(plugin_block("plugins/libkanayama_plugin.so", "{kx: -1, ky: 1, ktheta: 2}"),
                   "s.yaml:12:15: controller.parameters: rejected by libkanayama_plugin.so: kx "
                   "must be >= 0 (got {kx: -1, ky: 1, ktheta: 2})");
}

TEST_F(PluginCommand, ANonNumericParameterIsBadInput) {
  expect_bad_input(plugin_block("plugins/libkanayama_plugin.so", "{kx: fast, ky: 1, ktheta: 2}"),
                   "s.yaml:12:20: controller.parameters.kx: expected a number (got fast)");
}

TEST_F(PluginCommand, PluginsTakeParametersNotGainsAndNeedALibrary) {
  expect_bad_input(plugin_block("plugins/libkanayama_plugin.so", "{kx: 1, ky: 1, ktheta: 2}") +
                       "  gains: {kx: 1}\n",
                   "s.yaml:13:3: controller.gains: unknown key, expected one of library, limits, "
                   "parameters, period, type (got gains)");
  expect_bad_input("  type: plugin\n  period: 0.1\n",
                   "s.yaml:9:3: controller.library: missing required key (got controller "
                   "without it)");
  expect_bad_input(
      "  type: kanayama\n  period: 0.1\n  gains: {kx: 1, ky: 1, ktheta: 2}\n"
      "  library: plugins/libkanayama_plugin.so\n",
      "s.yaml:12:3: controller.library: unknown key, expected one of gains, "
      "limits, period, type (got library)");
}

TEST_F(PluginCommand, RunsAndNamesTheLawInItsSummary) {
  plugin_scenario("s.yaml",
                  plugin_block("plugins/libkanayama_plugin.so", "{kx: 1, ky: 1, ktheta: 2}"));
  const auto r = wmrsim("run s.yaml --out o");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("(kinematic mode, kanayama_plugin, ground_truth feedback): ok"),
            std::string::npos)
      << r.out;
  EXPECT_NE(slurp(dir_ / "o/summary.json").find("\"controller\": \"kanayama_plugin\""),
            std::string::npos);
}

TEST_F(PluginCommand, AnUpdateThatThrowsIsAControllerErrorInRun) {
  plugin_scenario("s.yaml", plugin_block("plugins/libthrowing_plugin.so", ""));
  const auto r = wmrsim("run s.yaml --out o");
  EXPECT_EQ(r.exit_code, 4) << r.out << r.err;
  EXPECT_EQ(r.err,
            "wmrsim: error: controller thrower failed at step 200 (t = 0.200000 s): no solution "
            "for this pose\n");
}

TEST_F(PluginCommand, AnUpdateThatThrowsIsAJunitErrorInCheckAndTheOthersStillRun) {
  fs::create_directories(dir_ / "suite");
  plugin_scenario("suite/a_throws.yaml", plugin_block("../plugins/libthrowing_plugin.so", ""));
  plugin_scenario("suite/b_plugin.yaml",
                  plugin_block("../plugins/libkanayama_plugin.so", "{kx: 1, ky: 1, ktheta: 2}"),
                  "{rms_position_error_m: {max: 1.0}}");
  const auto r = wmrsim("check suite --junit junit.xml --out o");
  EXPECT_EQ(r.exit_code, 4) << r.out << r.err;
  EXPECT_NE(r.out.find("1 passed"), std::string::npos) << r.out;

  const wmr::testing::JunitFile junit(dir_ / "junit.xml");
  ASSERT_TRUE(junit.loaded());
  EXPECT_EQ(junit.total("tests"), 2);
  EXPECT_EQ(junit.total("errors"), 1);
  const auto* c = junit.first_case();
  ASSERT_NE(c, nullptr);
  EXPECT_STREQ(c->Attribute("name"), "a_throws");
  const auto* error = c->FirstChildElement("error");
  ASSERT_NE(error, nullptr);
  EXPECT_STREQ(error->Attribute("type"), "controller_error");
  EXPECT_STREQ(error->Attribute("message"),
               "controller thrower failed at step 200 (t = 0.200000 s): no solution for this pose");
  c = c->NextSiblingElement("testcase");
  EXPECT_STREQ(c->Attribute("name"), "b_plugin");
  EXPECT_EQ(c->FirstChildElement(), nullptr);
}

// A plugin that calls exit(0) or crashes in update() takes down its scenario's process
// only: check reports that scenario as crashed (JUnit error, exit 4) and checks the rest.
// It was exit 0 with nothing printed and no JUnit (exit), or the whole check dying of
// signal 11 (crash), the other scenarios never run.
TEST_F(PluginCommand, ACheckWhosePluginExitsOrCrashesReportsItAndChecksTheRest) {
  fs::create_directories(dir_ / "suite");
  plugin_scenario("suite/a_exits.yaml",
                  plugin_block("../plugins/libthrowing_plugin.so", "{exit_code: 0}"));
  plugin_scenario("suite/b_plugin.yaml",
                  plugin_block("../plugins/libkanayama_plugin.so", "{kx: 1, ky: 1, ktheta: 2}"),
                  "{rms_position_error_m: {max: 1.0}}");
  plugin_scenario("suite/c_crashes.yaml",
                  plugin_block("../plugins/libthrowing_plugin.so", "{signal: 11}"));
  for (const char* jobs : {"1", "2"}) {
    SCOPED_TRACE(jobs);
    const auto r = wmrsim(std::string("check suite --junit o/junit.xml --out o --jobs ") + jobs);
    EXPECT_EQ(r.exit_code, 4) << r.out << r.err;
    const auto out = lines(r.out);
    ASSERT_GE(out.size(), 4u) << r.out;
    EXPECT_EQ(out[0].rfind("  ERROR    a_exits ", 0), 0u) << out[0];
    // Code 0 as the plugin asked, or a sanitizer's own at exit: either way no result.
    EXPECT_NE(out[0].find("crashed: the scenario's process exited with code "), std::string::npos)
        << out[0];
    EXPECT_EQ(out[1].rfind("  pass     b_plugin ", 0), 0u) << out[1];
    EXPECT_EQ(out[2].rfind("  ERROR    c_crashes ", 0), 0u) << out[2];
    EXPECT_NE(out[2].find("crashed: the scenario's process "), std::string::npos) << out[2];
    EXPECT_NE(r.out.find("3 scenarios: 1 passed, 0 failed, 0 diverged, 2 errors"),
              std::string::npos)
        << r.out;

    const wmr::testing::JunitFile junit(dir_ / "o/junit.xml");
    ASSERT_TRUE(junit.loaded());
    EXPECT_EQ(junit.total("tests"), 3);
    EXPECT_EQ(junit.total("errors"), 2);
    const auto* c = junit.first_case();
    ASSERT_NE(c, nullptr);
    ASSERT_NE(c->FirstChildElement("error"), nullptr);
    EXPECT_STREQ(c->FirstChildElement("error")->Attribute("type"), "crashed");
    EXPECT_TRUE(fs::is_regular_file(dir_ / "o/index.html"));
    EXPECT_TRUE(fs::is_regular_file(dir_ / "o/b_plugin/log.csv"));
  }
}

TEST_F(PluginCommand, SweepsSetItsParametersAndAThrowIsOneErrorRow) {
  plugin_scenario("base.yaml", plugin_block("plugins/libthrowing_plugin.so", "{fail_at: 3}"));
  std::ofstream(dir_ / "sweep.yaml")
      << "name: throws\nbase: base.yaml\ngrid:\n  controller.parameters.fail_at: [3, 1000]\n";
  const auto r = wmrsim("sweep sweep.yaml --jobs 2 --out sw");
  EXPECT_EQ(r.exit_code, 4) << r.out << r.err;
  const auto rows = lines(slurp(dir_ / "sw/results.csv"));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].rfind("index,seed,controller.parameters.fail_at,", 0), 0u) << rows[0];
  EXPECT_EQ(rows[0].substr(rows[0].rfind(',')), ",status");
  EXPECT_EQ(rows[1].rfind("0,", 0), 0u);
  EXPECT_EQ(rows[1].substr(rows[1].rfind(',')), ",error") << rows[1];
  EXPECT_EQ(rows[2].substr(rows[2].rfind(',')), ",ok") << rows[2];
  EXPECT_NE(r.err.find("run 0: controller thrower failed at step 200"), std::string::npos) << r.err;
}

// The plugin's library is part of the sweep's fingerprint, as the robot's files are: a
// resume after the library was rebuilt once merged rows of two laws without a word.
TEST_F(PluginCommand, ASweepResumedAfterThePluginChangedIsRefused) {
  plugin_scenario("base.yaml",
                  plugin_block("plugins/libkanayama_plugin.so", "{kx: 10, ky: 64, ktheta: 16}"));
  std::ofstream(dir_ / "sweep.yaml")
      << "name: rebuilt\nbase: base.yaml\ngrid:\n  controller.parameters.kx: [5, 10]\n";
  ASSERT_EQ(wmrsim("sweep sweep.yaml --jobs 2 --out sw").exit_code, 0);
  fs::remove(dir_ / "sw/results.csv");
  fs::remove(dir_ / "sw/runs/000000.csv");
  {
    // Appended bytes: the same code still loads, but it is another file.
    std::ofstream library(dir_ / "plugins/libkanayama_plugin.so", std::ios::app | std::ios::binary);
    library << "rebuilt";
  }
  const auto resumed = wmrsim("sweep sweep.yaml --jobs 2 --out sw");
  EXPECT_EQ(resumed.exit_code, 2) << resumed.out << resumed.err;
  EXPECT_NE(resumed.err.find("holds the results of another sweep"), std::string::npos)
      << resumed.err;
  EXPECT_FALSE(fs::exists(dir_ / "sw/results.csv"));
}

// A plugin that calls exit(0) in update() ends its worker before the row is written: the
// sweep records that run as crashed and finishes (it said "3/3 runs, 0 failed", then
// "stopped with 1 of 3 runs done; run the same command again", exit 4, on every rerun).
TEST_F(PluginCommand, ASweepRunWhosePluginExitsIsOneCrashedRow) {
  plugin_scenario("base.yaml", plugin_block("plugins/libthrowing_plugin.so", "{fail_at: 3}"));
  std::ofstream(dir_ / "sweep.yaml")
      << "name: exits\nbase: base.yaml\ngrid:\n  controller.parameters.exit_code: [0, -1]\n"
      << "  controller.parameters.fail_at: [3]\n";
  const auto r = wmrsim("sweep sweep.yaml --jobs 2 --out sw");
  EXPECT_EQ(r.exit_code, 4) << r.out << r.err;  // a crashed run is an error
  const auto rows = lines(slurp(dir_ / "sw/results.csv"));
  ASSERT_EQ(rows.size(), 3u) << r.err;
  EXPECT_EQ(rows[1].substr(rows[1].rfind(',')), ",crashed") << rows[1];
  EXPECT_EQ(rows[2].substr(rows[2].rfind(',')), ",error") << rows[2];  // it threw
  // Code 0 as the plugin asked, or a sanitizer's own at exit: either way no row.
  EXPECT_NE(r.err.find("run 0: worker exited with code "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(" without writing its row"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("run the same command again"), std::string::npos) << r.err;
}

TEST_F(PluginCommand, ASweepKeyBelowAParameterIsBadInput) {
  plugin_scenario("base.yaml",
                  plugin_block("plugins/libkanayama_plugin.so", "{kx: 1, ky: 1, ktheta: 2}"));
  std::ofstream(dir_ / "sweep.yaml")
      << "name: bad\nbase: base.yaml\ngrid:\n  controller.parameters.kx.y: [1]\n";
  const auto r = wmrsim("sweep sweep.yaml --out sw");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "wmrsim: error: sweep.yaml:4:3: grid.controller.parameters.kx.y: kx is a number, "
            "not a map (got y)\n");
  // A parameter the plugin refuses: the run and its values are named at `base`.
  std::ofstream(dir_ / "sweep.yaml")
      << "name: bad\nbase: base.yaml\ngrid:\n  controller.parameters.kx: [1, -2]\n";
  const auto refused = wmrsim("sweep sweep.yaml --out sw");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_EQ(refused.err,
            "wmrsim: error: sweep.yaml:2:7: base: run 1 (controller.parameters.kx=-2): "
            "controller.parameters: rejected by libkanayama_plugin.so: kx must be >= 0 (got "
            "{kx: -2, ky: 1, ktheta: 2})\n");
  EXPECT_FALSE(fs::exists(dir_ / "sw"));
}

TEST_F(PluginCommand, CompareRunsThePluginBesideTheRegisteredLaws) {
  // The plugin computes Kanayama's law with compare's default Kanayama gains.
  plugin_scenario("s.yaml",
                  plugin_block("plugins/libkanayama_plugin.so", "{kx: 1, ky: 1, ktheta: 2}"));
  const auto r = wmrsim("compare s.yaml --no-plots --out c");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto csv = lines(slurp(dir_ / "c/comparison.csv"));
  ASSERT_EQ(csv.size(), 5u);
  EXPECT_EQ(csv[1].rfind("kanayama_plugin,ok,", 0), 0u) << csv[1];
  EXPECT_EQ(csv[2].rfind("improved_smc,ok,", 0), 0u) << csv[2];
  EXPECT_EQ(csv[4].rfind("kanayama,ok,", 0), 0u) << csv[4];
  EXPECT_EQ(csv[1].substr(csv[1].find(',')), csv[4].substr(csv[4].find(',')));
  EXPECT_TRUE(fs::is_regular_file(dir_ / "c/kanayama_plugin/log.csv"));
  EXPECT_NE(slurp(dir_ / "c/comparison.md").find("Gains: the scenario's for kanayama_plugin"),
            std::string::npos);

  const auto picked = wmrsim("compare s.yaml --controllers kanayama,plugin --no-plots --out d");
  ASSERT_EQ(picked.exit_code, 0) << picked.err;
  const auto two = lines(slurp(dir_ / "d/comparison.csv"));
  ASSERT_EQ(two.size(), 3u);
  EXPECT_EQ(two[2].rfind("kanayama_plugin,ok,", 0), 0u) << two[2];

  const auto unknown = wmrsim("compare s.yaml --controllers pid --no-plots --out e");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_EQ(unknown.err,
            "wmrsim: error: --controllers: unknown controller, expected a comma-separated list "
            "of " +
                wmr::testing::controller_types_plugin_first() + " (got \"pid\")\n");
}

TEST(ReadmeExample, ShowsTheExamplePluginThatCiBuildsVerbatim) {
  const std::string readme = slurp(kSource / "tools/examples/README.md");
  const fs::path example = kSource / "tools/examples/feedback_linearization_plugin";
  for (const char* file : {"CMakeLists.txt", "feedback_linearization.cc"}) {
    const std::string text = slurp(example / file);
    ASSERT_FALSE(text.empty()) << file;
    EXPECT_NE(
        readme.find("```" + std::string(file[0] == 'C' ? "cmake" : "cpp") + "\n" + text + "```\n"),
        std::string::npos)
        << "tools/examples/README.md does not show " << file << " as it is";
  }
}

// The guide's build lands where the shipped scenario looks (its `cmake -S . -B build` did
// not: "controller.library: no such file"), the folder tools/dev/plugin_example (run by
// CI) builds into.
TEST(ReadmeExample, TheGuidesBuildLandsWhereTheShippedScenarioLooks) {
  const std::string readme = slurp(kSource / "tools/examples/README.md");
  const std::string folder = "build/examples/feedback_linearization";
  EXPECT_NE(readme.find("cmake -S tools/examples/feedback_linearization_plugin -B " + folder),
            std::string::npos);
  EXPECT_NE(readme.find("cmake --build " + folder), std::string::npos);
  EXPECT_NE(slurp(kSource / "tools/dev/plugin_example").find("/" + folder + "\""),
            std::string::npos);
  const std::string scenario = slurp(kSource / "scenarios/plugins/feedback_linearization.yaml");
  const std::string key = "library: ";
  const std::size_t at = scenario.find(key);
  ASSERT_NE(at, std::string::npos);
  const std::string library =
      scenario.substr(at + key.size(), scenario.find('\n', at) - at - key.size());
  EXPECT_EQ((fs::path("scenarios/plugins") / library).lexically_normal().parent_path().string(),
            folder);
}

}  // namespace
