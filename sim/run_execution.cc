#include "sim/run_execution.h"

#include <chrono>

#include "sim/atomic_file.h"
#include "sim/log_writer.h"
#include "sim/plant_factory.h"
#include "sim/summary_writer.h"

namespace wmr {

RunOutcome execute_run(const Scenario& scenario, const std::filesystem::path& out,
                       std::span<RunObserver* const> extra_observers,
                       const std::atomic<bool>* stop) {
  std::unique_ptr<Plant> plant = make_plant(scenario);
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec || !std::filesystem::is_directory(out)) {
    throw OutputError(out.string() + ": cannot create the output folder" +
                      (ec ? " (" + ec.message() + ")" : std::string()));
  }

  const auto started = std::chrono::steady_clock::now();
  LogWriter log(out / "log.csv", scenario.log.rate);
  std::vector<RunObserver*> observers{&log};
  observers.insert(observers.end(), extra_observers.begin(), extra_observers.end());
  Simulation simulation(scenario, std::move(plant));

  RunOutcome outcome;
  outcome.result = simulation.run(observers, stop);
  outcome.checks = evaluate_expectations(scenario.expect, outcome.result.metrics);
  if (outcome.result.status == RunStatus::kOk && !all_passed(outcome.checks)) {
    outcome.result.status = RunStatus::kThresholdMissed;
  }
  outcome.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const std::string summary =
      summary_json(scenario, outcome.result, outcome.checks, outcome.wall_time);
  log.commit();
  write_file_atomically(out / "summary.json", summary);
  return outcome;
}

}  // namespace wmr
