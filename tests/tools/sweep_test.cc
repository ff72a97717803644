// Tests wmrsim sweep and merge end to end: shards merge into the unsharded table byte
// for byte, seeds do not depend on --jobs or sharding, a killed sweep resumes without
// lost or duplicated rows, and bad sweep files give exit 2 with file:line:col.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "sim/io/input_error.h"
#include "sim/scenario/sweep_seed.h"
#include "tests/tools/cli_test_support.h"
#include "tools/cli/shard_selection.h"

namespace {

namespace fs = std::filesystem;

using wmr::testing::kSource;
using wmr::testing::slurp;
using Result = wmr::testing::CommandResult;

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

class Sweep : public ::testing::Test {
 protected:
  void SetUp() override {
    // A fresh folder of its own: a fixed name would be shared with other checkouts'
    // runs of this test (whose binary makes another sweep).
    std::string pattern =
        (fs::path(::testing::TempDir()) /
         ("sweep_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
          "_XXXXXX"))
            .string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
    // The paper circle in kinematic mode, its robot path made absolute.
    std::string base = slurp(kSource / "scenarios/paper_circle.yaml");
    const std::string robot_key = "robot: ../robots/paper_wmr/paper_wmr.urdf";
    base.replace(base.find(robot_key), robot_key.size(),
                 "robot: " + (kSource / "robots/paper_wmr/paper_wmr.urdf").string());
    std::ofstream(dir_ / "base.yaml") << base;
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  Result wmrsim(const std::string& args, const std::string& env = "") {
    const std::string command = env + " " + std::string(WMRSIM_BINARY) + " " + args + " > " +
                                (dir_ / "stdout").string() + " 2> " + (dir_ / "stderr").string();
    const int status = std::system(command.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir_ / "stdout"),
            slurp(dir_ / "stderr")};
  }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  /// 3 x 2 grid points x 2 Monte Carlo samples = 12 short kinematic runs.
  fs::path small_sweep(double duration = 2.0) {
    return write("small.yaml", "name: small\nbase: base.yaml\nseed: 42\nset: {duration: " +
                                   std::to_string(duration) +
                                   ", encoders: {noise_counts: 1.0}, feedback: odometry}\n"
                                   "grid:\n"
                                   "  controller.gains.h1: [0.5, 1.0, 2.0]\n"
                                   "  trajectory.speed: [0.5, 1.0]\n"
                                   "monte_carlo:\n"
                                   "  samples: 2\n"
                                   "  parameters:\n"
                                   "    initial_pose.1: {distribution: uniform, min: -0.6, "
                                   "max: -0.4}\n"
                                   "    controller.gains.c: {distribution: normal, mean: 1.0, "
                                   "stddev: 0.2, min: 0.1}\n");
  }
  fs::path dir_;
};

TEST_F(Sweep, ShardsMergeIntoTheUnshardedTableByteForByte) {
  const fs::path sweep = small_sweep();
  const Result whole =
      wmrsim("sweep " + sweep.string() + " --jobs 1 --out " + (dir_ / "whole").string());
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  const std::string expected = slurp(dir_ / "whole/results.csv");
  ASSERT_EQ(lines(expected).size(), 13u);

  // One folder per shard, with different --jobs, merged elsewhere.
  for (int shard = 0; shard < 3; ++shard) {
    const Result r = wmrsim("sweep " + sweep.string() + " --shard " + std::to_string(shard) +
                            "/3 --jobs " + std::to_string(1 + shard % 2) + " --out " +
                            (dir_ / ("shard" + std::to_string(shard))).string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(fs::is_regular_file(dir_ / ("shard" + std::to_string(shard)) /
                                    ("results-shard-" + std::to_string(shard) + "-of-3.csv")));
  }
  const Result merged =
      wmrsim("merge " + (dir_ / "shard0").string() + " " + (dir_ / "shard1").string() + " " +
             (dir_ / "shard2").string() + " --out " + (dir_ / "merged").string());
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_EQ(slurp(dir_ / "merged/results.csv"), expected);

  // Slurm array tasks sharing one folder, the shard taken from the environment.
  for (int task = 1; task <= 2; ++task) {
    const Result r = wmrsim("sweep " + sweep.string() + " --out " + (dir_ / "shared").string(),
                            "SLURM_ARRAY_TASK_ID=" + std::to_string(task) +
                                " SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_COUNT=2");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  ASSERT_EQ(wmrsim("merge " + (dir_ / "shared").string()).exit_code, 0);
  EXPECT_EQ(slurp(dir_ / "shared/results.csv"), expected);

  // A Kubernetes Indexed Job's pods.
  for (int pod = 0; pod < 2; ++pod) {
    const Result r =
        wmrsim("sweep " + sweep.string() + " --out " + (dir_ / "k8s").string(),
               "JOB_COMPLETION_INDEX=" + std::to_string(pod) + " WMRSIM_SHARD_COUNT=2");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  ASSERT_EQ(wmrsim("merge " + (dir_ / "k8s").string()).exit_code, 0);
  EXPECT_EQ(slurp(dir_ / "k8s/results.csv"), expected);
}

TEST_F(Sweep, SeedsAndDrawsDoNotDependOnJobsOrSharding) {
  const fs::path sweep = small_sweep();
  ASSERT_EQ(
      wmrsim("sweep " + sweep.string() + " --jobs 2 --out " + (dir_ / "j2").string()).exit_code, 0);
  ASSERT_EQ(
      wmrsim("sweep " + sweep.string() + " --jobs 1 --out " + (dir_ / "j1").string()).exit_code, 0);
  const std::string table = slurp(dir_ / "j1/results.csv");
  EXPECT_EQ(slurp(dir_ / "j2/results.csv"), table);
  // Each row's seed is run_seed(42, index), whatever ran it; all are distinct.
  std::set<std::string> seeds;
  const std::vector<std::string> rows = lines(table);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    std::istringstream fields(rows[i]);
    std::string index, seed;
    std::getline(fields, index, ',');
    std::getline(fields, seed, ',');
    EXPECT_EQ(index, std::to_string(i - 1));
    EXPECT_EQ(seed, std::to_string(wmr::run_seed(42, i - 1)));
    seeds.insert(seed);
  }
  EXPECT_EQ(seeds.size(), rows.size() - 1);
  // A shard's rows are the unsharded rows with the same indices.
  ASSERT_EQ(
      wmrsim("sweep " + sweep.string() + " --shard 1/4 --out " + (dir_ / "s").string()).exit_code,
      0);
  const std::vector<std::string> shard_rows = lines(slurp(dir_ / "s/results-shard-1-of-4.csv"));
  ASSERT_EQ(shard_rows.size(), 4u);
  EXPECT_EQ(shard_rows[0], rows[0]);
  for (std::size_t k = 1; k < shard_rows.size(); ++k) {
    EXPECT_EQ(shard_rows[k], rows[1 + 1 + 4 * (k - 1)]);
  }
}

TEST_F(Sweep, KilledSweepResumesWithoutLostOrDuplicatedRows) {
  // 12 runs of 20 s: long enough to kill midway.
  const fs::path sweep = small_sweep(20.0);
  const fs::path out = dir_ / "killed";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string log = (dir_ / "killed.log").string();
    std::freopen(log.c_str(), "w", stderr);
    std::freopen(log.c_str(), "a", stdout);
    ::execl(WMRSIM_BINARY, WMRSIM_BINARY, "sweep", sweep.c_str(), "--jobs", "2", "--out",
            out.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const auto finished_rows = [&] {
    std::size_t n = 0;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(out / "runs", ec)) {
      if (e.path().extension() == ".csv" && e.path().filename().string()[0] != '.') ++n;
    }
    return n;
  };
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (finished_rows() < 3 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  const std::size_t rows_at_kill = finished_rows();
  ASSERT_GE(rows_at_kill, 3u);
  ASSERT_LT(rows_at_kill, 12u) << "the sweep finished before it could be killed";
  EXPECT_FALSE(fs::exists(out / "results.csv"));
  // Workers die with their parent: no row appears after the kill.
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_LE(finished_rows(), rows_at_kill + 0);

  const Result resumed = wmrsim("sweep " + sweep.string() + " --jobs 2 --out " + out.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("already done, resuming"), std::string::npos) << resumed.err;
  const Result fresh =
      wmrsim("sweep " + sweep.string() + " --jobs 2 --out " + (dir_ / "fresh").string());
  ASSERT_EQ(fresh.exit_code, 0) << fresh.err;
  const std::string table = slurp(out / "results.csv");
  EXPECT_EQ(table, slurp(dir_ / "fresh/results.csv"));
  std::vector<std::string> rows = lines(table);
  ASSERT_EQ(rows.size(), 13u);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].substr(0, rows[i].find(',')), std::to_string(i - 1));
  }
}

TEST_F(Sweep, MergeRefusesMissingRunsAndForeignFolders) {
  const fs::path sweep = small_sweep();
  ASSERT_EQ(
      wmrsim("sweep " + sweep.string() + " --shard 0/2 --out " + (dir_ / "a").string()).exit_code,
      0);
  const Result missing = wmrsim("merge " + (dir_ / "a").string());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("6 of 12 runs have no row"), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(dir_ / "a/results.csv"));

  write("other.yaml",
        "name: other\nbase: base.yaml\nset: {duration: 1.0}\n"
        "grid: {controller.gains.h1: [1.0]}\n");
  ASSERT_EQ(wmrsim("sweep " + (dir_ / "other.yaml").string() + " --out " + (dir_ / "b").string())
                .exit_code,
            0);
  const Result foreign = wmrsim("merge " + (dir_ / "a").string() + " " + (dir_ / "b").string());
  EXPECT_EQ(foreign.exit_code, 2);
  EXPECT_NE(foreign.err.find("holds another sweep"), std::string::npos) << foreign.err;
  // A sweep refuses a folder that holds another sweep's rows.
  const Result reuse =
      wmrsim("sweep " + (dir_ / "other.yaml").string() + " --out " + (dir_ / "a").string());
  EXPECT_EQ(reuse.exit_code, 2);
  EXPECT_NE(reuse.err.find("holds the results of another sweep"), std::string::npos);
}

TEST_F(Sweep, AResumeAfterTheRobotChangedIsRefused) {
  // The robot (URDF and meshes) is part of the fingerprint: a resumed sweep once took
  // rows from two different robots into one table and exited 0.
  fs::copy(kSource / "robots/paper_wmr", dir_ / "robot", fs::copy_options::recursive);
  std::string base = slurp(dir_ / "base.yaml");
  const std::string robot = (kSource / "robots/paper_wmr/paper_wmr.urdf").string();
  base.replace(base.find(robot), robot.size(), (dir_ / "robot/paper_wmr.urdf").string());
  write("base.yaml", base);
  const fs::path sweep = small_sweep(1.0);
  const std::string command =
      "sweep " + sweep.string() + " --jobs 2 --out " + (dir_ / "out").string();
  ASSERT_EQ(wmrsim(command).exit_code, 0);
  fs::remove(dir_ / "out/results.csv");
  fs::remove(dir_ / "out/runs/000000.csv");
  {
    std::ofstream urdf(dir_ / "robot/paper_wmr.urdf", std::ios::app);
    urdf << "<!-- edited -->\n";
  }
  const Result urdf_changed = wmrsim(command);
  EXPECT_EQ(urdf_changed.exit_code, 2) << urdf_changed.err;
  EXPECT_NE(urdf_changed.err.find("holds the results of another sweep"), std::string::npos)
      << urdf_changed.err;
  EXPECT_FALSE(fs::exists(dir_ / "out/results.csv"));

  // A mesh edited (the URDF as it was) is refused the same way.
  std::string urdf = slurp(dir_ / "robot/paper_wmr.urdf");
  urdf.erase(urdf.find("<!-- edited -->\n"));
  write("robot/paper_wmr.urdf", urdf);
  ASSERT_EQ(wmrsim(command).exit_code, 0);  // the original robot resumes
  fs::remove(dir_ / "out/runs/000000.csv");
  for (const auto& entry : fs::directory_iterator(dir_ / "robot/meshes")) {
    std::ofstream(entry.path(), std::ios::app) << "# edited\n";
  }
  const Result mesh_changed = wmrsim(command);
  EXPECT_EQ(mesh_changed.exit_code, 2) << mesh_changed.err;
}

TEST_F(Sweep, ADivergedRunExitsThreeNotFour) {
  // 4 is for runs that errored or crashed; a reference 1e300 m away overflows the
  // metrics, which is a divergence (never ok, never null beside "ok").
  write("diverge.yaml",
        "name: diverge\nbase: base.yaml\nset: {duration: 1.0, mode: kinematic}\n"
        "grid: {initial_pose.0: [0.0, 1.0e300]}\n");
  const Result r =
      wmrsim("sweep " + (dir_ / "diverge.yaml").string() + " --out " + (dir_ / "d").string());
  EXPECT_EQ(r.exit_code, 3) << r.err;
  const std::vector<std::string> rows = lines(slurp(dir_ / "d/results.csv"));
  ASSERT_EQ(rows.size(), 3u);
  // 1 s of the paper circle misses the base's thresholds: a result, not a failure.
  EXPECT_TRUE(rows[1].ends_with(",threshold_missed")) << rows[1];
  EXPECT_TRUE(rows[2].ends_with(",diverged")) << rows[2];
}

TEST_F(Sweep, ASweptStringWithALineBreakFinishes) {
  // Its row is one RFC 4180 record over two lines; it was never taken as finished.
  const fs::path robot_dir = dir_ / "paper\nwmr";
  fs::copy(kSource / "robots/paper_wmr", robot_dir, fs::copy_options::recursive);
  write("newline.yaml",
        "name: newline\nbase: base.yaml\nset: {duration: 1.0, mode: kinematic}\n"
        "grid: {robot: [\"" +
            dir_.string() + "/paper\\nwmr/paper_wmr.urdf\"]}\n");
  const std::string command =
      "sweep " + (dir_ / "newline.yaml").string() + " --out " + (dir_ / "n").string();
  const Result r = wmrsim(command);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string table = slurp(dir_ / "n/results.csv");
  EXPECT_NE(table.find(",\"" + robot_dir.string() + "/paper_wmr.urdf\","), std::string::npos)
      << table;
  // And a rerun takes the row as finished.
  EXPECT_EQ(wmrsim(command).exit_code, 0);
}

// --set puts a value over the base's before the sweep's own set: and grid; --quiet
// prints nothing but errors (it still printed progress lines).
TEST_F(Sweep, SetChangesTheBaseAndQuietPrintsNothing) {
  const std::string one =
      write(
          "one.yaml",
          "name: one\nbase: base.yaml\nset: {mode: kinematic}\ngrid:\n  trajectory.speed: [1.0]\n")
          .string();
  const Result r = wmrsim("sweep " + one + " --out " + (dir_ / "sw").string() +
                          " --quiet --keep-logs --set duration=0.5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const std::string summary = slurp(dir_ / "sw/runs/000000/summary.json");
  EXPECT_NE(summary.find("\"simulated_time_s\": 0.5"), std::string::npos) << summary;
  const Result bad =
      wmrsim("sweep " + one + " --out " + (dir_ / "sw2").string() + " --set duration=abc");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.err, "wmrsim: error: " + (dir_ / "base.yaml").string() +
                         ": --set duration: expected a number (got abc)\n");
  // A resume with another --set would mix two sweeps' rows.
  const Result other =
      wmrsim("sweep " + one + " --out " + (dir_ / "sw").string() + " --set duration=0.4");
  EXPECT_EQ(other.exit_code, 2) << other.err;
}

TEST_F(Sweep, AJobCountOutOfRangeSaysTheRange) {
  const Result r = wmrsim("sweep " + small_sweep().string() + " --jobs 0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--jobs: Value 0 not in range 1 to 4096"), std::string::npos) << r.err;
  EXPECT_LT(r.err.size(), 200u) << r.err;
}

TEST_F(Sweep, BadSweepFilesExitTwoWithFileLineAndColumn) {
  struct Case {
    std::string text;
    std::string message;  // regex of the whole stderr after the file name
  };
  const std::vector<Case> cases = {
      {"name: b\nbase: base.yaml\ngrid:\n  physics.ground_friction: [0.5, -1]\n",
       R"(:4:34: grid\.physics\.ground_friction\[1\]: must be >= 0 \(got -1\))"},
      {"name: b\nbase: base.yaml\ngrid:\n  physics.ground_frction: [0.5]\n",
       // Checked against the declared schema before any run is expanded.
       R"(:4:3: grid\.physics\.ground_frction: unknown key, expected one of collision, dt, )"
       R"(friction_patches, ground_friction, link_friction \(got ground_frction\))"},
      {"name: b\nbase: base.yaml\ngird: {duration: [1.0]}\n",
       R"(:3:1: gird: unknown key, expected one of .* \(got gird\))"},
      {"name: b\nbase: base.yaml\ngrid: {duration: 1.0}\n",
       R"(:3:18: grid\.duration: expected a non-empty list of values \(got 1\.0\))"},
      {"name: b\nbase: base.yaml\nmonte_carlo:\n  samples: 0\n  parameters: {}\n",
       R"(:4:12: monte_carlo\.samples: must be >= 1 \(got 0\))"},
      {"name: b\nbase: base.yaml\nmonte_carlo:\n  samples: 2\n  parameters:\n"
       "    duration: {distribution: gamma}\n",
       R"(:6:30: monte_carlo\.parameters\.duration\.distribution: expected one of uniform, )"
       R"(normal \(got gamma\))"},
      {"name: b\nbase: base.yaml\nmonte_carlo:\n  samples: 2\n  parameters:\n"
       "    duration: {distribution: uniform, min: 1, max: 1}\n",
       R"(:6:52: monte_carlo\.parameters\.duration\.max: must be > min \(got 1\))"},
      {"name: b\nbase: base.yaml\ngrid: {seed: [1, 2]}\n",
       R"(:3:8: grid\.seed: the sweep sets each run's seed; .* \(got seed\))"},
      {"name: b\nbase: missing.yaml\ngrid: {duration: [1.0]}\n",
       R"(:2:7: base: no such scenario file: .*missing\.yaml \(got missing\.yaml\))"},
      {"name: b\nbase: base.yaml\ngrid:\n  zip: {trajectory.speed: [0.5, 1.0], "
       "trajectory.angular_speed: [0.5]}\n",
       R"(:4:65: grid\.zip\.trajectory\.angular_speed: zipped lists must have equal lengths.*)"},
      {"name: b\nbase: base.yaml\ngrid: {trajectory.speed: [1.0, 3.0]}\n",
       R"(:2:7: base: run 1 \(trajectory\.speed=3\.0\): trajectory: the reference exceeds .*)"},
  };
  for (const Case& c : cases) {
    const fs::path file = write("bad.yaml", c.text);
    const Result r = wmrsim("sweep " + file.string() + " --out " + (dir_ / "out").string());
    EXPECT_EQ(r.exit_code, 2) << c.text;
    EXPECT_TRUE(
        std::regex_match(r.err, std::regex("wmrsim: error: " + file.string() + c.message + "\n")))
        << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "out")) << c.text;
  }
}

TEST(ShardSelection, OptionThenSlurmThenKubernetesThenWhole) {
  const auto env = [](std::map<std::string, std::string> vars) {
    return [vars = std::move(vars)](const char* name) -> const char* {
      const auto found = vars.find(name);
      return found == vars.end() ? nullptr : found->second.c_str();
    };
  };
  using wmr::select_shard;
  EXPECT_EQ(select_shard("", std::nullopt, env({})).count, 1u);
  const wmr::Shard option = select_shard("2/5", std::nullopt, env({{"SLURM_ARRAY_TASK_ID", "0"}}));
  EXPECT_EQ(option.index, 2u);
  EXPECT_EQ(option.count, 5u);
  const wmr::Shard slurm = select_shard("", std::nullopt,
                                        env({{"SLURM_ARRAY_TASK_ID", "4"},
                                             {"SLURM_ARRAY_TASK_MIN", "3"},
                                             {"SLURM_ARRAY_TASK_COUNT", "2"}}));
  EXPECT_EQ(slurm.index, 1u);
  EXPECT_EQ(slurm.count, 2u);
  const wmr::Shard k8s = select_shard("", 3, env({{"JOB_COMPLETION_INDEX", "2"}}));
  EXPECT_EQ(k8s.index, 2u);
  EXPECT_EQ(k8s.count, 3u);
  EXPECT_THROW(select_shard("3/3", std::nullopt, env({})), wmr::InputError);
  EXPECT_THROW(select_shard("1-3", std::nullopt, env({})), wmr::InputError);
  EXPECT_THROW(select_shard("", std::nullopt, env({{"JOB_COMPLETION_INDEX", "0"}})),
               wmr::InputError);
  EXPECT_THROW(select_shard("", std::nullopt, env({{"SLURM_ARRAY_TASK_ID", "0"}})),
               wmr::InputError);
}

}  // namespace
