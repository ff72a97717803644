#include "tools/cli/reference_command.h"

#include <cstdio>
#include <memory>
#include <string>

#include "sim/io/atomic_file.h"
#include "sim/outputs/log_columns.h"
#include "sim/run/run_status.h"
#include "sim/scenario/scenario_reference.h"
#include "tools/cli/command_guard.h"

namespace wmr {

void add_reference_command(CLI::App& app, int& exit_code) {
  auto out = std::make_shared<std::string>();
  auto log_columns = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand(
      "reference", "Print the scenario reference (every key of a scenario file) as Markdown");
  cmd->add_option("--out", *out, "Write it to this file instead (scenarios/REFERENCE.md)");
  cmd->add_flag("--log-columns", *log_columns,
                "Print the table of log.csv's columns (name, unit, meaning) instead");
  cmd->final_callback([out, log_columns, &exit_code] {
    exit_code = guarded_exit_code([&]() -> int {
      const std::string markdown =
          *log_columns ? log_columns_markdown() : scenario_reference_markdown();
      if (out->empty()) {
        std::fputs(markdown.c_str(), stdout);
      } else {
        write_file_atomically(*out, markdown);
      }
      return kExitOk;
    });
  });
}

}  // namespace wmr
