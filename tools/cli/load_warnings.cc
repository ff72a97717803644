#include "tools/cli/load_warnings.h"

#include <string>

#include "sim/execution/run_execution.h"

namespace wmr {

void print_load_warnings(const Scenario& scenario, std::FILE* out) {
  for (const std::string& warning : load_warnings(scenario)) {
    std::fprintf(out, "wmrsim: warning: %s\n", warning.c_str());
  }
}

}  // namespace wmr
