// Tests the controller registry: a law registered by name is loaded, validated against
// its declared gains, compared and run like a built-in, and names are unique.
#include "sim/scenario/controller_registry.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/execution/run_execution.h"
#include "sim/io/input_error.h"
#include "sim/scenario/scenario_loader.h"

namespace wmr {
namespace {

/// v = v_r + k e_x, w = w_r: feeds back only the along-track error, so on a straight
/// reference that starts 0.5 m ahead of the robot (e_x(0) = 0.5, e_y = e_theta = 0)
/// e_x' = v_r - v = -k e_x and e_x(t) = 0.5 exp(-k t) in the kinematic model.
class AlongTrackLaw final : public TrackingController {
 public:
  explicit AlongTrackLaw(double k) : k_(k) {}
  ControllerOutput update(const ReferenceSample& r, const Pose2& q) override {
    const TrackingError e = tracking_error(r.pose, q);
    ControllerOutput out;
    out.command = {r.u_r + k_ * e.x_e, r.w_r};
    return out;
  }
  void reset() override {}
  std::string_view name() const override { return "along_track"; }

 private:
  double k_;  // [1/s]
};

void register_along_track_once() {
  if (controller_registry().find("along_track") != nullptr) return;
  controller_registry().add({"along_track",
                             "test law: along-track feedback only",
                             {{"k", "1/s", Bound::kPositive, std::nullopt, "along-track gain"}},
                             {},
                             [](const ParameterValues& g, double) {
                               return std::make_unique<AlongTrackLaw>(g.number("k"));
                             }});
}

std::filesystem::path write_scenario(const std::string& name, const std::string& gains) {
  const auto path = std::filesystem::path(::testing::TempDir()) / (name + ".yaml");
  std::ofstream(path) << "name: " << name << "\n"
                      << "robot: " << WMRSIM_SOURCE_DIR << "/robots/paper_wmr/paper_wmr.urdf\n"
                      << "mode: kinematic\nduration: 4.0\nphysics: {dt: 0.001}\n"
                      << "trajectory: {type: line, speed: 0.5, start: [0.5, 0.0, 0.0]}\n"
                      << "initial_pose: [0.0, 0.0, 0.0]\n"
                      << "controller: {type: along_track, period: 0.001, gains: " << gains << "}\n";
  return path;
}

TEST(ControllerRegistry, ARegisteredLawLoadsAndRunsLikeABuiltIn) {
  register_along_track_once();
  const Scenario s = load_scenario(write_scenario("along", "{k: 2.0}"));
  EXPECT_EQ(s.controller.type, "along_track");
  EXPECT_DOUBLE_EQ(s.controller.gains.number("k"), 2.0);
  const RunOutcome outcome = execute_run(s, {});
  // Control every 1 ms approximates the continuous law: e_x(4 s) = 0.5 exp(-8) =
  // 1.7e-4 m; Euler at dt = 1 ms is within 1 % of that (tolerance 2e-5 m).
  EXPECT_NEAR(outcome.metrics.final_position_error_m, 0.5 * std::exp(-8.0), 2e-5);
  EXPECT_EQ(outcome.result.status, RunStatus::kOk);
}

TEST(ControllerRegistry, ItsDeclaredGainsAreValidated) {
  register_along_track_once();
  try {
    load_scenario(write_scenario("along_bad", "{k: -1.0}"));
    FAIL() << "a negative k loaded";
  } catch (const InputError& e) {
    ASSERT_TRUE(e.location());
    EXPECT_EQ(e.location()->key_path, "controller.gains.k");
    EXPECT_EQ(e.location()->message, "must be > 0");
    EXPECT_EQ(e.location()->value, "-1.0");
    EXPECT_EQ(e.location()->line, 8);
  }
  EXPECT_THROW(load_scenario(write_scenario("along_extra", "{k: 1.0, kp: 2.0}")), InputError);
}

class ThrowingLaw final : public TrackingController {
 public:
  ControllerOutput update(const ReferenceSample&, const Pose2&) override {
    if (++calls_ == 3) throw std::runtime_error("no solution");
    return {};
  }
  void reset() override {}
  std::string_view name() const override { return "thrower"; }

 private:
  int calls_{0};
};

TEST(ControllerRegistry, ALawThatThrowsEndsTheRunNamingItAndTheStep) {
  register_along_track_once();
  const Scenario s = load_scenario(write_scenario("along_throw", "{k: 1.0}"));
  // Control every step (period = dt = 1 ms): the third call is step 2, t = 0.002 s.
  try {
    execute_run(s, {}, {}, nullptr, std::make_unique<ThrowingLaw>());
    FAIL() << "the run went on";
  } catch (const ControllerError& e) {
    EXPECT_STREQ(e.what(), "controller thrower failed at step 2 (t = 0.002000 s): no solution");
  }
}

TEST(ControllerRegistry, NamesAreUniqueAndListedInRegistrationOrder) {
  ControllerRegistry registry;
  registry.add({"a", "", {}, {}, nullptr});
  registry.add({"b", "", {}, {}, nullptr});
  EXPECT_THROW(registry.add({"a", "", {}, {}, nullptr}), std::invalid_argument);
  EXPECT_THROW(registry.add({"", "", {}, {}, nullptr}), std::invalid_argument);
  EXPECT_EQ(registry.names(), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(registry.find("c"), nullptr);
}

TEST(ControllerRegistry, ComparisonGainsFillTheDeclaredDefaults) {
  const ParameterValues gains = default_gains(*controller_registry().find("improved_smc"));
  EXPECT_DOUBLE_EQ(gains.number("c"), 1.0);
  EXPECT_DOUBLE_EQ(gains.number("lookahead"), 0.0);
  EXPECT_DOUBLE_EQ(gains.number("denominator_min"), 1e-3);
}

}  // namespace
}  // namespace wmr
