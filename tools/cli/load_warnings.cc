#include "tools/cli/load_warnings.h"

#include <string>

#include "sim/execution/run_execution.h"
#include "sim/io/warning.h"

namespace wmr {

void print_load_warnings(const Scenario& scenario) {
  for (const std::string& warning : load_warnings(scenario)) warn(warning);
}

}  // namespace wmr
