// Tests closed-loop physics runs through the same loop as kinematic runs: agreement
// with the kinematic model where nothing slips, the odometry bound that the encoder
// resolution implies, byte-identical logs, and divergence ending a run.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <vector>

#include "sim/execution/run_execution.h"
#include "sim/outputs/log_writer.h"
#include "sim/scenario/scenario_loader.h"

namespace wmr {
namespace {

const std::filesystem::path kData = std::filesystem::path(WMRSIM_SOURCE_DIR) / "tests/data";

// Ground-truth positions at every control tick of a run.
class TrackRecorder final : public RunObserver {
 public:
  void on_step(const StepRecord& r) override {
    if (r.control_tick) track.push_back(r.plant->pose);
  }
  std::vector<Pose2> track;
};

std::vector<Pose2> track_of(const Scenario& s, RunOutcome* outcome = nullptr) {
  TrackRecorder recorder;
  RunObserver* observers[] = {&recorder};
  const RunOutcome o = execute_run(s, {}, observers);
  if (outcome != nullptr) *outcome = o;
  return recorder.track;
}

Scenario load(const std::string& name, PlantMode mode) {
  ScenarioLoadOptions options;
  options.mode_override = mode;
  return load_scenario(kData / "scenarios" / name, options);
}

TEST(PhysicsClosedLoop, AgreesWithTheKinematicModelWhenNothingSlips) {
  // At 0.4 m/s on mu = 0.9 the wheels roll without slip and the drivers follow their
  // set-points within ~20 ms, so the two plants differ only by the motor lag: their
  // paths must stay within 5 cm RMS of each other.
  const std::vector<Pose2> physics = track_of(load("grippy_line.yaml", PlantMode::kPhysics));
  const std::vector<Pose2> kinematic = track_of(load("grippy_line.yaml", PlantMode::kKinematic));
  ASSERT_EQ(physics.size(), kinematic.size());
  double sum_sq = 0.0;
  for (std::size_t i = 0; i < physics.size(); ++i) {
    sum_sq +=
        std::pow(physics[i].x - kinematic[i].x, 2) + std::pow(physics[i].y - kinematic[i].y, 2);
  }
  const double rms = std::sqrt(sum_sq / static_cast<double>(physics.size()));
  EXPECT_LT(rms, 0.05);
  std::printf("physics vs kinematic RMS: %.4f m\n", rms);
}

TEST(PhysicsClosedLoop, OdometryStaysWithinTheEncoderResolution) {
  // An absolute count is off from the true angle by less than one count,
  // q = 2 pi / 2000 rad, and the error does not accumulate. So at any time the
  // odometry's heading is off by at most 2 r q / b = 1.06e-3 rad, and over a path of
  // length L its position by at most r q + L 2 r q / b (the heading error swept along
  // the path). Here L is about 4 m: bound 4.5 mm. Rolling without slip is assumed; the
  // sphere wheel contact keeps slip under 1e-4 here.
  Scenario s = load("grippy_line.yaml", PlantMode::kPhysics);
  s.initial_pose = {0.0, 0.0, 0.0};  // on the line: a straight run
  RunOutcome outcome;
  track_of(s, &outcome);
  const double r = s.robot.wheel_radius;
  const double q = 2 * std::numbers::pi / 2000;
  const double length = 0.4 * s.duration;
  const double bound = r * q + length * 2 * r * q / s.robot.track_width;
  EXPECT_LT(outcome.metrics.max_odometry_drift_m, bound);
  EXPECT_LT(outcome.metrics.max_slip_ratio, 0.01);
  std::printf("odometry drift %.5f m, bound %.5f m\n", outcome.metrics.max_odometry_drift_m, bound);
}

std::string log_bytes(const Scenario& s, const std::filesystem::path& path) {
  {
    LogWriter log(path, LogRate::kPhysics);
    RunObserver* observers[] = {&log};
    make_simulation(s)->run(observers);
    log.commit();
  }
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(PhysicsClosedLoop, RerunGivesAByteIdenticalLog) {
  // Every physics step logged, encoder noise and missed counts on: a fresh Bullet
  // world per run and seeded faults must reproduce every byte.
  Scenario s = load("grippy_line.yaml", PlantMode::kPhysics);
  s.duration = 3.0;
  s.feedback = FeedbackSource::kOdometry;
  s.encoders.noise_counts = 1.0;
  s.encoders.missed_count_probability = 0.01;
  s.seed = 11;
  const auto dir = std::filesystem::path(::testing::TempDir());
  const std::string a = log_bytes(s, dir / "physics_a.csv");
  const std::string b = log_bytes(s, dir / "physics_b.csv");
  EXPECT_GT(a.size(), 100000u);  // 3001 rows
  EXPECT_EQ(a, b);
}

TEST(PhysicsClosedLoop, ARobotThatTipsOverDivergesAndNamesTheStep) {
  // 400 kg, 1.5 m up and 0.6 m behind the axle: the combined COM lies far behind the
  // drive wheels with no support there, so the robot falls backwards. The run must end
  // as diverged once the tilt passes 45 degrees, naming the step and the quantity,
  // long before its 10 s are up.
  Scenario s = load("grippy_line.yaml", PlantMode::kPhysics);
  s.payload = PayloadConfig{400.0, {-0.6, 0.0, 1.5}, {0.0, 0.0, 0.0}};
  RunOutcome outcome;
  track_of(s, &outcome);
  const RunResult& result = outcome.result;
  EXPECT_EQ(result.status, RunStatus::kDiverged);
  EXPECT_EQ(result.reason.rfind("step ", 0), 0u) << result.reason;
  EXPECT_NE(result.reason.find("tilt"), std::string::npos) << result.reason;
  EXPECT_LT(result.steps, 5000);
  std::printf("divergence: %s\n", result.reason.c_str());
}

}  // namespace
}  // namespace wmr
