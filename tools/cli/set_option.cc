#include "tools/cli/set_option.h"

#include "sim/io/input_error.h"
#include "sim/io/message_text.h"

namespace wmr {

void add_set_option(CLI::App& command, std::vector<std::string>& settings) {
  command
      .add_option("--set", settings,
                  "KEY=VALUE: put a scenario value over the file's before it loads, e.g. "
                  "physics.dt=0.002 or controller.gains.c=2 (repeatable; checked as the file's "
                  "own values are, and listed in summary.json)")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
}

std::vector<ScenarioOverride> overrides_of(const std::vector<std::string>& settings) {
  std::vector<ScenarioOverride> overrides;
  for (const std::string& setting : settings) {
    const std::size_t equals = setting.find('=');
    if (equals == std::string::npos || equals == 0) {
      throw InputError("--set: expected KEY=VALUE, e.g. physics.dt=0.002 (got " +
                       quoted_text(setting) + ")");
    }
    overrides.push_back({setting.substr(0, equals), setting.substr(equals + 1)});
  }
  return overrides;
}

}  // namespace wmr
