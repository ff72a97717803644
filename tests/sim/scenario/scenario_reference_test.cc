// Tests that scenarios/REFERENCE.md is the reference the declared schema generates.
#include "sim/scenario/scenario_reference.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace wmr {
namespace {

TEST(ScenarioReference, CommittedCopyIsUpToDate) {
  const std::filesystem::path committed =
      std::filesystem::path(WMRSIM_SOURCE_DIR) / "scenarios/REFERENCE.md";
  std::ifstream in(committed, std::ios::binary);
  ASSERT_TRUE(in) << committed;
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_TRUE(text.str() == scenario_reference_markdown())
      << committed.string()
      << " is stale: regenerate it with `build/release/tools/wmrsim reference --out "
         "scenarios/REFERENCE.md`";
}

TEST(ScenarioReference, ListsEverySectionAndRegisteredVariant) {
  const std::string md = scenario_reference_markdown();
  for (const char* heading : {"## Top level",
                              "## `physics`",
                              "## `physics.friction_patches[]`",
                              "## `motors`",
                              "## `payload`",
                              "## `trajectory` for type `line`",
                              "## `trajectory` for type `circle`",
                              "## `trajectory` for type `figure_eight`",
                              "## `trajectory` for type `csv`",
                              "## `trajectory` for type `waypoints`",
                              "## `controller`",
                              "## `controller.gains` for type `improved_smc`",
                              "## `controller.gains` for type `classic_smc`",
                              "## `controller.gains` for type `kanayama`",
                              "## `controller.limits`",
                              "## `encoders`",
                              "## `log`",
                              "## `render`",
                              "## `metrics`",
                              "## `expect`",
                              "## `drive_joints`"}) {
    EXPECT_NE(md.find(std::string(heading) + "\n"), std::string::npos) << heading;
  }
  // A row carries the declared type, unit, default, bound and description.
  EXPECT_NE(md.find("| `dt` | number | s | required | > 0 |"), std::string::npos);
  EXPECT_NE(md.find("| `ppr` | integer | pulses/rev | 500 | [1, 16777216] |"), std::string::npos);
  // Keys that are not numbers: a file of samples and a list of points.
  EXPECT_NE(md.find("| `file` | file |  | required | a CSV file relative to the scenario file: "
                    "header t,x,y or t,x,y,theta, at least 4 rows, t strictly increasing |"),
            std::string::npos);
  EXPECT_NE(md.find("| `points` | list of [x, y] | m | required | at least 2 points, none equal "
                    "to the one before it |"),
            std::string::npos);
}

}  // namespace
}  // namespace wmr
