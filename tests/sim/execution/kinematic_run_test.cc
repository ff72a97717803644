// Tests whole kinematic runs through the loop: the paper's scenarios and the
// baselines converge, the improved law chatters less than sign() SMC, encoder
// odometry stays within its resolution, and reruns give identical logs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>

#include "sim/execution/run_execution.h"
#include "sim/outputs/log_columns.h"
#include "sim/outputs/log_writer.h"
#include "sim/scenario/scenario_loader.h"

namespace wmr {
namespace {

const std::filesystem::path kScenarios = std::filesystem::path(WMRSIM_SOURCE_DIR) / "scenarios";

Scenario kinematic(const std::string& file) {
  ScenarioLoadOptions options;
  options.mode_override = PlantMode::kKinematic;
  return load_scenario(kScenarios / file, options);
}

RunOutcome run(const Scenario& scenario) { return execute_run(scenario, {}); }

ParameterValues gains(std::initializer_list<std::pair<const char*, double>> entries) {
  ParameterValues values;
  for (const auto& [name, value] : entries) values.set(name, value);
  return values;
}

std::string read(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A law whose command turns infinite (or NaN) at its 3rd update.
class BlowingUpLaw final : public TrackingController {
 public:
  explicit BlowingUpLaw(double bad) : bad_(bad) {}
  ControllerOutput update(const ReferenceSample&, const Pose2&) override {
    ControllerOutput out;
    out.command = {++calls_ >= 3 ? bad_ : 0.5, 0.0};
    return out;
  }
  void reset() override { calls_ = 0; }
  std::string_view name() const override { return "blowing_up"; }

 private:
  double bad_;
  int calls_{0};
};

// A non-finite command is the law's error, whatever brought it (a plugin's overflow, a
// Python law's division by zero): clamped to the limits it would pass for saturation and
// the run could end ok. Update 3 runs at step 200 (t = 0.2 s; the 0.1 s period at 1 ms).
TEST(KinematicRun, ANonFiniteCommandIsAControllerError) {
  for (const double bad :
       {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}) {
    try {
      execute_run(kinematic("paper_circle.yaml"), {}, {}, nullptr,
                  std::make_unique<BlowingUpLaw>(bad));
      ADD_FAILURE() << "no ControllerError for " << bad;
    } catch (const ControllerError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("controller blowing_up failed at step 200 (t = 0.200000 s): update() "
                           "returned a command that is not finite (v = ",
                           0),
                0u)
          << what;
    }
  }
}

TEST(KinematicRun, PaperCircleConverges) {
  // Starting 0.5 m outside the unit circle, the improved SMC brings the error below
  // 1 cm by the end of the run (the paper's Fig. 6-7: the error converges to 0).
  const RunOutcome r = run(kinematic("paper_circle.yaml"));
  EXPECT_EQ(r.result.status, RunStatus::kOk);
  EXPECT_LT(r.metrics.final_position_error_m, 0.01);
  EXPECT_LT(r.metrics.final_heading_error_rad, 0.01);
  EXPECT_GT(r.metrics.max_position_error_m, 0.49);  // it did start 0.5 m off
}

TEST(KinematicRun, PaperLineConverges) {
  const RunOutcome r = run(kinematic("paper_line.yaml"));
  EXPECT_EQ(r.result.status, RunStatus::kOk);
  EXPECT_LT(r.metrics.final_position_error_m, 0.02);
  EXPECT_LT(r.metrics.final_heading_error_rad, 0.01);
}

TEST(KinematicRun, BaselinesConvergeOnTheCircle) {
  Scenario classic = kinematic("paper_circle.yaml");
  classic.controller.type = "classic_smc";
  classic.controller.gains = gains({{"eps1", 1.0},
                                    {"eps2", 1.0},
                                    {"h1", 1.0},
                                    {"h2", 1.0},
                                    {"boundary_layer", 0.1},
                                    {"lookahead", 0.0},
                                    {"denominator_min", 1e-3}});
  const RunOutcome c = run(classic);
  EXPECT_LT(c.metrics.final_position_error_m, 0.02);

  Scenario kanayama = kinematic("paper_circle.yaml");
  kanayama.controller.type = "kanayama";
  kanayama.controller.gains = gains({{"kx", 1.0}, {"ky", 4.0}, {"ktheta", 2.0}});
  const RunOutcome k = run(kanayama);
  EXPECT_LT(k.metrics.final_position_error_m, 0.02);
}

TEST(KinematicRun, ImprovedLawChattersLessThanSignSmc) {
  // The paper's claim: the sigmoid reaching law removes the chattering of sgn(s).
  // With sgn() at a 100 ms period the classic law flips by about 2 eps every period
  // once on the surface, so its total variation grows with the run; the improved
  // law's settles.
  Scenario improved = kinematic("paper_circle.yaml");
  Scenario classic = improved;
  classic.controller.type = "classic_smc";
  classic.controller.gains = gains({{"eps1", 1.0},
                                    {"eps2", 1.0},
                                    {"h1", 1.0},
                                    {"h2", 1.0},
                                    {"boundary_layer", 0.0},
                                    {"lookahead", 0.0},
                                    {"denominator_min", 1e-3}});  // pure sgn()
  const RunOutcome i = run(improved);
  const RunOutcome c = run(classic);
  EXPECT_LT(i.metrics.control_total_variation, 0.5 * c.metrics.control_total_variation)
      << "improved " << i.metrics.control_total_variation << ", classic "
      << c.metrics.control_total_variation;
}

TEST(KinematicRun, OdometryStaysWithinTheCountResolution) {
  // Encoders quantise each wheel to 2 pi / 2000 rad, i.e. r 2 pi / 2000 = 0.27 mm of
  // rim; a count difference is off by at most one count at each end. Over the circle
  // run (200 control reads) heading errors of at most 2 r q / b per read add a drift
  // well under 1 cm; measured 0.3 mm. Ground-truth feedback keeps the runs identical.
  const Scenario s = kinematic("paper_circle.yaml");
  const RunOutcome r = run(s);
  EXPECT_LT(r.metrics.max_odometry_drift_m, 0.01);
  EXPECT_GT(r.metrics.max_odometry_drift_m, 0.0);  // quantisation is really there
}

TEST(KinematicRun, ControllingAtEveryStepMatchesThePeriodicLoopInTheLimit) {
  // With the control period equal to dt the zero-order hold vanishes: the run must
  // still converge, and track at least as well as the 100 ms loop.
  Scenario fast = kinematic("paper_circle.yaml");
  fast.controller.period = fast.physics.dt;
  const RunOutcome every_step = run(fast);
  const RunOutcome periodic = run(kinematic("paper_circle.yaml"));
  EXPECT_LT(every_step.metrics.final_position_error_m, 0.01);
  EXPECT_LE(every_step.metrics.rms_position_error_m, periodic.metrics.rms_position_error_m * 1.05);
}

TEST(KinematicRun, RerunGivesAByteIdenticalLog) {
  const Scenario s = kinematic("paper_line.yaml");
  const auto dir = std::filesystem::path(::testing::TempDir()) / "determinism";
  std::filesystem::create_directories(dir);
  for (const char* name : {"a.csv", "b.csv"}) {
    LogWriter log(dir / name, LogRate::kControl);
    RunObserver* observers[] = {&log};
    make_simulation(s)->run(observers);
    log.commit();
  }
  const std::string a = read(dir / "a.csv");
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, read(dir / "b.csv"));
}

TEST(KinematicRun, LogHasOneRowPerControlPeriodPlusTheFinalState) {
  // 30 s at 100 ms: 300 control rows (t = 0 ... 29.9) and the final row at t = 30.
  const Scenario s = kinematic("paper_line.yaml");
  const auto path = std::filesystem::path(::testing::TempDir()) / "rows.csv";
  LogWriter log(path, LogRate::kControl);
  RunObserver* observers[] = {&log};
  make_simulation(s)->run(observers);
  log.commit();
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, log_header());
  int rows = 0;
  std::string last;
  while (std::getline(in, line)) {
    ++rows;
    last = line;
  }
  EXPECT_EQ(rows, 301);
  EXPECT_EQ(last.substr(0, 3), "30,");
}

}  // namespace
}  // namespace wmr
