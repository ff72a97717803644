// Benchmark, not a test: closed-loop physics speed of a scenario against the same
// Bullet world stepped bare, in one process so that the ratio is robust to the
// machine's load. The bare run replays the joint torques the closed loop applied, so
// both worlds see the same motion and contacts; it skips the motors, drivers,
// controller, odometry and logging. Usage: physics_benchmark [SCENARIO.yaml] [REPEATS]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "sim/bullet/physics_plant.h"
#include "sim/execution/plant_factory.h"
#include "sim/execution/run_execution.h"
#include "sim/outputs/log_writer.h"
#include "sim/scenario/scenario_loader.h"

namespace {

/// Remembers the joint torques of every step of a run.
class TorqueRecorder final : public wmr::RunObserver {
 public:
  void on_step(const wmr::StepRecord& r) override {
    if (!r.final) torques.emplace_back(r.plant->torque_l, r.plant->torque_r);
  }
  std::vector<std::pair<double, double>> torques;
};

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path scenario_file =
      argc > 1 ? argv[1] : std::filesystem::path(WMRSIM_SOURCE_DIR) / "scenarios/paper_circle.yaml";
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 5;
  wmr::ScenarioLoadOptions options;
  options.mode_override = wmr::PlantMode::kPhysics;
  const wmr::Scenario scenario = wmr::load_scenario(scenario_file, options);
  const long steps = wmr::total_steps(wmr::run_config(scenario));
  const auto log_path = std::filesystem::temp_directory_path() / "wmrsim_benchmark_log.csv";

  // PlantState holds the torques of the step just taken: replay them shifted by one.
  TorqueRecorder recorder;
  {
    wmr::RunObserver* observers[] = {&recorder};
    wmr::make_simulation(scenario)->run(observers);
  }
  recorder.torques.erase(recorder.torques.begin());
  recorder.torques.emplace_back(recorder.torques.back());

  // Best of `repeats` for each, interleaved, so that a noisy neighbour hurts both alike.
  double best_loop = 1e300;
  double best_bare = 1e300;
  for (int i = 0; i < repeats; ++i) {
    {
      const auto start = Clock::now();
      wmr::LogWriter log(log_path, scenario.log.rate);
      wmr::RunObserver* observers[] = {&log};
      wmr::make_simulation(scenario)->run(observers);
      log.commit();
      best_loop = std::min(best_loop, seconds_since(start));
    }
    {
      const auto start = Clock::now();
      wmr::PhysicsPlant plant(wmr::physics_plant_config(scenario));
      for (long k = 0; k < steps; ++k) {
        const auto& [left, right] = recorder.torques[static_cast<std::size_t>(k)];
        plant.set_joint_torques(left, right);
        plant.step();
      }
      best_bare = std::min(best_bare, seconds_since(start));
    }
  }
  std::filesystem::remove(log_path);

  const double simulated = static_cast<double>(steps) * scenario.physics.dt;
  std::printf("scenario %s: %ld steps of %g s (%g s simulated), best of %d\n",
              scenario.name.c_str(), steps, scenario.physics.dt, simulated, repeats);
  std::printf(
      "closed loop (motors, controller, odometry, log): %.0f steps/s, real-time factor %.0f\n",
      static_cast<double>(steps) / best_loop, simulated / best_loop);
  std::printf(
      "bare stepping (same world, replayed torques):   %.0f steps/s, real-time factor %.0f\n",
      static_cast<double>(steps) / best_bare, simulated / best_bare);
  std::printf("closed loop / bare wall time: %.3f (target <= 1.15)\n", best_loop / best_bare);
  return 0;
}
