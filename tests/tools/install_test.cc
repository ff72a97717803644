// Tests `cmake --install`: the installed wmrsim runs from its prefix alone, finding its
// plot script in PREFIX/share/wmrsim/plots rather than in the source tree.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/tools/cli_test_support.h"
#include "tools/cli/plot_script.h"

namespace wmr {
namespace {

namespace fs = std::filesystem;
using wmr::testing::CliTest;

class Install : public CliTest {
 protected:
  // The runtime component (bin/, lib/wmrsim/, share/wmrsim/) into dir_/prefix.
  fs::path install() {
    const fs::path prefix = dir_ / "prefix";
    const std::string command =
        std::string(WMRSIM_CMAKE_COMMAND) + " --install " + WMRSIM_BUILD_DIR + " --prefix " +
        prefix.string() + " --component runtime > " + (dir_ / "install.log").string() + " 2>&1";
    EXPECT_EQ(std::system(command.c_str()), 0) << wmr::testing::slurp(dir_ / "install.log");
    return prefix;
  }
};

TEST_F(Install, InstalledWmrsimDrawsPlotsWithTheInstalledScript) {
  const fs::path prefix = install();
  const fs::path script = prefix / "share/wmrsim/plots/plot_run.py";
  ASSERT_TRUE(fs::is_regular_file(script));
  // The sweep tools and the module they import travel with it.
  for (const char* file : {"plot_sweep.py", "robustness_table.py", "sweep_csv.py"}) {
    EXPECT_TRUE(fs::is_regular_file(prefix / "share/wmrsim/plots" / file)) << file;
  }

  circle_scenario("circle.yaml", 2.0, "");
  const auto r = run_binary(prefix / "bin/wmrsim", "run circle.yaml --out o --plots --quiet",
                            "env -u WMRSIM_PLOT_SCRIPT");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const std::string& name : run_plot_names()) {
    EXPECT_GT(fs::file_size(dir_ / "o/plots" / name), 10000u) << name << "\n" << r.err;
  }

  // Which copy ran: the installed one, replaced by a script that only says who it is
  // (the source tree's would have drawn the plots and exited 0).
  std::ofstream(script, std::ios::trunc)
      << "import sys\nprint('wmrsim: error: installed plot_run.py ran', file=sys.stderr)\n"
         "sys.exit(2)\n";
  const auto again = run_binary(prefix / "bin/wmrsim", "run circle.yaml --out o --plots --quiet",
                                "env -u WMRSIM_PLOT_SCRIPT");
  EXPECT_EQ(again.exit_code, 4) << again.err;  // plots failed after a run that passed
  EXPECT_EQ(again.err, "wmrsim: error: plots: installed plot_run.py ran\n");
}

}  // namespace
}  // namespace wmr
