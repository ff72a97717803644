// Attacks on the wmrsim binary that the broken-input corpus and the fuzzers do not
// reach: special files as inputs and outputs, two writers of one folder, signals at
// seeded random moments, a full disk (a 1 MiB tmpfs in a private mount namespace where
// the machine allows one, else RLIMIT_FSIZE), and tampered sweep shards. After each,
// every file under a final name must be whole and the exit code the documented one.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path kSource = WMRSIM_SOURCE_DIR;
const std::string kBinary = WMRSIM_BINARY;

struct Result {
  int exit_code{-1};  // -1: ended by a signal
  std::string out;
  std::string err;
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

class Robustness : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::path(::testing::TempDir()) / "robustness_XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }

  /// Runs `wmrsim ARGS` in dir_ under `timeout 60` (a hang is exit 124, a failure).
  Result wmrsim(const std::string& args, const std::string& prefix = "") {
    const std::string command = "cd " + dir_.string() + " && " + prefix + " timeout 60 " + kBinary +
                                " " + args + " > stdout 2> stderr";
    const int status = std::system(command.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir_ / "stdout"),
            slurp(dir_ / "stderr")};
  }

  /// The paper circle, `mode`, `duration` s, logged at `rate`, written to dir_/name.
  fs::path scenario(const std::string& name, const std::string& mode, double duration,
                    const std::string& rate = "control") {
    std::ostringstream text;
    text << "name: " << fs::path(name).stem().string() << "\n"
         << "robot: " << (kSource / "robots/paper_wmr/paper_wmr.urdf").string() << "\n"
         << "mode: " << mode << "\nduration: " << duration << "\nphysics: {dt: 0.001}\n"
         << "trajectory: {type: circle, speed: 1.0, angular_speed: 1.0}\n"
         << "initial_pose: [0.0, -0.5, 0.0]\nlog: {rate: " << rate << "}\n"
         << "controller:\n  type: improved_smc\n  period: 0.1\n"
         << "  gains: {c: 1.0, k: 1.0, eps1: 1.0, eps2: 1.0, h1: 1.0, h2: 1.0}\n";
    std::ofstream(dir_ / name) << text.str();
    return dir_ / name;
  }

  /// Every file under a final name in `out` is whole: log.csv a header and rows of its
  /// column count with t rising, summary.json a closed object, no temporaries left.
  void expect_whole_outputs(const fs::path& out) {
    std::error_code ec;
    for (const auto& entry : fs::recursive_directory_iterator(out, ec)) {
      const std::string name = entry.path().filename().string();
      EXPECT_FALSE(name.ends_with(".tmp")) << "a temporary was left: " << entry.path();
    }
    if (fs::exists(out / "log.csv")) {
      const std::string text = slurp(out / "log.csv");
      ASSERT_FALSE(text.empty());
      EXPECT_EQ(text.back(), '\n') << "log.csv ends mid-row";
      const std::vector<std::string> rows = lines_of(text);
      const auto columns = std::count(rows[0].begin(), rows[0].end(), ',');
      double last_t = -1.0;
      for (std::size_t i = 1; i < rows.size(); ++i) {
        ASSERT_EQ(std::count(rows[i].begin(), rows[i].end(), ','), columns) << "row " << i;
        const double t = std::stod(rows[i].substr(0, rows[i].find(',')));
        ASSERT_GE(t, last_t) << "t goes back at row " << i;
        last_t = t;
      }
    }
    if (fs::exists(out / "summary.json")) {
      const std::string summary = slurp(out / "summary.json");
      EXPECT_TRUE(summary.ends_with("}\n")) << summary;
    }
  }

  fs::path dir_;
};

TEST_F(Robustness, SpecialFilesAsInputsAreRefusedAtOnce) {
  ASSERT_EQ(mkfifo((dir_ / "fifo.yaml").c_str(), 0600), 0);
  fs::create_symlink(dir_ / "fifo.yaml", dir_ / "link.yaml");
  { std::ofstream sparse(dir_ / "sparse.yaml"); }
  fs::resize_file(dir_ / "sparse.yaml", std::uintmax_t{1} << 30);
  fs::create_directories(dir_ / "folder.yaml");
  for (const std::string& input :
       {(dir_ / "fifo.yaml").string(), (dir_ / "link.yaml").string(), std::string("/dev/zero"),
        (dir_ / "sparse.yaml").string(), (dir_ / "folder.yaml").string()}) {
    const Result r = wmrsim("run " + input + " --out out");
    EXPECT_EQ(r.exit_code, 2) << input << ": " << r.err;
    EXPECT_EQ(lines_of(r.err).size(), 1u) << r.err;
    EXPECT_EQ(r.err.rfind("wmrsim: error: " + input + ": ", 0), 0u) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "out"));
  }
  // A robot that is a FIFO, and a sweep whose base is one.
  ASSERT_EQ(mkfifo((dir_ / "robot.urdf").c_str(), 0600), 0);
  std::string text = slurp(scenario("fifo_robot.yaml", "kinematic", 1.0));
  const std::string robot = (kSource / "robots/paper_wmr/paper_wmr.urdf").string();
  text.replace(text.find(robot), robot.size(), (dir_ / "robot.urdf").string());
  std::ofstream(dir_ / "fifo_robot.yaml") << text;
  const Result r = wmrsim("run fifo_robot.yaml --out out");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(lines_of(r.err).size(), 1u) << r.err;
  EXPECT_NE(r.err.find("not a regular file: " + (dir_ / "robot.urdf").string()), std::string::npos)
      << r.err;
  std::ofstream(dir_ / "sweep.yaml") << "name: s\nbase: fifo.yaml\ngrid: {duration: [1.0]}\n";
  EXPECT_EQ(wmrsim("sweep sweep.yaml --out sweep_out").exit_code, 2);
}

TEST_F(Robustness, SpecialFilesAsOutputsAreWrittenThroughNotReplaced) {
  const fs::path s = scenario("short.yaml", "kinematic", 1.0);
  fs::create_symlink("/dev/null", dir_ / "junit.xml");
  const Result null_junit = wmrsim("check " + s.string() + " --out out --junit junit.xml");
  EXPECT_EQ(null_junit.exit_code, 0) << null_junit.err;
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir_ / "junit.xml")));
  struct stat st {};
  ASSERT_EQ(stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  const Result stdout_junit = wmrsim("check " + s.string() + " --out out --junit /dev/stdout");
  EXPECT_EQ(stdout_junit.exit_code, 0) << stdout_junit.err;
  EXPECT_NE(stdout_junit.out.find("<testsuites"), std::string::npos) << stdout_junit.out;
}

TEST_F(Robustness, TwoWritersOfOneFolder) {
  // Started together into one --out: one runs, the other is refused (exit 5) naming the
  // folder; the log is one run's, whole.
  const fs::path s = scenario("long.yaml", "physics", 10.0, "physics");
  for (const std::string& command : {std::string("run ") + s.string() + " --quiet --out shared",
                                     std::string("check ") + s.string() + " --out shared"}) {
    const std::string launch = "cd " + dir_.string() + " && { (timeout 60 " + kBinary + " " +
                               command + " > a.out 2> a.err; echo $? > a.code) & (timeout 60 " +
                               kBinary + " " + command +
                               " > b.out 2> b.err; echo $? > b.code) & wait; }";
    ASSERT_EQ(std::system(launch.c_str()), 0);
    const std::string codes = slurp(dir_ / "a.code") + slurp(dir_ / "b.code");
    const bool one_each = codes == "0\n5\n" || codes == "5\n0\n";
    EXPECT_TRUE(one_each) << command << ": exit codes " << codes << slurp(dir_ / "a.err")
                          << slurp(dir_ / "b.err");
    const std::string errors = slurp(dir_ / "a.err") + slurp(dir_ / "b.err");
    EXPECT_NE(errors.find("another wmrsim is writing into this folder"), std::string::npos)
        << errors;
    expect_whole_outputs(dir_ / "shared");
    expect_whole_outputs(dir_ / "shared" / "long");
  }
}

TEST_F(Robustness, SignalsAtRandomMomentsLeaveOnlyWholeFiles) {
  const fs::path s = scenario("long.yaml", "physics", 30.0, "physics");
  std::mt19937 random(20261214);  // seeded: a failure can be replayed
  std::uniform_int_distribution<int> delay_ms(0, 1500);
  for (int trial = 0; trial < 6; ++trial) {
    const int signal = trial % 2 == 0 ? SIGTERM : SIGKILL;
    const int delay = delay_ms(random);
    const fs::path out = dir_ / ("out" + std::to_string(trial));
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      execl(kBinary.c_str(), kBinary.c_str(), "run", s.c_str(), "--quiet", "--out", out.c_str(),
            static_cast<char*>(nullptr));
      _exit(127);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(delay));
    kill(child, signal);
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    SCOPED_TRACE("signal " + std::to_string(signal) + " after " + std::to_string(delay) + " ms");
    if (WIFEXITED(status)) {
      // Finished first (0), or stopped with the log so far (130).
      const int code = WEXITSTATUS(status);
      EXPECT_TRUE(code == 0 || code == 130) << code;
    } else {
      EXPECT_EQ(WTERMSIG(status), signal);
    }
    if (fs::exists(out)) expect_whole_outputs(out);
  }
}

TEST_F(Robustness, AFullDiskIsAnOutputFailureThatLeavesNoMixedSet) {
  // A first run completes; the rerun into the same folder meets a full disk: exit 5,
  // one line naming the file, and neither the new log nor the old set under final names.
  const fs::path s = scenario("long.yaml", "physics", 20.0, "physics");
  const fs::path out = dir_ / "disk";
  fs::create_directories(out);
  const bool tmpfs = std::system(("unshare -m sh -c 'mount -t tmpfs -o size=1m tmpfs " +
                                  out.string() + "' 2>/dev/null")
                                     .c_str()) == 0;
  // In a private mount namespace the tmpfs lives for the one command; without one,
  // RLIMIT_FSIZE (with SIGXFSZ ignored, writes past it fail with EFBIG) stands in.
  const std::string full_disk =
      tmpfs ? "unshare -m sh -c 'mount -t tmpfs -o size=1m tmpfs " + out.string() + " && "
            : "sh -c 'ulimit -f 1024; trap \"\" XFSZ; ";
  const std::string command = "cd " + dir_.string() + " && " + full_disk + "cp -r old/. " +
                              out.string() + "/ && " + kBinary + " run " + s.string() +
                              " --quiet --out " + out.string() + " 2> err; echo $? > code; ls -a " +
                              out.string() + " > listing'";
  fs::create_directories(dir_ / "old");
  std::ofstream(dir_ / "old/log.csv") << "t,x\n0,0\n";
  std::ofstream(dir_ / "old/summary.json") << "{}\n";
  std::ofstream(dir_ / "old/report.md") << "# old\n";
  ASSERT_EQ(std::system(command.c_str()), 0);
  EXPECT_EQ(slurp(dir_ / "code"), "5\n") << slurp(dir_ / "err");
  const std::string err = slurp(dir_ / "err");
  EXPECT_EQ(lines_of(err).size(), 1u) << err;
  // Refused before the run when the estimate does not fit, else at the write that failed.
  EXPECT_TRUE(err.find(": not enough free space for log.csv (about ") != std::string::npos ||
              err.find("log.csv: write failed (") != std::string::npos)
      << err;
  const std::string listing = slurp(dir_ / "listing");
  for (const char* stale : {"log.csv", "summary.json", "report.md"}) {
    EXPECT_EQ(listing.find(std::string(stale) + "\n"), std::string::npos)
        << stale << " left beside the failed run: " << listing;
  }
}

TEST_F(Robustness, TamperedShardsAreRefusedByMerge) {
  std::string base = slurp(kSource / "scenarios/paper_circle.yaml");
  const std::string robot_key = "robot: ../robots/paper_wmr/paper_wmr.urdf";
  base.replace(base.find(robot_key), robot_key.size(),
               "robot: " + (kSource / "robots/paper_wmr/paper_wmr.urdf").string());
  std::ofstream(dir_ / "base.yaml") << base;
  std::ofstream(dir_ / "s.yaml") << "name: tamper\nbase: base.yaml\nset: {duration: 1.0, mode: "
                                    "kinematic}\ngrid: {controller.gains.h1: [0.5, 1.0, 2.0, "
                                    "4.0]}\n";
  ASSERT_EQ(wmrsim("sweep s.yaml --shard 0/2 --out a").exit_code, 0);
  ASSERT_EQ(wmrsim("sweep s.yaml --shard 1/2 --out b").exit_code, 0);
  ASSERT_EQ(wmrsim("merge a b --out m").exit_code, 0);
  const fs::path row = dir_ / "b/runs/000001.csv";
  const std::string original = slurp(row);
  const std::string first_line = original.substr(0, original.find('\n') + 1);
  const std::string seal = original.substr(first_line.size());
  std::string edited = first_line;
  edited[edited.find(',', edited.find(',') + 1) + 1] ^= 1;  // one digit of a value
  const std::string cut = first_line.substr(0, first_line.rfind(',', first_line.size() - 2)) + "\n";
  std::string status = first_line;
  status.replace(status.rfind(','), std::string::npos, ",great\n");
  for (const std::string& tampered :
       {edited + seal, cut + seal, status + seal, first_line, std::string("")}) {
    std::ofstream(row, std::ios::binary) << tampered;
    const Result r = wmrsim("merge a b --out m2");
    EXPECT_EQ(r.exit_code, 2) << tampered << r.err;
    EXPECT_NE(r.err.find("b/runs/000001.csv: "), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "m2/results.csv"));
  }
  // A merge into another sweep's folder is refused, not written over.
  std::ofstream(row, std::ios::binary) << original;
  std::ofstream(dir_ / "t.yaml") << "name: other\nbase: base.yaml\nset: {duration: 1.0, mode: "
                                    "kinematic}\ngrid: {controller.gains.h1: [1.0]}\n";
  ASSERT_EQ(wmrsim("sweep t.yaml --out other").exit_code, 0);
  const std::string other_table = slurp(dir_ / "other/results.csv");
  const Result into_other = wmrsim("merge a b --out other");
  EXPECT_EQ(into_other.exit_code, 2) << into_other.err;
  EXPECT_EQ(slurp(dir_ / "other/results.csv"), other_table);
}

}  // namespace
