// Tests Python laws named by scenarios (`controller: {type: python, ...}`) through the
// wmrsim command: a Python law computing the built-in kanayama gives its run byte for
// byte in run, check, sweep and compare; a run is deterministic; a law that raises ends
// the run as a plugin's throw does (exit 4, a JUnit error, an `error` row); sweeps with
// --jobs 1 and 2 agree; load problems that the corpus (tests/data/bad) does not pin.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/tools/cli_test_support.h"
#include "tests/tools/junit_file.h"

namespace {

namespace fs = std::filesystem;

using wmr::testing::kSource;
using wmr::testing::lines;
using wmr::testing::slurp;

/// The "metrics" object of a summary.json, as written.
std::string metrics_text(const std::string& summary) {
  const std::size_t begin = summary.find("\"metrics\"");
  return summary.substr(begin, summary.find('}', begin) - begin);
}

class PythonLawCommand : public wmr::testing::CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    fs::create_directories(dir_ / "laws");
    for (const char* file : {"laws.py", "syntax_error.py"}) {
      fs::copy_file(kSource / "tests/data/python_laws" / file, dir_ / "laws" / file);
    }
  }
  /// A 4 s figure eight (the robot 0.5 m off and turned 0.5 rad, so that every term of
  /// the law works) in `mode` with `controller` (lines indented by two spaces) as its
  /// controller block, written to dir_/name.
  fs::path scenario(const std::string& name, const std::string& controller,
                    const std::string& mode = "kinematic", const std::string& expect = "") {
    return paper_scenario(name,
                          "mode: " + mode + "\nduration: 4.0\nphysics: {dt: 0.001}\n" +
                              "trajectory: {type: figure_eight, half_width: 2.0, period: 20.0}\n" +
                              "initial_pose: [0.0, -0.5, 0.5]\ncontroller:\n" + controller,
                          expect);
  }
  static std::string python_block(const std::string& module, const std::string& class_name,
                                  const std::string& parameters = "") {
    return "  type: python\n  period: 0.1\n  module: " + module + "\n  class: " + class_name +
           "\n" + (parameters.empty() ? "" : "  parameters: " + parameters + "\n");
  }
  static std::string kanayama_python(const std::string& module = "laws/laws.py") {
    return python_block(module, "Kanayama", "{kx: 1.0, ky: 1.0, ktheta: 2.0}");
  }
  static std::string kanayama_built_in() {
    return "  type: kanayama\n  period: 0.1\n  gains: {kx: 1.0, ky: 1.0, ktheta: 2.0}\n";
  }
};

// The same equations in Python and C++ round alike, so the log (every command, pose and
// error, printed to 17 digits) is the same file; in physics mode too, where the
// commands go through the motors, drivers and contacts.
TEST_F(PythonLawCommand, RunReproducesTheBuiltInLawByteForByte) {
  for (const std::string mode : {"kinematic", "physics"}) {
    scenario("py.yaml", kanayama_python(), mode);
    scenario("cc.yaml", kanayama_built_in(), mode);
    const auto py = wmrsim("run py.yaml --out py_" + mode);
    ASSERT_EQ(py.exit_code, 0) << py.out << py.err;
    EXPECT_NE(py.out.find("(" + mode + " mode, Kanayama, "), std::string::npos) << py.out;
    ASSERT_EQ(wmrsim("run cc.yaml --out cc_" + mode).exit_code, 0);
    const std::string log = slurp(dir_ / ("py_" + mode) / "log.csv");
    EXPECT_GT(lines(log).size(), 40u);
    EXPECT_EQ(log, slurp(dir_ / ("cc_" + mode) / "log.csv")) << mode;
    const std::string summary = slurp(dir_ / ("py_" + mode) / "summary.json");
    EXPECT_NE(summary.find("\"controller\": \"Kanayama\""), std::string::npos) << summary;
    EXPECT_EQ(metrics_text(summary), metrics_text(slurp(dir_ / ("cc_" + mode) / "summary.json")));
  }
}

TEST_F(PythonLawCommand, TheSameScenarioTwiceGivesTheSameLog) {
  scenario("py.yaml", kanayama_python(), "physics");
  ASSERT_EQ(wmrsim("run py.yaml --out a").exit_code, 0);
  ASSERT_EQ(wmrsim("run py.yaml --out b").exit_code, 0);
  EXPECT_EQ(slurp(dir_ / "a/log.csv"), slurp(dir_ / "b/log.csv"));
}

// check runs each scenario in a process of its own: each embeds its interpreter.
TEST_F(PythonLawCommand, CheckJudgesItAndReproducesTheBuiltInLaw) {
  scenario("suite/a_python.yaml", kanayama_python("../laws/laws.py"), "kinematic",
           "{rms_position_error_m: {max: 1.0}}");
  scenario("suite/b_built_in.yaml", kanayama_built_in(), "kinematic",
           "{rms_position_error_m: {max: 1.0}}");
  const auto r = wmrsim("check suite --junit junit.xml --out o");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("2 passed"), std::string::npos) << r.out;
  EXPECT_EQ(slurp(dir_ / "o/a_python/log.csv"), slurp(dir_ / "o/b_built_in/log.csv"));
  EXPECT_NE(slurp(dir_ / "o/a_python/report.md").find("Kanayama (python `"), std::string::npos);
}

TEST_F(PythonLawCommand, ALawThatRaisesIsAControllerErrorInRunAndCheck) {
  scenario("s.yaml", python_block("laws/laws.py", "Raiser"));
  const auto r = wmrsim("run s.yaml --out o");
  EXPECT_EQ(r.exit_code, 4) << r.out << r.err;
  EXPECT_EQ(r.err,
            "wmrsim: error: controller Raiser failed at step 200 (t = 0.200000 s): "
            "ZeroDivisionError: float division by zero (laws.py:39)\n");

  scenario("suite/a_raises.yaml", python_block("../laws/laws.py", "Raiser"));
  scenario("suite/b_python.yaml", kanayama_python("../laws/laws.py"), "kinematic",
           "{rms_position_error_m: {max: 1.0}}");
  const auto c = wmrsim("check suite --junit junit.xml --out c");
  EXPECT_EQ(c.exit_code, 4) << c.out << c.err;
  EXPECT_NE(c.out.find("1 passed"), std::string::npos) << c.out;
  const wmr::testing::JunitFile junit(dir_ / "junit.xml");
  ASSERT_TRUE(junit.loaded());
  EXPECT_EQ(junit.total("tests"), 2);
  EXPECT_EQ(junit.total("errors"), 1);
  ASSERT_NE(junit.first_case(), nullptr);
  const auto* error = junit.first_case()->FirstChildElement("error");
  ASSERT_NE(error, nullptr);
  EXPECT_STREQ(error->Attribute("type"), "controller_error");
}

// A sweep forks one worker per run from the process that loaded the laws: each runs its
// law in its own copy of the interpreter, so --jobs 2 runs two at once and gives the
// rows of --jobs 1. Changing the class's parameter changes the run.
TEST_F(PythonLawCommand, SweepsSetItsParametersAndAgreeForAnyJobs) {
  scenario("base.yaml", kanayama_python());
  std::ofstream(dir_ / "sweep.yaml")
      << "name: gains\nbase: base.yaml\ngrid:\n  controller.parameters.kx: [0.5, 1.0, 2.0]\n";
  const auto one = wmrsim("sweep sweep.yaml --jobs 1 --out s1");
  ASSERT_EQ(one.exit_code, 0) << one.out << one.err;
  const auto two = wmrsim("sweep sweep.yaml --jobs 2 --out s2");
  ASSERT_EQ(two.exit_code, 0) << two.out << two.err;
  const auto rows = lines(slurp(dir_ / "s1/results.csv"));
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(slurp(dir_ / "s1/results.csv"), slurp(dir_ / "s2/results.csv"));
  EXPECT_EQ(rows[0].rfind("index,seed,controller.parameters.kx,", 0), 0u) << rows[0];
  EXPECT_NE(rows[1].substr(rows[1].find(",0.5,") + 5), rows[3].substr(rows[3].find(",2,") + 3));
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].substr(rows[i].rfind(',')), ",ok") << rows[i];
  }

  scenario("raising.yaml", python_block("laws/laws.py", "Raiser"));
  std::ofstream(dir_ / "raising_sweep.yaml")
      << "name: raising\nbase: raising.yaml\ngrid:\n  duration: [0.1, 1.0]\n";
  const auto raising = wmrsim("sweep raising_sweep.yaml --jobs 2 --out s3");
  EXPECT_EQ(raising.exit_code, 4) << raising.out << raising.err;
  const auto raised = lines(slurp(dir_ / "s3/results.csv"));
  ASSERT_EQ(raised.size(), 3u);
  EXPECT_EQ(raised[1].substr(raised[1].rfind(',')), ",ok") << raised[1];  // 2 ticks: no raise
  EXPECT_EQ(raised[2].substr(raised[2].rfind(',')), ",error") << raised[2];
}

TEST_F(PythonLawCommand, CompareRunsItBesideTheRegisteredLaws) {
  scenario("s.yaml", kanayama_python());
  const auto r = wmrsim("compare s.yaml --no-plots --out c");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto csv = lines(slurp(dir_ / "c/comparison.csv"));
  ASSERT_EQ(csv.size(), 5u);
  EXPECT_EQ(csv[1].rfind("Kanayama,ok,", 0), 0u) << csv[1];
  EXPECT_EQ(csv[4].rfind("kanayama,ok,", 0), 0u) << csv[4];
  EXPECT_EQ(csv[1].substr(csv[1].find(',')), csv[4].substr(csv[4].find(',')));
  EXPECT_NE(slurp(dir_ / "c/comparison.md").find("Gains: the scenario's for Kanayama (python `"),
            std::string::npos);
  const auto picked = wmrsim("compare s.yaml --controllers python,kanayama --no-plots --out d");
  ASSERT_EQ(picked.exit_code, 0) << picked.err;
  EXPECT_EQ(lines(slurp(dir_ / "d/comparison.csv")).size(), 3u);
}

// The embedded interpreter is never finalized: what a law prints is flushed at the end
// of its run, also when stdout is a file (block-buffered).
TEST_F(PythonLawCommand, WhatALawPrintsReachesStdout) {
  scenario("s.yaml", python_block("laws/laws.py", "Printer"));
  const auto r = wmrsim("run s.yaml --out o");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("first command from Printer\n"), std::string::npos) << r.out;
}

// The message of a syntax error is Python's own (it varies between Python versions), so
// it is matched in part, not pinned in the corpus.
TEST_F(PythonLawCommand, AModuleWithASyntaxErrorIsBadInputAtItsModuleKey) {
  scenario("s.yaml", python_block("laws/syntax_error.py", "Broken"));
  const auto r = wmrsim("run s.yaml --out o");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err.rfind("wmrsim: error: s.yaml:11:11: controller.module: raised on import: "
                        "SyntaxError: ",
                        0),
            0u)
      << r.err;
  EXPECT_NE(r.err.find("line 2"), std::string::npos) << r.err;
  EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "o"));
}

// A wmrsim without its bridge beside it (a copy elsewhere; an install without Python)
// refuses the scenario at its type, naming the module it looked for.
TEST_F(PythonLawCommand, WithoutTheBridgeTheTypeIsBadInput) {
  fs::create_directories(dir_ / "bin");
  fs::copy_file(WMRSIM_BINARY, dir_ / "bin/wmrsim");
  scenario("s.yaml", kanayama_python());
  const auto r = run_binary(dir_ / "bin/wmrsim", "run s.yaml --out o");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const std::string bridge = (dir_ / "bin/wmrsim-python.so").string();
  EXPECT_EQ(r.err, "wmrsim: error: s.yaml:9:9: controller.type: needs the Python bridge " + bridge +
                       ", which cannot be loaded: " + bridge +
                       ": cannot open shared object file: No such file or directory (it is built "
                       "and installed next to the wmrsim executable when python3-dev and "
                       "pybind11-dev are installed) (got python)\n");
  EXPECT_FALSE(fs::exists(dir_ / "o"));
  // A scenario without a Python law never loads it.
  wmr::testing::CliTest::circle_scenario("builtin.yaml", 0.5, "");
  EXPECT_EQ(run_binary(dir_ / "bin/wmrsim", "run builtin.yaml --out b").exit_code, 0);
}

// Only a scenario with a Python law maps the bridge and libpython.
TEST_F(PythonLawCommand, OnlyAPythonLawLoadsTheBridgeAndLibpython) {
  scenario("py.yaml", kanayama_python());
  scenario("cc.yaml", kanayama_built_in());
  const auto traced_run = [&](const std::string& file) {
    const fs::path trace = dir_ / ("trace_" + file);
    fs::create_directories(trace);
    const auto r = wmrsim_with_env("LD_DEBUG=files LD_DEBUG_OUTPUT=" + (trace / "ld").string(),
                                   "run " + file + " --quiet --out out_" + file);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return wmr::testing::loaded_objects(trace);
  };
  const auto is_python = [](const std::string& name) {
    return name == "wmrsim-python.so" || name.rfind("libpython3", 0) == 0;
  };
  const std::set<std::string> built_in = traced_run("cc.yaml");
  ASSERT_GT(built_in.size(), 3u);  // the trace works
  for (const std::string& object : built_in) EXPECT_FALSE(is_python(object)) << object;
  const std::set<std::string> python = traced_run("py.yaml");
  EXPECT_EQ(std::count_if(python.begin(), python.end(), is_python), 2) << python.size();
}

TEST_F(PythonLawCommand, ALawTakesParametersNotGains) {
  scenario("s.yaml", python_block("laws/laws.py", "Kanayama") + "  gains: {kx: 1.0}\n");
  const auto r = wmrsim("run s.yaml --out o");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("s.yaml:13:3: controller.gains: unknown key"), std::string::npos) << r.err;
}

}  // namespace
