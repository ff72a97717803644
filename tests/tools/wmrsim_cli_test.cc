// Tests the wmrsim command line end to end: exit codes, messages, and that bad input
// writes nothing under a final name.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/tools/cli_test_support.h"

namespace {

namespace fs = std::filesystem;

using wmr::testing::kSource;
using wmr::testing::slurp;
using Result = wmr::testing::CommandResult;

class WmrsimCli : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern =
        (fs::path(::testing::TempDir()) /
         ("cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
          "_XXXXXX"))
            .string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  Result wmrsim(const std::string& args) {
    const std::string command = std::string(WMRSIM_BINARY) + " " + args + " > " +
                                (dir_ / "stdout").string() + " 2> " + (dir_ / "stderr").string();
    const int status = std::system(command.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir_ / "stdout"),
            slurp(dir_ / "stderr")};
  }
  fs::path write_scenario(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    std::ofstream(path) << text;
    return path;
  }
  std::string circle_scenario(const std::string& extra) {
    std::string text = slurp(kSource / "scenarios/paper_circle.yaml");
    const std::string robot_key = "robot: ../robots/paper_wmr/paper_wmr.urdf";
    text.replace(text.find(robot_key), robot_key.size(),
                 "robot: " + (kSource / "robots/paper_wmr/paper_wmr.urdf").string());
    return text + extra;
  }
  fs::path dir_;
};

TEST_F(WmrsimCli, HelpOnEverySubcommand) {
  const Result top = wmrsim("--help");
  EXPECT_EQ(top.exit_code, 0);
  EXPECT_NE(top.out.find("run"), std::string::npos);
  const Result run = wmrsim("run --help");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_NE(run.out.find("--out"), std::string::npos);
  EXPECT_NE(run.out.find("--mode"), std::string::npos);
}

TEST_F(WmrsimCli, RunWritesLogAndSummaryAndNoTemporaries) {
  const fs::path out = dir_ / "run";
  const Result r = wmrsim("run " + (kSource / "scenarios/paper_circle.yaml").string() +
                          " --mode kinematic --out " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_regular_file(out / "log.csv"));
  const std::string summary = slurp(out / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"ok\""), std::string::npos);
  EXPECT_NE(summary.find("\"rms_position_error_m\""), std::string::npos);
  for (const auto& entry : fs::directory_iterator(out)) {
    EXPECT_NE(entry.path().filename().string().front(), '.') << entry.path();
  }
}

// A rerun without --frames leaves no frame of the previous run: frames/NNNNNN.png go, and
// frames/ with them when nothing else is in it; a file of the user's stays.
TEST_F(WmrsimCli, ARerunRemovesThePreviousRunsFrames) {
  const std::string run =
      "run " + (kSource / "scenarios/paper_circle_kinematic.yaml").string() + " --quiet --out ";
  for (const char* name : {"a", "b"}) {
    fs::create_directories(dir_ / name / "frames");
    for (const char* frame : {"000000.png", "000001.png"}) {
      std::ofstream(dir_ / name / "frames" / frame) << "old";
    }
  }
  std::ofstream(dir_ / "b/frames/notes.txt") << "mine";
  ASSERT_EQ(wmrsim(run + (dir_ / "a").string()).exit_code, 0);
  EXPECT_FALSE(fs::exists(dir_ / "a/frames"));
  ASSERT_EQ(wmrsim(run + (dir_ / "b").string()).exit_code, 0);
  EXPECT_FALSE(fs::exists(dir_ / "b/frames/000000.png"));
  EXPECT_FALSE(fs::exists(dir_ / "b/frames/000001.png"));
  EXPECT_TRUE(fs::is_regular_file(dir_ / "b/frames/notes.txt"));
}

TEST_F(WmrsimCli, MissedThresholdExitsOne) {
  const fs::path scenario =
      write_scenario("strict.yaml", circle_scenario("  max_position_error_m: {max: 1.0e-9}\n"));
  const Result r = wmrsim("run " + scenario.string() + " --out " + (dir_ / "o").string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.out.find("FAIL"), std::string::npos);
  EXPECT_NE(slurp(dir_ / "o/summary.json").find("\"status\": \"threshold_missed\""),
            std::string::npos);
}

TEST_F(WmrsimCli, BadInputExitsTwoAndWritesNothing) {
  std::string text = circle_scenario("");
  const std::size_t at = text.find("dt: 0.001");
  text.replace(at, 9, "dt: -1");
  const fs::path scenario = write_scenario("bad.yaml", text);
  // The value's line and column, 1-based, as the message must name them.
  const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n');
  const auto column = at + 4 - text.rfind('\n', at);
  const fs::path out = dir_ / "never";
  const Result r = wmrsim("run " + scenario.string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "wmrsim: error: " + scenario.string() + ":" + std::to_string(line) + ":" +
                       std::to_string(column) + ": physics.dt: must be > 0 (got -1)\n");
  EXPECT_FALSE(fs::exists(out));
}

// --set KEY=VALUE puts a value over the file's through the same schema: the run takes it,
// summary.json lists it, and a refused one names the --set key (exit 2, nothing written).
TEST_F(WmrsimCli, SetPutsAValueOverTheFilesThroughTheSchema) {
  const std::string s = write_scenario("s.yaml", circle_scenario("")).string();
  const std::string o = (dir_ / "o").string();
  const Result r =
      wmrsim("run " + s + " --out " + o + " --set duration=0.5 --set physics.dt=0.002 --quiet");
  ASSERT_LE(r.exit_code, 1) << r.err;  // ok, or a threshold missed in half a second
  const std::string summary = slurp(dir_ / "o/summary.json");
  // 0.5 s at 2 ms: 250 steps.
  EXPECT_NE(summary.find("\"steps\": 250,"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"overrides\": {\n    \"duration\": \"0.5\",\n    \"physics.dt\": "
                         "\"0.002\"\n  }"),
            std::string::npos)
      << summary;
  EXPECT_EQ(slurp(kSource / "scenarios/paper_circle.yaml").find("overrides"), std::string::npos);

  for (const auto& [set, message] : std::vector<std::pair<std::string, std::string>>{
           {"physics.dt=abc", s + ": --set physics.dt: expected a number (got abc)"},
           {"controller.gains.c=-1", s + ": --set controller.gains.c: must be >= 0 (got -1)"},
           {"physisc.dt=1", s + ": --set physisc.dt: unknown key"},
           {"abc", "--set: expected KEY=VALUE, e.g. physics.dt=0.002 (got abc)"}}) {
    const Result bad = wmrsim("run " + s + " --out " + (dir_ / "bad").string() + " --set " + set);
    EXPECT_EQ(bad.exit_code, 2) << set;
    EXPECT_EQ(bad.err.rfind("wmrsim: error: " + message, 0), 0u) << bad.err;
    EXPECT_FALSE(fs::exists(dir_ / "bad")) << set;
  }
}

TEST_F(WmrsimCli, MissingScenarioFile) {
  const Result r = wmrsim("run " + (dir_ / "absent.yaml").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "wmrsim: error: " + (dir_ / "absent.yaml").string() + ": no such file\n");
}

TEST_F(WmrsimCli, ScenarioThatIsADirectory) {
  const Result r = wmrsim("run " + dir_.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "wmrsim: error: " + dir_.string() + ": is a directory, expected a file\n");
}

TEST_F(WmrsimCli, UnknownOptionIsBadInput) {
  const Result r = wmrsim("run --speed 3");
  EXPECT_EQ(r.exit_code, 2);
}

TEST_F(WmrsimCli, ARerunRemovesTheEarlierRunsOutputsFirst) {
  // A rerun's report.md once linked plots and a video an earlier run had left, and a
  // rerun that failed left its new log beside the old summary.
  const fs::path out = dir_ / "rerun";
  fs::create_directories(out / "plots");
  std::ofstream(out / "plots/trajectory.png") << "old";
  std::ofstream(out / "video.mp4") << "old";
  std::ofstream(out / "summary.json") << "{\"old\": true}\n";
  std::ofstream(out / "notes.txt") << "mine";
  const Result r = wmrsim("run " + (kSource / "scenarios/paper_circle.yaml").string() +
                          " --mode kinematic --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string report = slurp(out / "report.md");
  EXPECT_EQ(report.find("plots/trajectory.png"), std::string::npos) << report;
  EXPECT_EQ(report.find("video.mp4"), std::string::npos) << report;
  EXPECT_FALSE(fs::exists(out / "plots/trajectory.png"));
  EXPECT_FALSE(fs::exists(out / "video.mp4"));
  EXPECT_EQ(slurp(out / "notes.txt"), "mine");  // not a run's file: left alone
}

TEST_F(WmrsimCli, UnwritableOutputFolder) {
  // A regular file where the output folder should go.
  std::ofstream(dir_ / "occupied") << "x";
  const Result r = wmrsim("run " + (kSource / "scenarios/paper_circle_kinematic.yaml").string() +
                          " --out " + (dir_ / "occupied").string());
  EXPECT_EQ(r.exit_code, 5);  // an output failure, not bad input
  EXPECT_EQ(r.err.rfind("wmrsim: error: " + (dir_ / "occupied").string() +
                            ": cannot create the output folder",
                        0),
            0u)
      << r.err;
}

// Starts wmrsim with `args`, lets it run for `wait`, sends `signal`, returns the exit
// status of the process.
/// Starts wmrsim with `args`, waits until `started` exists (the run is past loading; at
/// most 30 s, so a loaded machine cannot signal it during start-up) and then `wait`, and
/// sends `signal`; returns the wait status.
int run_and_signal(const std::vector<std::string>& args, const fs::path& started,
                   std::chrono::milliseconds wait, int signal) {
  std::vector<std::string> argv_text{WMRSIM_BINARY};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  EXPECT_EQ(posix_spawn(&pid, WMRSIM_BINARY, &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!fs::exists(started) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::this_thread::sleep_for(wait);
  kill(pid, signal);
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

TEST_F(WmrsimCli, SigtermWritesTheLogSoFarAndExits130) {
  // A 600 s physics run takes far longer than the half second it is given.
  std::string text = circle_scenario("");
  text.replace(text.find("duration: 20.0"), 14, "duration: 600.0");
  const fs::path scenario = write_scenario("long.yaml", text);
  const fs::path out = dir_ / "interrupted";
  for (const int signal : {SIGTERM, SIGINT}) {
    fs::remove_all(out);
    const int status = run_and_signal({"run", scenario.string(), "--out", out.string()},
                                      out / ".wmrsim.lock", std::chrono::milliseconds(300), signal);
    ASSERT_TRUE(WIFEXITED(status)) << "signal " << signal;
    EXPECT_EQ(WEXITSTATUS(status), 130);
    const std::string summary = slurp(out / "summary.json");
    EXPECT_NE(summary.find("\"status\": \"interrupted\""), std::string::npos) << summary;
    const std::string log = slurp(out / "log.csv");
    EXPECT_GT(std::count(log.begin(), log.end(), '\n'), 2);  // header, rows, final row
    EXPECT_LT(std::count(log.begin(), log.end(), '\n'), 6001);
  }
}

TEST_F(WmrsimCli, KillNineLeavesNoPartialFileUnderAFinalName) {
  std::string text = circle_scenario("");
  text.replace(text.find("duration: 20.0"), 14, "duration: 600.0");
  const fs::path scenario = write_scenario("long.yaml", text);
  const fs::path out = dir_ / "killed";
  const int status = run_and_signal({"run", scenario.string(), "--out", out.string()},
                                    out / ".wmrsim.lock", std::chrono::milliseconds(200), SIGKILL);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_FALSE(fs::exists(out / "log.csv"));
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  // The unfinished log had no name (O_TMPFILE): nothing is left but the lock file, which
  // locks nothing once its holder is gone.
  for (const auto& entry : fs::directory_iterator(out)) {
    EXPECT_EQ(entry.path().filename(), ".wmrsim.lock") << entry.path();
  }
}

}  // namespace
