// Tests log.csv on a real (kinematic) run: the header is log_header(), every
// row has as many fields as the header, each a number; kPhysics writes a row per
// physics step and kControl one per control period, both ending with the final record.
#include "sim/outputs/log_writer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "sim/execution/run_execution.h"
#include "sim/outputs/log_columns.h"
#include "sim/scenario/scenario_loader.h"

namespace wmr {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> lines_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma - start));
    if (comma == std::string::npos) return fields;
    start = comma + 1;
  }
}

double number(const std::string& field) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
  EXPECT_TRUE(error == std::errc() && end == field.data() + field.size()) << "'" << field << "'";
  return value;
}

// Both logs of one run of the paper's kinematic line, shortened to 2 s: physics
// dt = 1 ms and a 100 ms control period, so 2000 physics steps and 20 control ticks.
class LogWriterRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder_ = fs::path(::testing::TempDir()) / ("log_writer_test_" + std::to_string(getpid()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
    Scenario scenario =
        load_scenario(fs::path(WMRSIM_SOURCE_DIR) / "scenarios/paper_line_kinematic.yaml");
    scenario.duration = 2.0;
    LogWriter physics(folder_ / "physics.csv", LogRate::kPhysics);
    LogWriter control(folder_ / "control.csv", LogRate::kControl);
    RunObserver* const observers[] = {&physics, &control};
    const RunResult result = make_simulation(scenario)->run(observers);
    ASSERT_EQ(result.status, RunStatus::kOk);
    ASSERT_EQ(result.steps, 2000);
    physics.commit();
    control.commit();
    physics_lines_ = lines_of(folder_ / "physics.csv");
    control_lines_ = lines_of(folder_ / "control.csv");
  }
  static void TearDownTestSuite() { fs::remove_all(folder_); }

  static inline fs::path folder_;
  static inline std::vector<std::string> physics_lines_;
  static inline std::vector<std::string> control_lines_;
};

TEST_F(LogWriterRun, HeaderIsTheDeclaredOne) {
  ASSERT_FALSE(physics_lines_.empty());
  ASSERT_FALSE(control_lines_.empty());
  EXPECT_EQ(physics_lines_[0], log_header());
  EXPECT_EQ(control_lines_[0], log_header());
  // 52 columns, starting with time and the pose and ending with the attitude and the
  // disturbance wrench.
  const std::vector<std::string> columns = fields_of(log_header());
  EXPECT_EQ(columns.size(), 52u);
  EXPECT_EQ(columns.front(), "t");
  EXPECT_EQ(columns[42], "tilt");
  EXPECT_EQ(columns[43], "z");
  EXPECT_EQ(columns.back(), "disturbance_tz");
}

TEST_F(LogWriterRun, EveryRowHasAFieldPerColumn) {
  const std::size_t columns = fields_of(log_header()).size();
  for (const auto* lines : {&physics_lines_, &control_lines_}) {
    ASSERT_GT(lines->size(), 1u);
    for (std::size_t i = 1; i < lines->size(); ++i) {
      const std::vector<std::string> fields = fields_of((*lines)[i]);
      ASSERT_EQ(fields.size(), columns) << "row " << i << ": " << (*lines)[i];
      for (const std::string& field : fields) {
        ASSERT_TRUE(std::isfinite(number(field))) << "row " << i << ": " << (*lines)[i];
      }
    }
  }
}

TEST_F(LogWriterRun, PhysicsRateWritesEveryStepAndTheFinalRecord) {
  // Steps 0..1999 at t = k ms, then the final record at t = 2 s: 2001 rows.
  ASSERT_EQ(physics_lines_.size(), 1u + 2001u);
  for (std::size_t k = 0; k <= 2000; ++k) {
    // t = k * 0.001 computed as the loop does, so written exactly the same.
    EXPECT_EQ(number(fields_of(physics_lines_[k + 1])[0]), static_cast<double>(k) * 0.001) << k;
  }
}

TEST_F(LogWriterRun, ControlRateWritesTicksAndTheFinalRecord) {
  // Ticks at steps 0, 100, ..., 1900 (20 rows) and the final record at 2 s: 21 rows,
  // each identical to the physics log's row of the same step.
  ASSERT_EQ(control_lines_.size(), 1u + 21u);
  ASSERT_EQ(physics_lines_.size(), 1u + 2001u);
  for (std::size_t i = 0; i < 21; ++i) {
    const std::size_t step = 100 * i;
    EXPECT_EQ(control_lines_[i + 1], physics_lines_[step + 1]) << "step " << step;
  }
  EXPECT_EQ(number(fields_of(control_lines_.back())[0]), 2.0);
}

}  // namespace
}  // namespace wmr
