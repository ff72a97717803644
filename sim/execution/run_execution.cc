#include "sim/execution/run_execution.h"

#include <chrono>
#include <memory>
#include <optional>

#include "sim/execution/drive_joint_limits.h"
#include "sim/execution/plant_factory.h"
#include "sim/execution/run_verdict.h"
#include "sim/io/atomic_file.h"
#include "sim/io/output_folder.h"
#include "sim/outputs/log_writer.h"

namespace wmr {

RunDescription describe_run(const Scenario& scenario) {
  return {scenario.name,
          scenario.source.string(),
          scenario.robot.name,
          to_string(scenario.mode),
          controller_name(scenario.controller),
          to_string(scenario.feedback),
          scenario.seed,
          scenario.physics.dt,
          scenario.controller.period,
          [&] {
            std::vector<std::pair<std::string, std::string>> overrides;
            for (const ScenarioOverride& o : scenario.overrides)
              overrides.emplace_back(o.key, o.value);
            return overrides;
          }()};
}

std::vector<std::string> load_warnings(const Scenario& scenario) {
  std::vector<std::string> warnings = scenario.robot.warnings;
  for (std::string& warning : drive_limit_warnings(scenario))
    warnings.push_back(std::move(warning));
  return warnings;
}

std::unique_ptr<Simulation> make_simulation(const Scenario& scenario,
                                            std::unique_ptr<TrackingController> controller) {
  if (!controller) controller = make_controller(scenario.controller);
  return std::make_unique<Simulation>(run_config(scenario), make_plant(scenario),
                                      make_reference_trajectory(scenario.trajectory),
                                      std::move(controller));
}

RunOutcome execute_run(const Scenario& scenario, const std::filesystem::path& out,
                       std::span<RunObserver* const> extra_observers, const std::atomic<bool>* stop,
                       std::unique_ptr<TrackingController> controller) {
  const std::unique_ptr<Simulation> simulation = make_simulation(scenario, std::move(controller));
  const bool writes = !out.empty();
  if (writes) {
    create_output_folder(out);
    const double log_bytes = estimated_log_bytes(log_rows(
        scenario.duration, scenario.physics.dt, scenario.controller.period, scenario.log.rate));
    require_free_space(out, static_cast<std::uintmax_t>(log_bytes), "log.csv");
  }

  const auto started = std::chrono::steady_clock::now();
  RunVerdict verdict(scenario);
  std::optional<LogWriter> log;
  std::vector<RunObserver*> observers(verdict.observers().begin(), verdict.observers().end());
  if (writes) observers.push_back(&log.emplace(out / "log.csv", scenario.log.rate));
  observers.insert(observers.end(), extra_observers.begin(), extra_observers.end());

  RunOutcome outcome = verdict.conclude(simulation->run(observers, stop), *simulation);
  outcome.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (writes) {
    const std::string summary = summary_json(describe_run(scenario), outcome.result,
                                             outcome.metrics, outcome.checks, outcome.wall_time);
    log->commit();
    write_file_atomically(out / "summary.json", summary);
  }
  return outcome;
}

}  // namespace wmr
