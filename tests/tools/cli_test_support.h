// Helpers for tests that drive the wmrsim binary: a fresh folder per test, running
// the command with its exit code and output, scenarios with absolute robot paths.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace wmr::testing {

namespace fs = std::filesystem;

inline const fs::path kSource = WMRSIM_SOURCE_DIR;

struct CommandResult {
  int exit_code{-1};
  std::string out;
  std::string err;
};

inline std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The lines of `text`, without their newlines.
inline std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string line; std::getline(s, line);) out.push_back(line);
  return out;
}

/// Width and height of a PNG from its IHDR chunk; (0, 0) when it is not a PNG.
inline std::pair<std::uint32_t, std::uint32_t> png_size(const fs::path& path) {
  const std::string bytes = slurp(path);
  if (bytes.size() < 24 || bytes.compare(1, 3, "PNG") != 0 || bytes.compare(12, 4, "IHDR") != 0) {
    return {0, 0};
  }
  const auto be32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  return {be32(16), be32(20)};
}

/// Every shared object the dynamic loader opened in a run traced by LD_DEBUG=files with
/// LD_DEBUG_OUTPUT under `folder`: the files it names ld.*.
inline std::set<std::string> loaded_objects(const fs::path& folder) {
  static const std::regex kOpened(R"(file=(\S+) \[0\];\s+(needed by|dynamically loaded by))");
  std::set<std::string> objects;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.path().filename().string().rfind("ld.", 0) != 0) continue;
    std::ifstream log(entry.path());
    std::string line;
    std::smatch match;
    while (std::getline(log, line)) {
      if (std::regex_search(line, match, kOpened)) {
        objects.insert(fs::path(match[1].str()).filename().string());
      }
    }
  }
  return objects;
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // A fresh folder of its own (mkdtemp): a fixed name could be shared with another
    // checkout's run of the same test.
    std::string pattern =
        (fs::path(::testing::TempDir()) /
         (std::string(::testing::UnitTest::GetInstance()->current_test_suite()->name()) + "_" +
          ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_XXXXXX"))
            .string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  CommandResult wmrsim(const std::string& args) { return run_binary(WMRSIM_BINARY, args); }
  /// wmrsim with `environment` ("NAME=value ...") set for it alone.
  CommandResult wmrsim_with_env(const std::string& environment, const std::string& args) {
    return run_binary(WMRSIM_BINARY, args, environment);
  }
  /// `binary args` run in dir_, stdout and stderr captured.
  CommandResult run_binary(const fs::path& binary, const std::string& args,
                           const std::string& environment = "") {
    const std::string command = "cd " + dir_.string() + " && " + environment + " " +
                                binary.string() + " " + args + " > stdout 2> stderr";
    const int status = std::system(command.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir_ / "stdout"),
            slurp(dir_ / "stderr")};
  }
  /// A scenario of the paper robot written to dir_/name: its name (the file's stem), the
  /// robot, then `body` (the rest of the file, whole lines), then `expect` (YAML flow map
  /// text) as its thresholds when given.
  fs::path paper_scenario(const std::string& name, const std::string& body,
                          const std::string& expect = "") {
    std::ostringstream text;
    text << "name: " << fs::path(name).stem().string() << "\n"
         << "robot: " << (kSource / "robots/paper_wmr/paper_wmr.urdf").string() << "\n"
         << body;
    if (!expect.empty()) text << "expect: " << expect << "\n";
    const fs::path path = dir_ / name;
    fs::create_directories(path.parent_path());
    std::ofstream(path) << text.str();
    return path;
  }
  /// The paper's kinematic circle, `duration` seconds long, with `expect` (YAML flow
  /// map text) as its thresholds, written to dir_/name.
  fs::path circle_scenario(const std::string& name, double duration, const std::string& expect) {
    std::ostringstream body;
    body << "mode: kinematic\nduration: " << duration << "\nphysics: {dt: 0.001}\n"
         << "trajectory: {type: circle, speed: 1.0, angular_speed: 1.0}\n"
         << "initial_pose: [0.0, -0.5, 0.0]\n"
         << "controller:\n  type: improved_smc\n  period: 0.1\n"
         << "  gains: {c: 1.0, k: 1.0, eps1: 1.0, eps2: 1.0, h1: 1.0, h2: 1.0}\n";
    return paper_scenario(name, body.str(), expect);
  }
  fs::path dir_;
};

}  // namespace wmr::testing
