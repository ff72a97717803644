// wmrsim: the command line of the testbed (see tools/cli/README.md). Each subcommand lives in
// its own tools/<name>_command.cc and sets the exit code.
#include <CLI/CLI.hpp>

#include "sim/run/run_status.h"
#include "tools/cli/check_command.h"
#include "tools/cli/compare_command.h"
#include "tools/cli/merge_command.h"
#include "tools/cli/python_bridge_module.h"
#include "tools/cli/reference_command.h"
#include "tools/cli/run_command.h"
#include "tools/cli/sweep_command.h"

int main(int argc, char** argv) {
  CLI::App app{"wmrsim: trajectory-tracking testbed for differential-drive robots"};
  app.require_subcommand(1);
  int exit_code = wmr::kExitBadInput;
  wmr::set_python_law_bridge_source(&wmr::python_bridge_module);  // for `type: python`
  wmr::add_run_command(app, exit_code);
  wmr::add_check_command(app, exit_code);
  wmr::add_compare_command(app, exit_code);
  wmr::add_sweep_command(app, exit_code);
  wmr::add_merge_command(app, exit_code);
  wmr::add_reference_command(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return wmr::kExitBadInput;
  }
  return exit_code;
}
