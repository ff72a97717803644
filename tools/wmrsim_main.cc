// wmrsim: the command line of the testbed (see README.md).
#include <CLI/CLI.hpp>
#include <cstdio>

#include "tools/run_command.h"

int main(int argc, char** argv) {
  CLI::App app{"wmrsim: trajectory-tracking testbed for differential-drive robots"};
  app.require_subcommand(1);

  wmr::RunOptions run;
  std::string mode;
  std::string out;
  CLI::App* run_cmd =
      app.add_subcommand("run", "Run one scenario and write log.csv and summary.json");
  run_cmd->add_option("scenario", run.scenario, "Scenario YAML file")->required();
  run_cmd->add_option("--out", out, "Output folder (default: out/<scenario name>)");
  run_cmd->add_option("--mode", mode, "Override the scenario's mode")
      ->check(CLI::IsMember({"kinematic", "physics"}));
  run_cmd->add_flag("--allow-huge", run.allow_huge,
                    "Run a scenario of more than 1e9 physics steps");
  run_cmd->add_flag("--quiet", run.quiet, "Print nothing but errors");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return wmr::kExitBadInput;
  }

  if (run_cmd->parsed()) {
    if (!out.empty()) run.out = out;
    if (!mode.empty()) {
      run.mode = mode == "kinematic" ? wmr::PlantMode::kKinematic : wmr::PlantMode::kPhysics;
    }
    return wmr::run_command(run);
  }
  return wmr::kExitBadInput;
}
